#include "tools/remote/server_url.h"

#include <cctype>
#include <charconv>
#include <stdexcept>

namespace curio::remote {
namespace {

[[noreturn]] void refuse(std::string_view text, const std::string& why) {
  throw std::invalid_argument("server URL '" + std::string(text) + "': " + why +
                              " (expected http://HOST[:PORT][/PREFIX], e.g. http://127.0.0.1:8080)");
}

bool is_unreserved(unsigned char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '-' || c == '.' ||
         c == '_' || c == '~';
}

}  // namespace

std::string ServerUrl::authority() const {
  const std::string name = host.find(':') != std::string::npos ? "[" + host + "]" : host;
  return port == 80 ? name : name + ":" + std::to_string(port);
}

std::string ServerUrl::text() const { return "http://" + authority() + prefix; }

std::string ServerUrl::target(std::string_view path) const { return prefix + std::string(path); }

ServerUrl parse_server_url(std::string_view text) {
  std::string_view rest = text;
  const auto scheme_end = rest.find("://");
  if (scheme_end != std::string_view::npos) {
    std::string scheme(rest.substr(0, scheme_end));
    for (char& c : scheme) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (scheme == "https")
      refuse(text, "https is not supported: curio-server speaks plain HTTP (reach a remote one through an SSH tunnel)");
    if (scheme != "http") refuse(text, "the scheme must be http, not '" + scheme + "'");
    rest.remove_prefix(scheme_end + 3);
  }
  if (rest.find_first_of("?#") != std::string_view::npos) refuse(text, "a server URL has no query or fragment");
  const auto slash = rest.find('/');
  std::string_view authority = rest.substr(0, slash);
  std::string_view path = slash == std::string_view::npos ? std::string_view() : rest.substr(slash);
  if (authority.find('@') != std::string_view::npos) refuse(text, "give the access token with --token, not in the URL");

  ServerUrl url;
  std::string_view port_text;
  if (authority.starts_with('[')) {
    const auto close = authority.find(']');
    if (close == std::string_view::npos) refuse(text, "an IPv6 address needs its closing ']'");
    url.host = std::string(authority.substr(1, close - 1));
    const std::string_view after = authority.substr(close + 1);
    if (!after.empty() && !after.starts_with(':')) refuse(text, "expected ':PORT' after the IPv6 address");
    if (!after.empty()) port_text = after.substr(1);
    if (after == ":") refuse(text, "the port is empty");
  } else {
    const auto colon = authority.find(':');
    url.host = std::string(authority.substr(0, colon));
    if (colon != std::string_view::npos) {
      port_text = authority.substr(colon + 1);
      if (port_text.empty()) refuse(text, "the port is empty");
    }
  }
  if (url.host.empty()) refuse(text, "no host");
  for (const char c : url.host)
    if (static_cast<unsigned char>(c) <= ' ' || c == '/' || c == '%') refuse(text, "the host holds a character hosts cannot");
  if (!port_text.empty()) {
    unsigned port = 0;
    const auto [end, ec] = std::from_chars(port_text.data(), port_text.data() + port_text.size(), port);
    if (ec != std::errc() || end != port_text.data() + port_text.size() || port == 0 || port > 65535)
      refuse(text, "the port must be a number from 1 to 65535, got '" + std::string(port_text) + "'");
    url.port = static_cast<std::uint16_t>(port);
  }
  while (path.ends_with('/')) path.remove_suffix(1);
  url.prefix = std::string(path);
  return url;
}

std::string query_escape(std::string_view value) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string out;
  for (const char ch : value) {
    const auto c = static_cast<unsigned char>(ch);
    if (is_unreserved(c)) {
      out.push_back(ch);
    } else {
      out.push_back('%');
      out.push_back(kHex[c >> 4]);
      out.push_back(kHex[c & 15]);
    }
  }
  return out;
}

}  // namespace curio::remote
