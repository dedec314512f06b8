// Building HTTP responses the way every Curio endpoint answers: JSON bodies,
// and errors as application/problem+json (RFC 9457) saying what was wrong and
// how to fix it.
#pragma once

#include <boost/beast/http.hpp>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace curio::server {

namespace http = boost::beast::http;
using Request = http::request<http::string_body>;
using Response = http::response<http::string_body>;

Response json_response(http::status status, const nlohmann::json& body, unsigned version = 11);
// title: short and fixed per kind of problem; detail: this occurrence, with the fix;
// field: the request field at fault, when there is one (an extension member clients can use).
Response problem_response(http::status status, const std::string& title, const std::string& detail,
                          unsigned version = 11, const std::string& field = "");
Response bytes_response(http::status status, std::string body, const std::string& content_type, unsigned version = 11);
// A body the browser saves as `filename` rather than shows.
Response download_response(std::string body, const std::string& content_type, const std::string& filename);
// A stored file's whole content as a download, typed by its extension.
Response file_download(const std::filesystem::path& file, const std::string& filename);

// The Content-Type of a file by its extension (application/octet-stream if unknown):
// one table for the static client and the downloads.
std::string media_type_of(const std::filesystem::path& file);

// An error a handler throws to answer with a problem.
struct HttpProblem {
  http::status status;
  std::string title, detail;
};

}  // namespace curio::server
