#include "server/http/http_server.h"

#include <array>
#include <limits>
#include <atomic>
#include <boost/asio/strand.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket/rfc6455.hpp>

namespace curio::server {

namespace beast = boost::beast;
namespace net = boost::asio;
using tcp = net::ip::tcp;

struct HttpServer::State : std::enable_shared_from_this<HttpServer::State> {
  net::io_context& io;
  tcp::acceptor acceptor;
  const Router& api;
  const StaticFiles* static_files;
  HttpLimits limits;
  RequestObserver observer;
  UpgradeHandler upgrade;
  std::atomic<std::size_t> connections{0};

  State(net::io_context& io_, const tcp::endpoint& endpoint, const Router& api_, const StaticFiles* files,
        HttpLimits limits_, RequestObserver observer_, UpgradeHandler upgrade_)
      : io(io_), acceptor(net::make_strand(io_)), api(api_), static_files(files), limits(limits_),
        observer(std::move(observer_)), upgrade(std::move(upgrade_)) {
    acceptor.open(endpoint.protocol());
    acceptor.set_option(net::socket_base::reuse_address(true));
    acceptor.bind(endpoint);
    acceptor.listen(net::socket_base::max_listen_connections);
  }

  void accept();
};

namespace {

// One client connection: read a request header, choose the body limit from the
// route, read the body, answer, repeat while keep-alive.
class Session : public std::enable_shared_from_this<Session> {
 public:
  Session(tcp::socket socket, std::shared_ptr<HttpServer::State> state)
      : stream_(std::move(socket)), state_(std::move(state)) {}
  ~Session() { --state_->connections; }

  void run() {
    net::dispatch(stream_.get_executor(), beast::bind_front_handler(&Session::read_header, shared_from_this()));
  }

 private:
  void read_header() {
    parser_.emplace();
    parser_->header_limit(static_cast<std::uint32_t>(state_->limits.max_header_bytes));
    // No body limit yet: the route's limit is applied once the header says
    // where the request goes (Beast's default would refuse at header time).
    // Not boost::none: Beast 1.74 compares the length against an empty
    // optional and then refuses every body.
    parser_->body_limit(std::numeric_limits<std::uint64_t>::max());
    stream_.expires_after(state_->limits.idle_timeout);
    http::async_read_header(stream_, buffer_, *parser_,
                            beast::bind_front_handler(&Session::on_header, shared_from_this()));
  }

  void on_header(beast::error_code ec, std::size_t) {
    if (ec == http::error::end_of_stream || ec == net::error::eof || ec == beast::error::timeout) return close();
    if (ec == http::error::header_limit)
      return reply(problem_response(http::status::request_header_fields_too_large, "Request header too large",
                                    "request headers must stay under " +
                                        std::to_string(state_->limits.max_header_bytes) + " bytes"),
                   false);
    if (ec) return close();
    started_ = std::chrono::steady_clock::now();
    const auto& req = parser_->get();
    // Checked on the header, before an unauthorised upload's body is read.
    if (!authorised(req))
      return reply(problem_response(http::status::unauthorized, "Access token required",
                                    "this server requires its access token for changes and streams: send "
                                    "'Authorization: Bearer <token>' (or ?token=<token> on a WebSocket URL)"),
                   false);
    std::size_t limit = state_->api.body_limit(req.method(), req.target());
    if (limit == 0) limit = 64 * 1024;  // unknown routes still get a bounded read before their 404
    if (const auto length = parser_->content_length(); length && *length > limit) {
      return reply(problem_response(http::status::payload_too_large, "Request body too large",
                                    "this endpoint accepts at most " + std::to_string(limit) +
                                        " bytes; the request declares " + std::to_string(*length)),
                   false);
    }
    parser_->body_limit(limit);
    http::async_read(stream_, buffer_, *parser_, beast::bind_front_handler(&Session::on_body, shared_from_this()));
  }

  void on_body(beast::error_code ec, std::size_t) {
    if (ec == http::error::body_limit)
      return reply(problem_response(http::status::payload_too_large, "Request body too large",
                                    "the request body exceeds this endpoint's limit"),
                   false);
    if (ec) return close();
    Request req = parser_->release();
    if (beast::websocket::is_upgrade(req)) {
      if (state_->upgrade && state_->upgrade(stream_, req)) return;  // the viewer owns the connection now
      return reply(problem_response(http::status::not_found, "No stream here",
                                    "WebSocket streams are served at /api/sessions/{id}/stream", req.version()),
                   false);
    }
    const bool api = req.target().starts_with("/api/");
    Response res;
    if (api || !state_->static_files) {
      res = state_->api.handle(req);
    } else if (req.method() == http::verb::get || req.method() == http::verb::head) {
      res = state_->static_files->serve(req);
    } else {
      res = problem_response(http::status::method_not_allowed, "Method not allowed",
                             "static files are read-only: use GET", req.version());
    }
    res.set(http::field::server, "curio-server");
    reply(std::move(res), req.keep_alive());
  }

  template <typename Header>
  bool authorised(const Header& req) const {
    const std::string& token = state_->limits.access_token;
    if (token.empty()) return true;
    const bool reads = req.method() == http::verb::get || req.method() == http::verb::head;
    if (reads && !beast::websocket::is_upgrade(req)) return true;
    if (req[http::field::authorization] == "Bearer " + token) return true;
    const auto query = split_target(req.target()).second;
    const auto it = query.find("token");
    return it != query.end() && it->second == token;
  }

  void reply(Response res, bool keep_alive) {
    res.keep_alive(keep_alive);
    res.prepare_payload();
    if (state_->observer) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
      state_->observer(parser_ ? parser_->get().method() : http::verb::unknown, res.result_int(), s);
    }
    auto sp = std::make_shared<Response>(std::move(res));
    stream_.expires_after(state_->limits.idle_timeout);
    http::async_write(stream_, *sp, [self = shared_from_this(), sp, keep_alive](beast::error_code ec, std::size_t) {
      if (ec) return self->close();
      if (!keep_alive) return self->linger_close();
      self->read_header();
    });
  }

  void close() {
    beast::error_code ignored;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
  }

  // After refusing a request early (e.g. a body over the limit) the client may
  // still be sending; closing at once would reset the connection before it
  // reads our answer. So stop sending, then read and discard for a bounded
  // time and amount before the socket goes.
  void linger_close() {
    close();
    drained_ = 0;
    drain();
  }
  void drain() {
    stream_.expires_after(std::chrono::seconds(2));
    stream_.async_read_some(net::buffer(scratch_), [self = shared_from_this()](beast::error_code ec, std::size_t n) {
      self->drained_ += n;
      if (ec || self->drained_ > kMaxDrainBytes) return;  // the session ends and the socket closes
      self->drain();
    });
  }
  static constexpr std::size_t kMaxDrainBytes = std::size_t{16} << 20;
  std::array<char, 16384> scratch_{};
  std::size_t drained_ = 0;

  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::string_body>> parser_;
  std::shared_ptr<HttpServer::State> state_;
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
};

}  // namespace

void HttpServer::State::accept() {
  acceptor.async_accept(net::make_strand(io), [self = shared_from_this()](beast::error_code ec, tcp::socket socket) {
    if (ec == net::error::operation_aborted || !self->acceptor.is_open()) return;
    if (!ec) {
      if (self->connections.load() >= self->limits.max_connections) {
        beast::error_code ignored;
        socket.close(ignored);  // over the connection limit: refuse rather than queue without bound
      } else {
        ++self->connections;
        std::make_shared<Session>(std::move(socket), self)->run();
      }
    }
    self->accept();
  });
}

HttpServer::HttpServer(net::io_context& io, const tcp::endpoint& endpoint, const Router& api,
                       const StaticFiles* static_files, HttpLimits limits, RequestObserver observer,
                       UpgradeHandler upgrade)
    : state_(std::make_shared<State>(io, endpoint, api, static_files, limits, std::move(observer),
                                     std::move(upgrade))) {}

HttpServer::~HttpServer() { stop(); }

void HttpServer::start() { state_->accept(); }

void HttpServer::stop() {
  net::post(state_->acceptor.get_executor(), [s = state_] {
    beast::error_code ignored;
    s->acceptor.close(ignored);
  });
}

unsigned short HttpServer::port() const { return state_->acceptor.local_endpoint().port(); }

std::size_t HttpServer::open_connections() const { return state_->connections.load(); }

}  // namespace curio::server
