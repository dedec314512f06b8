#include "tools/remote/problem.h"

#include <nlohmann/json.hpp>

namespace curio::remote {
namespace {

// RFC 9110's reason phrases for the statuses a client may meet without a problem body.
std::string reason_of(int status) {
  switch (status) {
    case 400: return "Bad Request";
    case 401: return "Unauthorized";
    case 403: return "Forbidden";
    case 404: return "Not Found";
    case 405: return "Method Not Allowed";
    case 409: return "Conflict";
    case 413: return "Content Too Large";
    case 415: return "Unsupported Media Type";
    case 421: return "Misdirected Request";
    case 422: return "Unprocessable Content";
    case 429: return "Too Many Requests";
    case 431: return "Request Header Fields Too Large";
    case 500: return "Internal Server Error";
    case 502: return "Bad Gateway";
    case 503: return "Service Unavailable";
    case 504: return "Gateway Timeout";
    case 507: return "Insufficient Storage";
    default: return status >= 500 ? "Server Error" : "Client Error";
  }
}

std::string string_member(const nlohmann::json& j, const char* name) {
  const auto it = j.find(name);
  return it != j.end() && it->is_string() ? it->get<std::string>() : std::string();
}

// The first line of a body that is not a problem, as printable text of at most 200 bytes.
std::string first_line(const std::string& body) {
  std::string line;
  for (const char c : body) {
    if (c == '\n' || c == '\r') {
      if (line.empty()) continue;
      break;
    }
    line.push_back(static_cast<unsigned char>(c) < 0x20 ? ' ' : c);
    if (line.size() >= 200) {
      line += "...";
      break;
    }
  }
  return line;
}

}  // namespace

Problem problem_of(const HttpAnswer& answer) {
  Problem p;
  p.status = answer.status;
  p.retry_after = answer.retry_after;
  const auto json = nlohmann::json::parse(answer.body, nullptr, /*allow_exceptions=*/false);
  if (json.is_object()) {
    p.title = string_member(json, "title");
    p.detail = string_member(json, "detail");
    p.field = string_member(json, "field");
  }
  if (p.title.empty()) p.title = reason_of(answer.status);
  if (p.detail.empty() && !json.is_object()) p.detail = first_line(answer.body);
  return p;
}

std::string problem_line(const Problem& p) {
  std::string line = p.title;
  if (!p.detail.empty()) line += ": " + p.detail;
  std::string notes;
  if (!p.field.empty()) notes += "field " + p.field + "; ";
  notes += "HTTP " + std::to_string(p.status);
  if (!p.retry_after.empty()) notes += "; retry after " + p.retry_after + " s";
  return line + " (" + notes + ")";
}

}  // namespace curio::remote
