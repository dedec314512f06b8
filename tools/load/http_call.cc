#include "tools/load/http_call.h"

#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>

namespace curio::load {

namespace net = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;

HttpAnswer http_call(const LoopbackAddress& server, const std::string& method, const std::string& target,
                     const std::string& body, const std::string& content_type, std::chrono::seconds deadline) {
  try {
    net::io_context io;
    beast::tcp_stream stream(io);
    stream.expires_after(deadline);
    stream.connect(net::ip::tcp::endpoint(net::ip::make_address(server.host), server.port));
    http::request<http::string_body> req{http::string_to_verb(method), target, 11};
    req.set(http::field::host, server.host);
    if (!body.empty()) req.set(http::field::content_type, content_type);
    req.body() = body;
    req.prepare_payload();
    http::write(stream, req);
    beast::flat_buffer buffer;
    http::response_parser<http::string_body> parser;
    parser.body_limit(64u << 20);
    http::read(stream, buffer, parser);
    beast::error_code ignored;
    stream.socket().shutdown(net::ip::tcp::socket::shutdown_both, ignored);
    return {static_cast<int>(parser.get().result_int()), parser.get().body()};
  } catch (const std::exception& e) {
    return {0, e.what()};
  }
}

}  // namespace curio::load
