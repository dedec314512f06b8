// curio-server's API as this client relies on it: JSON answers (kept as the
// server sent them, for --json, and parsed), refusals as ApiErrors carrying
// the problem, uploads and downloads of files, and streams. Routes and their
// meaning are api/openapi.yaml's; this class knows only the conventions.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "tools/remote/event_stream.h"
#include "tools/remote/http_client.h"

namespace curio::remote {

struct JsonAnswer {
  std::string text;       // the body as the server sent it
  nlohmann::json value;   // parsed; null for 204 No Content
};

class RemoteApi {
 public:
  RemoteApi(ServerUrl server, std::string token, ClientLimits limits);

  JsonAnswer get(const std::string& path) const;
  std::string get_text(const std::string& path) const;  // CSV and other text
  // A JSON body, or none when `body` is null.
  JsonAnswer send(const std::string& method, const std::string& path, const nlohmann::json& body = nullptr) const;
  // The file as the body; its media type from its extension (the server reads the bytes themselves).
  JsonAnswer upload(const std::string& method, const std::string& path, const std::filesystem::path& file) const;
  void download(const std::string& path, const std::filesystem::path& file) const;
  // A WebSocket stream ("/api/sessions/3/stream"), with the token.
  EventStream stream(const std::string& path) const;

  const HttpClient& http() const { return http_; }

 private:
  JsonAnswer judged(const HttpAnswer& answer, const std::string& what) const;

  HttpClient http_;
};

// "image/png" for a.png, "image/jpeg" for .jpg/.jpeg, "image/tiff" for .tif/.tiff, else application/octet-stream.
std::string image_media_type(const std::filesystem::path& file);

}  // namespace curio::remote
