// One client connection: read a request header within its deadline, check it
// (host, origin, token), choose how its body is read from the route (bounded in
// memory, or spooled to a file for uploads), read the body for as long as it
// makes progress, answer, repeat while keep-alive.
#include <boost/asio/dispatch.hpp>
#include <boost/asio/post.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket/rfc6455.hpp>
#include <limits>

#include "server/http/api_version.h"
#include "server/http/server_state.h"
#include "server/log/logger.h"

namespace curio::server {
namespace {

namespace beast = boost::beast;
namespace net = boost::asio;
using tcp = net::ip::tcp;

constexpr std::size_t kUnroutedBodyLimit = 64 * 1024;  // unknown routes still get a bounded read before their 404

class Connection : public std::enable_shared_from_this<Connection> {
 public:
  Connection(tcp::socket socket, std::string client, std::shared_ptr<HttpServer::State> state)
      : stream_(std::move(socket)), client_(std::move(client)), state_(std::move(state)) {}
  ~Connection() {
    release_upload_slot();
    state_->release(client_);
  }

  void run() {
    net::dispatch(stream_.get_executor(), beast::bind_front_handler(&Connection::read_header, shared_from_this()));
  }

 private:
  const HttpLimits& limits() const { return state_->limits; }

  void read_header() {
    header_parser_.emplace();
    header_parser_->header_limit(static_cast<std::uint32_t>(limits().max_header_bytes));
    // No body limit yet: the route's is applied once the header says where the
    // request goes. Not boost::none: Beast 1.74 then refuses every body.
    header_parser_->body_limit(std::numeric_limits<std::uint64_t>::max());
    stream_.expires_after(limits().header_timeout);
    http::async_read_header(stream_, buffer_, *header_parser_,
                            beast::bind_front_handler(&Connection::on_header, shared_from_this()));
  }

  void on_header(beast::error_code ec, std::size_t) {
    if (ec == http::error::end_of_stream || ec == net::error::eof || ec == beast::error::timeout ||
        ec == net::error::connection_reset || ec == net::error::operation_aborted)
      return close();
    started_ = std::chrono::steady_clock::now();
    if (ec == http::error::header_limit)
      return refuse(http::status::request_header_fields_too_large, "Request header too large",
                    "request headers must stay under " + std::to_string(limits().max_header_bytes) + " bytes");
    if (ec) {
      log_debug("http", "malformed request from " + client_ + ": " + ec.message());
      return refuse(http::status::bad_request, "Malformed request",
                    "the request is not valid HTTP/1.1 (" + ec.message() + ")");
    }
    const auto& header = header_parser_->get();
    method_ = header.method();
    version_ = header.version();
    if (auto refusal = refuse_request(header, limits().guard)) return reply(std::move(*refusal), false);
    const RouteOptions* route = state_->api.options(header.method(), header.target());
    const std::uint64_t limit = route ? route->max_body : kUnroutedBodyLimit;
    if (const auto length = header_parser_->content_length(); length && *length > limit)
      return refuse(http::status::payload_too_large, "Request body too large",
                    "this endpoint accepts at most " + std::to_string(limit) + " bytes; the request declares " +
                        std::to_string(*length));
    const bool spool = route && route->upload;
    if (spool && !take_upload_slot())
      return refuse(http::status::service_unavailable, "Too many uploads",
                    std::to_string(limits().max_concurrent_uploads) +
                        " uploads are being received, the server's limit: retry in a few seconds",
                    "5");
    if (spool) return start_spooled_body(limit);
    string_parser_.emplace(std::move(*header_parser_));
    header_parser_.reset();
    string_parser_->body_limit(limit);
    continue_then([self = shared_from_this()] { self->read_body(*self->string_parser_); });
  }

  void start_spooled_body(std::uint64_t limit) {
    file_parser_.emplace(std::move(*header_parser_));
    header_parser_.reset();
    file_parser_->body_limit(limit);
    spool_path_ = limits().spool_dir / ("upload-" + std::to_string(::getpid()) + "-" +
                                        std::to_string(++state_->spool_counter) + ".tmp");
    beast::error_code ec;
    file_parser_->get().body().open(spool_path_.c_str(), beast::file_mode::write, ec);
    if (ec) {
      log_error("http", "cannot spool an upload to " + spool_path_.string() + ": " + ec.message());
      return refuse(http::status::insufficient_storage, "Cannot store the upload",
                    "the server cannot write the upload to its disk (" + ec.message() + ")");
    }
    continue_then([self = shared_from_this()] { self->read_body(*self->file_parser_); });
  }

  // A client that sent "Expect: 100-continue" waits for this before its body.
  template <typename Next>
  void continue_then(Next next) {
    const auto& header = string_parser_ ? string_parser_->get().base() : file_parser_->get().base();
    if (!beast::iequals(header[http::field::expect], "100-continue")) return next();
    auto interim = std::make_shared<http::response<http::empty_body>>(http::status::continue_, version_);
    stream_.expires_after(limits().idle_timeout);
    http::async_write(stream_, *interim, [self = shared_from_this(), interim, next](beast::error_code ec, std::size_t) {
      if (ec) return self->close();
      next();
    });
  }

  // Reads the body a piece at a time, each with a fresh deadline: a slow upload
  // that keeps moving is never cut, a stalled one is.
  template <typename Parser>
  void read_body(Parser& parser) {
    if (parser.is_done()) return on_body(parser);
    stream_.expires_after(limits().idle_timeout);
    http::async_read_some(stream_, buffer_, parser, [self = shared_from_this(), &parser](beast::error_code ec, std::size_t) {
      if (ec) return self->on_body_error(ec);
      self->read_body(parser);
    });
  }

  void on_body_error(beast::error_code ec) {
    if (ec == http::error::body_limit)
      return refuse(http::status::payload_too_large, "Request body too large",
                    "the request body exceeds this endpoint's limit");
    if (ec == beast::errc::no_space_on_device || ec == beast::errc::file_too_large) {
      log_error("http", "an upload could not be spooled to " + spool_path_.string() + ": " + ec.message());
      return refuse(http::status::insufficient_storage, "Server disk full",
                    "the server's disk has no room for this upload (" + ec.message() + "): try again later");
    }
    if (ec == beast::error::timeout)
      log_debug("http", "a request body from " + client_ + " stalled for " +
                            std::to_string(limits().idle_timeout.count()) + " s");
    close();
  }

  template <typename Parser>
  void on_body(Parser& parser) {
    Request req;
    std::shared_ptr<UploadBody> upload;
    if constexpr (std::is_same_v<Parser, http::request_parser<http::file_body>>) {
      auto message = parser.release();
      message.body().close();
      req = Request(std::move(message.base()));
      upload = spooled_upload(spool_path_);
      file_parser_.reset();
      release_upload_slot();
    } else {
      req = parser.release();
      string_parser_.reset();
    }
    if (!upload && beast::websocket::is_upgrade(req)) {
      std::optional<Response> refusal = problem_response(
          http::status::not_found, "No stream here", "WebSocket streams are served at /api/sessions/{id}/stream");
      if (state_->upgrade) {
        refusal = state_->upgrade(stream_, req);
        if (!refusal) return;  // the viewer owns the connection now
      }
      return reply(std::move(*refusal), false);
    }
    const bool keep_alive = req.keep_alive();
    try {
      if (req.target().starts_with("/api/") || !state_->static_files) {
        auto self = shared_from_this();
        state_->api.dispatch(req, std::move(upload), [self, keep_alive](Response res) {
          net::post(self->stream_.get_executor(), [self, keep_alive, res = std::move(res)]() mutable {
            self->reply(std::move(res), keep_alive);
          });
        });
        return;
      }
      if (req.method() == http::verb::get || req.method() == http::verb::head)
        return reply(state_->static_files->serve(req), keep_alive);
      return reply(problem_response(http::status::method_not_allowed, "Method not allowed",
                                    "static files are read-only: use GET", req.version()),
                   keep_alive);
    } catch (...) {
      return reply(problem_for_current_exception(req.version()), keep_alive);
    }
  }

  void refuse(http::status status, const std::string& title, const std::string& detail,
              const std::string& retry_after = "") {
    Response r = problem_response(status, title, detail, version_);
    if (!retry_after.empty()) r.set(http::field::retry_after, retry_after);
    reply(std::move(r), false);
  }

  void reply(Response res, bool keep_alive) {
    res.keep_alive(keep_alive);
    res.set(http::field::server, "curio-server");
    res.set(kApiVersionHeader, kApiVersion);
    res.prepare_payload();
    if (state_->observer) {
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
      state_->observer(method_, res.result_int(), s);
    }
    response_ = std::make_shared<Response>(std::move(res));
    serializer_.emplace(*response_);
    write_some(keep_alive);
  }

  // Writes a piece at a time, each with a fresh deadline (a large download to
  // a slow but steady client is not cut).
  void write_some(bool keep_alive) {
    if (serializer_->is_done()) {
      serializer_.reset();
      response_.reset();
      if (!keep_alive) return linger_close();
      return read_header();
    }
    stream_.expires_after(limits().idle_timeout);
    http::async_write_some(stream_, *serializer_, [self = shared_from_this(), keep_alive](beast::error_code ec, std::size_t) {
      if (ec) return self->close();
      self->write_some(keep_alive);
    });
  }

  bool take_upload_slot() {
    if (state_->uploads.fetch_add(1) >= limits().max_concurrent_uploads) {
      --state_->uploads;
      return false;
    }
    holds_upload_slot_ = true;
    return true;
  }
  void release_upload_slot() {
    if (!holds_upload_slot_) return;
    holds_upload_slot_ = false;
    --state_->uploads;
    if (file_parser_) {  // a body that never completed: its spool file goes too
      file_parser_.reset();
      std::error_code ignored;
      std::filesystem::remove(spool_path_, ignored);
    }
  }

  void close() {
    beast::error_code ignored;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ignored);
    release_upload_slot();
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
      if (ec || self->drained_ > kMaxDrainBytes) return;  // the connection ends and the socket closes
      self->drain();
    });
  }
  static constexpr std::size_t kMaxDrainBytes = std::size_t{16} << 20;

  beast::tcp_stream stream_;
  std::string client_;
  std::shared_ptr<HttpServer::State> state_;
  beast::flat_buffer buffer_;
  std::optional<http::request_parser<http::empty_body>> header_parser_;
  std::optional<http::request_parser<http::string_body>> string_parser_;
  std::optional<http::request_parser<http::file_body>> file_parser_;
  std::filesystem::path spool_path_;
  bool holds_upload_slot_ = false;
  std::shared_ptr<Response> response_;
  std::optional<http::serializer<false, http::string_body>> serializer_;
  http::verb method_ = http::verb::unknown;
  unsigned version_ = 11;
  std::array<char, 16384> scratch_{};
  std::size_t drained_ = 0;
  std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
};

}  // namespace

void serve_connection(tcp::socket socket, std::string client, std::shared_ptr<HttpServer::State> state) {
  std::make_shared<Connection>(std::move(socket), std::move(client), std::move(state))->run();
}

}  // namespace curio::server
