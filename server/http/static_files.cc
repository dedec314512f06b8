#include "server/http/static_files.h"

#include <fstream>
#include <sstream>

#include "server/http/url.h"

namespace curio::server {

namespace fs = std::filesystem;

StaticFiles::StaticFiles(fs::path root, std::size_t max_file_bytes) : max_file_bytes_(max_file_bytes) {
  std::error_code ec;
  root_ = fs::weakly_canonical(fs::absolute(root), ec);
  if (ec) root_ = fs::absolute(root);
}

std::optional<fs::path> StaticFiles::resolve(const std::string& url_path) const {
  if (url_path.empty() || url_path.front() != '/' || url_path.find('\0') != std::string::npos) return std::nullopt;
  fs::path relative;
  std::stringstream ss(url_path.substr(1));
  std::string segment;
  while (std::getline(ss, segment, '/')) {
    if (segment.empty() || segment == ".") continue;
    if (segment == ".." || segment.find('\\') != std::string::npos) return std::nullopt;
    relative /= segment;
  }
  std::error_code ec;
  fs::path candidate = fs::weakly_canonical(root_ / relative, ec);
  if (ec) return std::nullopt;
  if (fs::is_directory(candidate, ec)) candidate = fs::weakly_canonical(candidate / "index.html", ec);
  if (ec || !fs::is_regular_file(candidate, ec)) return std::nullopt;
  // Symlinks are resolved by weakly_canonical: what is left must still be under the root.
  const auto [root_end, ignored] = std::mismatch(root_.begin(), root_.end(), candidate.begin(), candidate.end());
  if (root_end != root_.end()) return std::nullopt;
  return candidate;
}

Response StaticFiles::serve(const Request& request) const {
  std::string problem;
  const auto target = parse_target(request.target(), problem);
  if (!target) return problem_response(http::status::bad_request, "Bad request target", problem, request.version());
  const std::string& path = target->path;
  const auto file = resolve(path);
  if (!file)
    return problem_response(http::status::not_found, "Not found", "no file at " + path, request.version());
  std::error_code ec;
  const auto size = fs::file_size(*file, ec);
  if (ec || size > max_file_bytes_)
    return problem_response(http::status::not_found, "Not found", "no servable file at " + path, request.version());
  std::ifstream in(*file, std::ios::binary);
  std::string body(static_cast<std::size_t>(size), '\0');
  in.read(body.data(), static_cast<std::streamsize>(size));
  Response r = bytes_response(http::status::ok, request.method() == http::verb::head ? std::string() : std::move(body),
                              media_type_of(*file), request.version());
  if (request.method() == http::verb::head) r.content_length(size);
  r.set(http::field::cache_control, "no-cache");
  r.keep_alive(request.keep_alive());
  return r;
}

}  // namespace curio::server
