// A whole curio-server on an ephemeral loopback port, as curio_server_main.cc
// assembles it (store, maps, sessions, streams, HTTP), for tests that must go
// through real sockets: raw bytes, slow clients, several client addresses.
#pragma once

#include <boost/asio/connect.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <opencv2/imgcodecs.hpp>
#include <thread>

#include "server/app/server_app.h"
#include "server/http/http_server.h"
#include "tests/server/test_app.h"

namespace curio::testing {

namespace net = boost::asio;
namespace beast = boost::beast;
using tcp = net::ip::tcp;
using server::http::verb;

class LiveServer {
 public:
  explicit LiveServer(const std::string& name, server::HttpLimits limits = {}, server::MapLimits maps = {})
      : dir_(std::filesystem::path(::testing::TempDir()) / (name + "-" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(dir_);
    server::ServerOptions options = test_options(dir_);
    options.maps = maps;
    app_ = std::make_unique<server::ServerApp>(options);
    app_->start();
    limits.spool_dir = app_->folder().scratch();
    server_ = std::make_unique<server::HttpServer>(*io_, tcp::endpoint(net::ip::make_address("127.0.0.1"), 0),
                                                   app_->router(), nullptr, limits, server::RequestObserver{},
                                                   app_->stream_endpoint());
    server_->start();
    for (int i = 0; i < 2; ++i) threads_.emplace_back([this] { io_->run(); });
  }
  ~LiveServer() {
    app_->shutdown();
    server_->stop();
    work_.reset();
    io_->stop();
    for (auto& t : threads_) t.join();
    server_.reset();
    io_.reset();
    app_.reset();
    std::filesystem::remove_all(dir_);
  }

  unsigned short port() const { return server_->port(); }
  std::string host() const { return "127.0.0.1:" + std::to_string(port()); }
  server::Router& router() { return app_->router(); }
  server::MapCatalog& maps() { return app_->maps(); }
  server::ServerApp& app() { return *app_; }
  const server::DataFolder& folder() const { return app_->folder(); }
  const std::filesystem::path& dir() const { return dir_; }

  // A connected client socket; `from` picks the local address (any 127.x.y.z is loopback).
  std::unique_ptr<beast::tcp_stream> connect(const std::string& from = "127.0.0.1") {
    auto s = std::make_unique<beast::tcp_stream>(client_io_);
    s->socket().open(tcp::v4());
    s->socket().bind(tcp::endpoint(net::ip::make_address(from), 0));
    s->connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), port()));
    return s;
  }

  // One request on a fresh connection, with this server's Host unless the
  // request names another.
  server::http::response<server::http::string_body> send(server::http::request<server::http::string_body> req,
                                                          beast::tcp_stream* on = nullptr) {
    std::unique_ptr<beast::tcp_stream> own;
    if (!on) own = connect(), on = own.get();
    if (req[server::http::field::host].empty()) req.set(server::http::field::host, host());
    req.prepare_payload();
    on->expires_after(std::chrono::seconds(20));
    server::http::write(*on, req);
    beast::flat_buffer buffer;
    server::http::response<server::http::string_body> res;
    server::http::read(*on, buffer, res);
    return res;
  }
  server::http::response<server::http::string_body> send(verb method, const std::string& target,
                                                          std::string body = "") {
    server::http::request<server::http::string_body> req{method, target, 11};
    req.body() = std::move(body);
    return send(std::move(req));
  }

  // Raw bytes on a fresh connection; what the server answered (until it closed or 5 s passed).
  std::string raw(const std::string& bytes) {
    auto s = connect();
    net::write(s->socket(), net::buffer(bytes));
    std::string out;
    beast::error_code ec;
    s->expires_after(std::chrono::seconds(5));
    for (;;) {
      char buf[4096];
      const std::size_t n = s->read_some(net::buffer(buf), ec);
      out.append(buf, n);
      if (ec) break;
    }
    return out;
  }

  // Uploads a random-texture PNG map and waits until its words are extracted; its id.
  std::int64_t upload_map(int width = 96, int height = 96) {
    cv::Mat img(height, width, CV_8UC3);
    cv::randu(img, 0, 255);
    std::vector<unsigned char> png;
    cv::imencode(".png", img, png);
    const auto res = send(verb::post, "/api/maps?name=m", {png.begin(), png.end()});
    app_->maps().wait_idle();
    return nlohmann::json::parse(res.body())["id"].get<std::int64_t>();
  }

  bool healthy() { return send(verb::get, "/api/health").result() == server::http::status::ok; }

 private:
  std::filesystem::path dir_;
  // Before the app goes: handlers still queued own viewers, whose destructors leave the app's hub
  // (curio-server's main destroys its io_context before its ServerApp too).
  std::optional<net::io_context> io_{std::in_place};
  net::io_context client_io_;
  std::optional<net::executor_work_guard<net::io_context::executor_type>> work_{io_->get_executor()};
  std::unique_ptr<server::ServerApp> app_;
  std::unique_ptr<server::HttpServer> server_;
  std::vector<std::thread> threads_;
};

}  // namespace curio::testing
