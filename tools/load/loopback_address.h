// Where curio-load may send traffic: this machine only. A --server URL must
// name a loopback address (127.0.0.0/8, [::1] or localhost); anything else is
// refused before a single packet leaves.
#pragma once

#include <optional>
#include <string>

namespace curio::load {

struct LoopbackAddress {
  std::string host;  // an IP literal, as connected to (localhost becomes 127.0.0.1)
  unsigned short port = 0;
};

// Parses "http://HOST:PORT" (a trailing "/" allowed). On refusal returns
// nullopt and says why in `problem`.
std::optional<LoopbackAddress> parse_loopback_url(const std::string& url, std::string& problem);

}  // namespace curio::load
