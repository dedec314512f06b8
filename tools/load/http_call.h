// One HTTP/1.1 request to a loopback server, synchronously, with a deadline:
// what curio-load needs to upload a map and drive sessions.
#pragma once

#include <chrono>
#include <string>

#include "tools/load/loopback_address.h"

namespace curio::load {

struct HttpAnswer {
  int status = 0;      // 0: no answer (connection refused, timed out)
  std::string body;    // or what went wrong, when status is 0
};

HttpAnswer http_call(const LoopbackAddress& server, const std::string& method, const std::string& target,
                     const std::string& body = "", const std::string& content_type = "application/json",
                     std::chrono::seconds deadline = std::chrono::seconds(30));

}  // namespace curio::load
