#include "tools/load/loopback_address.h"

#include <boost/asio/ip/address.hpp>

namespace curio::load {

std::optional<LoopbackAddress> parse_loopback_url(const std::string& url, std::string& problem) {
  const std::string scheme = "http://";
  if (url.rfind(scheme, 0) != 0) {
    problem = "the server URL must start with http:// (got '" + url + "')";
    return std::nullopt;
  }
  std::string rest = url.substr(scheme.size());
  if (!rest.empty() && rest.back() == '/') rest.pop_back();
  if (rest.find('/') != std::string::npos) {
    problem = "give the server as http://HOST:PORT, without a path (got '" + url + "')";
    return std::nullopt;
  }
  std::string host, port;
  if (!rest.empty() && rest.front() == '[') {
    const auto close = rest.find(']');
    if (close == std::string::npos || close + 1 >= rest.size() || rest[close + 1] != ':') {
      problem = "cannot read the host and port of '" + url + "'";
      return std::nullopt;
    }
    host = rest.substr(1, close - 1);
    port = rest.substr(close + 2);
  } else {
    const auto colon = rest.rfind(':');
    if (colon == std::string::npos) {
      problem = "the server URL needs a port: http://127.0.0.1:8080";
      return std::nullopt;
    }
    host = rest.substr(0, colon);
    port = rest.substr(colon + 1);
  }
  if (host == "localhost") host = "127.0.0.1";
  boost::system::error_code ec;
  const auto address = boost::asio::ip::make_address(host, ec);
  if (ec || !address.is_loopback()) {
    problem = "refusing '" + host + "': curio-load only sends traffic to this machine's loopback addresses "
              "(127.0.0.0/8, [::1], localhost)";
    return std::nullopt;
  }
  if (port.empty() || port.size() > 5 || port.find_first_not_of("0123456789") != std::string::npos ||
      std::stoul(port) == 0 || std::stoul(port) > 65535) {
    problem = "'" + port + "' is not a TCP port";
    return std::nullopt;
  }
  return LoopbackAddress{address.to_string(), static_cast<unsigned short>(std::stoul(port))};
}

}  // namespace curio::load
