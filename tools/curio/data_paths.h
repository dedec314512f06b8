// Where the command line finds the default dictionaries and fetched imagery:
// $CURIO_DATA_DIR if set, else the source tree's data/ (compiled in).
#pragma once

#include <string>

namespace curio::cli {

std::string data_dir();                       // committed data (dictionaries)
std::string default_texton_dictionary_path();
std::string default_orb_dictionary_path();

}  // namespace curio::cli
