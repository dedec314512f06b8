#include "server/http/response.h"

#include <fstream>
#include <iterator>

#include "json/json_text.h"

namespace curio::server {

using json::json_text;

Response json_response(http::status status, const nlohmann::json& body, unsigned version) {
  Response r{status, version};
  r.set(http::field::content_type, "application/json");
  r.set(http::field::cache_control, "no-store");
  r.body() = json_text(body);
  r.prepare_payload();
  return r;
}

Response problem_response(http::status status, const std::string& title, const std::string& detail, unsigned version,
                          const std::string& field) {
  Response r{status, version};
  r.set(http::field::content_type, "application/problem+json");
  nlohmann::json problem = {{"type", "about:blank"}, {"title", title}, {"status", static_cast<int>(status)}, {"detail", detail}};
  if (!field.empty()) problem["field"] = field;
  r.body() = json_text(problem);
  r.prepare_payload();
  return r;
}

Response bytes_response(http::status status, std::string body, const std::string& content_type, unsigned version) {
  Response r{status, version};
  r.set(http::field::content_type, content_type);
  r.body() = std::move(body);
  r.prepare_payload();
  return r;
}

Response download_response(std::string body, const std::string& content_type, const std::string& filename) {
  Response r = bytes_response(http::status::ok, std::move(body), content_type);
  r.set(http::field::content_disposition, "attachment; filename=\"" + filename + "\"");
  return r;
}

Response file_download(const std::filesystem::path& file, const std::string& filename) {
  std::ifstream in(file, std::ios::binary);
  return download_response({std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()},
                           media_type_of(file), filename);
}

std::string media_type_of(const std::filesystem::path& file) {
  const std::string ext = file.extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js" || ext == ".mjs") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".json") return "application/json";
  if (ext == ".csv") return "text/csv";
  if (ext == ".yaml" || ext == ".yml") return "application/yaml";
  if (ext == ".svg") return "image/svg+xml";
  if (ext == ".png") return "image/png";
  if (ext == ".jpg" || ext == ".jpeg") return "image/jpeg";
  if (ext == ".ico") return "image/x-icon";
  if (ext == ".woff2") return "font/woff2";
  if (ext == ".zip") return "application/zip";
  return "application/octet-stream";
}

}  // namespace curio::server
