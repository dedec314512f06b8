#include "tools/remote/deadline_io.h"

#include <cctype>

#include "tools/remote/transport_error.h"

namespace curio::remote {

namespace net = boost::asio;
namespace beast = boost::beast;
using tcp = net::ip::tcp;

std::string error_text(const beast::error_code& ec) {
  if (ec == beast::error::timeout) return "timed out";
  std::string text = ec.message();
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

void connect_to(DeadlineIo& io, beast::tcp_stream& stream, const ServerUrl& server) {
  const std::string where = server.text();
  tcp::resolver resolver(io.context());
  tcp::resolver::results_type endpoints;
  beast::error_code ec = io.run(
      [&](auto handler) {
        resolver.async_resolve(server.host, std::to_string(server.port),
                               [&endpoints, handler](beast::error_code e, tcp::resolver::results_type r) mutable {
                                 endpoints = std::move(r);
                                 handler(e);
                               });
      },
      [&] { resolver.cancel(); });
  if (ec == beast::error::timeout)
    throw TransportError(TransportError::Kind::kTimeout, "looking up " + server.host + " timed out");
  if (ec)
    throw TransportError(TransportError::Kind::kUnreachable,
                         "cannot reach " + where + ": looking up '" + server.host + "' failed (" + error_text(ec) + ")");
  stream.expires_at(io.deadline());
  ec = io.run([&](auto handler) { stream.async_connect(endpoints, handler); }, [&] { stream.cancel(); });
  if (ec)
    throw TransportError(TransportError::Kind::kUnreachable,
                         "cannot reach " + where + ": " + error_text(ec) + " (is curio-server running there?)");
}

}  // namespace curio::remote
