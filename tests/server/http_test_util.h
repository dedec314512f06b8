// Building requests and reading JSON bodies in the server tests.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "server/http/response.h"

namespace curio::testing {

using server::Request;
using server::Response;
namespace http = server::http;

inline Request request(http::verb method, const std::string& target, std::string body = "") {
  Request r{method, target, 11};
  r.body() = std::move(body);
  r.prepare_payload();
  return r;
}

inline nlohmann::json body_json(const Response& r) { return nlohmann::json::parse(r.body()); }

}  // namespace curio::testing
