// The flags every `curio remote` command shares - which server, its token,
// how to print, the bounds of each request - and the one place that turns
// them into a client and an error into one line and an exit status.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>

#include "tools/remote/remote_api.h"

namespace curio::cli::remote {

struct RemoteOptions {
  std::string server = "http://127.0.0.1:8080";  // or $CURIO_SERVER
  std::string token;                              // or $CURIO_TOKEN
  std::string token_file;
  bool json = false;   // print the server's JSON as it sent it
  bool quiet = false;  // no progress and no notes on stderr
  double request_timeout_s = 60;
  unsigned max_answer_mib = 64;
};

// On `remote`; its subcommands inherit them (fallthrough), so they may come
// anywhere after `curio remote`.
void add_remote_options(CLI::App& remote, RemoteOptions& options);

// The client the options describe; a bad --server URL or an unreadable
// --token-file is a UsageError.
curio::remote::RemoteApi connect(const RemoteOptions& options);

// Runs one command: whatever it throws is printed as one line
// ("curio remote: ...") and becomes its exit status (exit_codes.h), thrown as
// cli::ExitStatus.
void run_remote(const std::function<void()>& command);

// A note for a person on stderr (nothing with --quiet).
void note(const RemoteOptions& options, const std::string& line);

}  // namespace curio::cli::remote
