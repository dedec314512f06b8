// The HTTP server on an ephemeral loopback port, driven by a real Beast client.
#include <gtest/gtest.h>

#include <boost/asio/connect.hpp>
#include <boost/beast/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <fstream>
#include <thread>

#include "server/app/server_app.h"
#include "server/http/api_version.h"
#include "server/http/http_server.h"
#include "tests/core/test_data.h"
#include "tests/server/test_app.h"

namespace curio::server {
namespace {

namespace net = boost::asio;
namespace beast = boost::beast;
using tcp = net::ip::tcp;

class Loopback : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(::testing::TempDir()) / ("loopback-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_ / "web");
    std::ofstream(dir_ / "web" / "index.html") << "<p>curio</p>";
    ServerOptions options = testing::test_options(dir_ / "data");
    options.maps.max_upload_bytes = 1 << 20;
    app_ = std::make_unique<ServerApp>(options);
    app_->start();
    files_ = std::make_unique<StaticFiles>(dir_ / "web");
    HttpLimits http_limits;
    http_limits.max_header_bytes = 4096;
    if (std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()).find("Token") != std::string::npos)
      http_limits.guard.access_token = "s3cret";
    server_ = std::make_unique<HttpServer>(*io_, tcp::endpoint(net::ip::make_address("127.0.0.1"), 0), app_->router(),
                                           files_.get(), http_limits);
    server_->start();
    thread_ = std::thread([this] { io_->run(); });
  }
  void TearDown() override {
    server_->stop();
    io_->stop();
    thread_.join();
    server_.reset();
    io_.reset();
    app_.reset();
    std::filesystem::remove_all(dir_);
  }

  // One request on a fresh connection (or on `stream` to test keep-alive).
  http::response<http::string_body> send(http::verb method, const std::string& target, std::string body = "",
                                         beast::tcp_stream* stream = nullptr, const std::string& authorization = "") {
    net::io_context client;
    beast::tcp_stream own(client);
    beast::tcp_stream& s = stream ? *stream : own;
    if (!stream) s.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), server_->port()));
    http::request<http::string_body> req{method, target, 11};
    req.set(http::field::host, "127.0.0.1");
    if (!authorization.empty()) req.set(http::field::authorization, authorization);
    req.body() = std::move(body);
    req.prepare_payload();
    http::write(s, req);
    beast::flat_buffer buffer;
    http::response<http::string_body> res;
    http::read(s, buffer, res);
    return res;
  }

  std::filesystem::path dir_;
  // Before the app goes: handlers still queued own viewers, whose destructors leave the app's hub
  // (curio-server's main destroys its io_context before its ServerApp too).
  std::optional<net::io_context> io_{std::in_place};
  std::unique_ptr<ServerApp> app_;
  std::unique_ptr<StaticFiles> files_;
  std::unique_ptr<HttpServer> server_;
  std::thread thread_;
};

TEST_F(Loopback, ServesTheApiAndTheStaticRoot) {
  const auto health = send(http::verb::get, "/api/health");
  EXPECT_EQ(health.result(), http::status::ok);
  EXPECT_EQ(health[http::field::content_type], "application/json");
  const auto page = send(http::verb::get, "/");
  EXPECT_EQ(page.body(), "<p>curio</p>");
  EXPECT_EQ(send(http::verb::get, "/../data/curio.sqlite").result(), http::status::not_found);
}

TEST_F(Loopback, EveryResponseNamesTheApiVersion) {
  const auto health = send(http::verb::get, "/api/health");
  EXPECT_EQ(nlohmann::json::parse(health.body())["api_version"], kApiVersion);
  for (const char* target : {"/api/health", "/api/nothing-here", "/", "/api/maps/x"})
    EXPECT_EQ(send(http::verb::get, target)[kApiVersionHeader], kApiVersion) << target;
  EXPECT_EQ(send(http::verb::post, "/api/maps")[kApiVersionHeader], kApiVersion);  // refused before any route
}

TEST_F(Loopback, UploadThenReadOverOneKeptAliveConnection) {
  cv::Mat m(40, 60, CV_8UC3);
  cv::randu(m, 0, 255);
  std::vector<unsigned char> bytes;
  cv::imencode(".png", m, bytes);
  net::io_context client;
  beast::tcp_stream stream(client);
  stream.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), server_->port()));
  const auto created = send(http::verb::post, "/api/maps?name=looped", {bytes.begin(), bytes.end()}, &stream);
  ASSERT_EQ(created.result(), http::status::accepted) << created.body();
  app_->maps().wait_idle();
  const auto listed = send(http::verb::get, "/api/maps", "", &stream);
  EXPECT_NE(listed.body().find("\"looped\""), std::string::npos);
  EXPECT_NE(listed.body().find("\"ready\""), std::string::npos);
}

TEST_F(Loopback, OversizedBodiesAndHeadersAreRefused) {
  const auto big = send(http::verb::post, "/api/maps?name=big", std::string(2 << 20, 'x'));
  EXPECT_EQ(big.result(), http::status::payload_too_large);
  EXPECT_EQ(big[http::field::content_type], "application/problem+json");
  const auto small_route = send(http::verb::get, "/api/health", std::string(100 * 1024, 'x'));
  EXPECT_EQ(small_route.result(), http::status::payload_too_large);

  net::io_context client;
  beast::tcp_stream s(client);
  s.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), server_->port()));
  http::request<http::string_body> req{http::verb::get, "/api/health", 11};
  req.set("X-Padding", std::string(8000, 'p'));
  http::write(s, req);
  beast::flat_buffer buffer;
  http::response<http::string_body> res;
  http::read(s, buffer, res);
  EXPECT_EQ(res.result(), http::status::request_header_fields_too_large);
}

TEST_F(Loopback, TokenGuardsChangesButNotReads) {
  EXPECT_EQ(send(http::verb::get, "/api/health").result(), http::status::ok);
  const auto refused = send(http::verb::post, "/api/maps?name=x", "GIF89a");
  EXPECT_EQ(refused.result(), http::status::unauthorized);
  EXPECT_NE(refused.body().find("Bearer"), std::string::npos);
  EXPECT_EQ(send(http::verb::post, "/api/maps?name=x", "GIF89a", nullptr, "Bearer s3cret").result(),
            http::status::unsupported_media_type);  // past the token check
  EXPECT_EQ(send(http::verb::post, "/api/maps?name=x", "GIF89a", nullptr, "Bearer wrong").result(),
            http::status::unauthorized);
}

TEST_F(Loopback, GarbageDoesNotCrashTheServer) {
  {
    net::io_context client;
    tcp::socket socket(client);
    socket.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), server_->port()));
    net::write(socket, net::buffer(std::string("NOT HTTP AT ALL\r\n\r\n\x01\x02\x03")));
    beast::error_code ec;
    socket.shutdown(tcp::socket::shutdown_both, ec);
  }
  EXPECT_EQ(send(http::verb::get, "/api/health").result(), http::status::ok);
}

}  // namespace
}  // namespace curio::server
