#include "tools/remote/remote_api.h"

#include <cctype>

#include "tools/remote/problem.h"
#include "tools/remote/transport_error.h"

namespace curio::remote {

RemoteApi::RemoteApi(ServerUrl server, std::string token, ClientLimits limits)
    : http_(std::move(server), std::move(token), limits) {}

std::string image_media_type(const std::filesystem::path& file) {
  std::string ext = file.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".png") return "image/png";
  if (ext == ".jpg" || ext == ".jpeg") return "image/jpeg";
  if (ext == ".tif" || ext == ".tiff") return "image/tiff";
  return "application/octet-stream";
}

JsonAnswer RemoteApi::judged(const HttpAnswer& answer, const std::string& what) const {
  if (answer.status >= 400) throw ApiError(problem_of(answer));
  JsonAnswer out;
  out.text = answer.body;
  if (answer.status == 204 || answer.body.empty()) return out;
  out.value = nlohmann::json::parse(answer.body, nullptr, /*allow_exceptions=*/false);
  if (out.value.is_discarded())
    throw TransportError(TransportError::Kind::kBadAnswer,
                         what + ": " + http_.server().text() + " answered " + std::to_string(answer.status) +
                             " with a body that is not JSON (" +
                             (answer.content_type.empty() ? "no media type" : answer.content_type) +
                             "): is it a curio-server?");
  return out;
}

JsonAnswer RemoteApi::get(const std::string& path) const {
  HttpRequest request;
  request.path = path;
  return judged(http_.send(request), "GET " + path);
}

std::string RemoteApi::get_text(const std::string& path) const {
  HttpRequest request;
  request.path = path;
  const HttpAnswer answer = http_.send(request);
  if (answer.status >= 400) throw ApiError(problem_of(answer));
  return answer.body;
}

JsonAnswer RemoteApi::send(const std::string& method, const std::string& path, const nlohmann::json& body) const {
  HttpRequest request;
  request.method = method;
  request.path = path;
  if (!body.is_null()) {
    request.body = body.dump();
    request.content_type = "application/json";
  }
  return judged(http_.send(request), method + " " + path);
}

JsonAnswer RemoteApi::upload(const std::string& method, const std::string& path, const std::filesystem::path& file) const {
  HttpRequest request;
  request.method = method;
  request.path = path;
  request.body_file = file;
  request.content_type = image_media_type(file);
  return judged(http_.send(request), method + " " + path);
}

void RemoteApi::download(const std::string& path, const std::filesystem::path& file) const {
  const HttpAnswer answer = http_.download(path, file);
  if (answer.status >= 400) throw ApiError(problem_of(answer));
}

EventStream RemoteApi::stream(const std::string& path) const { return EventStream(http_, path); }

}  // namespace curio::remote
