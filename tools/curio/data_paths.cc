#include "tools/curio/data_paths.h"

#include <cstdlib>

namespace curio::cli {

std::string data_dir() {
  if (const char* env = std::getenv("CURIO_DATA_DIR"); env && *env) return env;
  return CURIO_SOURCE_DATA_DIR;
}

std::string default_texton_dictionary_path() { return data_dir() + "/vocab/textons-1000.dict"; }
std::string default_orb_dictionary_path() { return data_dir() + "/vocab/orb-5000.dict"; }

}  // namespace curio::cli
