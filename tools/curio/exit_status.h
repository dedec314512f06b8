// A command that ends with a particular exit status: thrown once the command
// has said why (on stderr), and turned into main's return value.
#pragma once

namespace curio::cli {

struct ExitStatus {
  int code = 0;
};

}  // namespace curio::cli
