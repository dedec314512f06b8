// Files as one ZIP archive in memory (libarchive, deflated), for downloads
// such as a session's results in one request.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace curio::server {

// Each (name, file) becomes folder/name in the archive, with the file's bytes
// and modification time; throws std::runtime_error naming what failed.
std::string zip_archive(const std::vector<std::pair<std::string, std::filesystem::path>>& files,
                        const std::string& folder);

}  // namespace curio::server
