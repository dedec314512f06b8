// Serving the web client from a static root without ever leaving it: URL
// decoding, ".." segments, NUL bytes and symlinks pointing outside are all refused.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "server/http/response.h"

namespace curio::server {

class StaticFiles {
 public:
  explicit StaticFiles(std::filesystem::path root, std::size_t max_file_bytes = std::size_t{64} << 20);

  // The file a decoded URL path names inside the root (index.html for a
  // directory), or nullopt when it would escape the root or does not exist.
  std::optional<std::filesystem::path> resolve(const std::string& url_path) const;

  // GET/HEAD response for a request target: the file, or a 404 problem.
  Response serve(const Request& request) const;

  const std::filesystem::path& root() const { return root_; }

 private:
  std::filesystem::path root_;
  std::size_t max_file_bytes_;
};

}  // namespace curio::server
