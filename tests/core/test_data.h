// Paths to the real imagery fetched by scripts/fetch-data.sh (var/data/) and
// the committed dictionaries (data/vocab/). Tests fail, not skip, when the
// imagery is missing: the README's test command always fetches it.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

namespace curio::testing {

inline std::string source_dir() { return CURIO_SOURCE_DIR; }
inline std::string fetched(const std::string& relative) {
  const std::string path = source_dir() + "/var/data/" + relative;
  if (!std::filesystem::exists(path))
    ADD_FAILURE() << path << " is missing: run scripts/fetch-data.sh (the README's test command does)";
  return path;
}
inline std::string texton_dictionary() { return source_dir() + "/data/vocab/textons-1000.dict"; }
inline std::string orb_dictionary() { return source_dir() + "/data/vocab/orb-5000.dict"; }

}  // namespace curio::testing
