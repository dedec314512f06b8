// One HTTP/1.1 exchange with a curio-server at a time, every step of it under
// one deadline (ClientLimits::request_timeout) and every answer bounded in
// size: a body in memory, or streamed into a file for downloads. Boost.Beast,
// as the server. Failures to exchange at all are TransportErrors; whatever
// status the server answers with is the caller's to judge.
#pragma once

#include <filesystem>
#include <string>

#include "tools/remote/client_limits.h"
#include "tools/remote/server_url.h"

namespace curio::remote {

struct HttpRequest {
  std::string method = "GET";          // GET, POST, PUT, PATCH, DELETE
  std::string path;                    // "/api/maps?name=x": the server URL's prefix is added
  std::string body;                    // sent when body_file is empty
  std::filesystem::path body_file;     // a file sent as the body, read as it goes (uploads)
  std::string content_type;            // for a body
};

struct HttpAnswer {
  int status = 0;
  std::string content_type;  // without parameters: "application/problem+json"
  std::string body;          // empty for a download written to its file
  std::string retry_after;   // the Retry-After header, "" without one
  std::string location;      // the Location header, "" without one
};

class HttpClient {
 public:
  // With a token, every request carries "Authorization: Bearer <token>".
  HttpClient(ServerUrl server, std::string token, ClientLimits limits);

  HttpAnswer send(const HttpRequest& request) const;
  // A GET whose 2xx body goes into `file` (written beside it, then renamed over
  // it); any other answer is returned as send() returns it and `file` is untouched.
  HttpAnswer download(const std::string& path, const std::filesystem::path& file) const;

  const ServerUrl& server() const { return server_; }
  const std::string& token() const { return token_; }
  const ClientLimits& limits() const { return limits_; }

 private:
  HttpAnswer exchange(const HttpRequest& request, const std::filesystem::path* download_to) const;

  ServerUrl server_;
  std::string token_;
  ClientLimits limits_;
};

}  // namespace curio::remote
