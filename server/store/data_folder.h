// Where a server keeps its data, in one place: the SQLite store, each map's
// files, each session's and experiment's results, the batch-labelling cache,
// and a scratch folder for uploads in flight and the labellings a running
// session keeps for its report. Everything temporary lives in the
// scratch folder or ends in ".tmp", and is removed when a server starts.
#pragma once

#include <filesystem>

namespace curio::server {

struct DataFolder {
  std::filesystem::path root;
  std::filesystem::path maps() const { return root / "maps"; }
  std::filesystem::path sessions() const { return root / "sessions"; }
  std::filesystem::path cache() const { return root / "cache"; }
  std::filesystem::path experiments() const { return root / "experiments"; }
  std::filesystem::path scratch() const { return root / "tmp"; }
};

// Creates the folders and removes what a crash or a full disk left behind:
// the scratch folder's contents and every "*.tmp" file under maps/,
// sessions/ and cache/. Returns how many files it removed. Throws
// std::runtime_error naming the folder or file it cannot create, read or remove.
std::size_t prepare_data_folder(const DataFolder& folder);

}  // namespace curio::server
