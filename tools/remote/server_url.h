// Where a curio-server is: the `--server` URL taken apart once, so the HTTP
// and WebSocket clients never parse text. Plain HTTP only (curio-server does
// not speak TLS); a path after the host is a prefix for every request, for a
// server behind a reverse proxy at http://host/curio.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace curio::remote {

struct ServerUrl {
  std::string host;          // a name, an IPv4 address, or an IPv6 address without brackets
  std::uint16_t port = 80;
  std::string prefix;        // "" or "/curio": no trailing slash

  // The Host header's value: "example.org:8080", "[::1]:8080", "example.org" for port 80.
  std::string authority() const;
  // "http://" + authority() + prefix: as a person would type it back.
  std::string text() const;
  // prefix + path ("/api/maps" → "/curio/api/maps").
  std::string target(std::string_view path) const;
};

// "http://host[:port][/prefix]", or "host[:port]" for short; throws
// std::invalid_argument saying what is wrong (https, a user name, a query,
// a port out of range, no host).
ServerUrl parse_server_url(std::string_view text);

// Percent-encodes everything but RFC 3986's unreserved characters, for a query value.
std::string query_escape(std::string_view value);

}  // namespace curio::remote
