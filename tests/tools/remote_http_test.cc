// The HTTP client of `curio remote` against a scripted loopback peer: every
// exchange ends by its deadline, answers are bounded, downloads are all or
// nothing, the token goes out as a Bearer header (tools/remote/http_client).
#include <gtest/gtest.h>

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/read_until.hpp>
#include <boost/asio/streambuf.hpp>
#include <boost/asio/write.hpp>
#include <filesystem>
#include <fstream>
#include <thread>

#include "tools/remote/http_client.h"
#include "tools/remote/transport_error.h"

namespace curio::remote {
namespace {

namespace net = boost::asio;
using tcp = net::ip::tcp;
using namespace std::chrono_literals;

// Accepts one connection, reads the request's header, then answers with
// `reply` (or, if it is empty, holds the connection open without a word
// until `hold` has passed). The request header it read is kept.
class ScriptedPeer {
 public:
  explicit ScriptedPeer(std::string reply, std::chrono::milliseconds hold = 0ms)
      : acceptor_(io_, tcp::endpoint(net::ip::make_address("127.0.0.1"), 0)) {
    port_ = acceptor_.local_endpoint().port();
    thread_ = std::thread([this, reply = std::move(reply), hold] {
      tcp::socket socket(io_);
      boost::system::error_code ec;
      acceptor_.accept(socket, ec);
      if (ec) return;
      net::streambuf buffer;
      net::read_until(socket, buffer, "\r\n\r\n", ec);
      request_ = std::string(net::buffers_begin(buffer.data()), net::buffers_end(buffer.data()));
      if (reply.empty()) {
        std::this_thread::sleep_for(hold);
      } else {
        net::write(socket, net::buffer(reply), ec);
      }
      socket.shutdown(tcp::socket::shutdown_both, ec);
    });
  }
  ~ScriptedPeer() {
    thread_.join();
  }
  std::uint16_t port() const { return port_; }
  const std::string& request() const { return request_; }

 private:
  net::io_context io_;
  tcp::acceptor acceptor_;
  std::uint16_t port_ = 0;
  std::thread thread_;
  std::string request_;
};

HttpClient client(std::uint16_t port, ClientLimits limits = {}, std::string token = "") {
  return HttpClient(parse_server_url("http://127.0.0.1:" + std::to_string(port)), std::move(token), limits);
}

std::string reply(int status, const std::string& body, const std::string& type = "application/json") {
  return "HTTP/1.1 " + std::to_string(status) + " X\r\nContent-Type: " + type + "\r\nContent-Length: " +
         std::to_string(body.size()) + "\r\nRetry-After: 7\r\nConnection: close\r\n\r\n" + body;
}

TransportError::Kind failure_of(const std::function<void()>& call) {
  try {
    call();
  } catch (const TransportError& e) {
    return e.kind();
  }
  ADD_FAILURE() << "no TransportError";
  return TransportError::Kind::kBadAnswer;
}

TEST(HttpClientTest, AnswersCarryStatusTypeBodyAndHeaders) {
  ScriptedPeer peer(reply(422, R"({"title":"x"})", "application/problem+json; charset=utf-8"));
  HttpRequest request;
  request.method = "POST";
  request.path = "/api/sessions";
  request.body = "{}";
  request.content_type = "application/json";
  const HttpAnswer a = client(peer.port(), {}, "s3cret").send(request);
  EXPECT_EQ(a.status, 422);
  EXPECT_EQ(a.content_type, "application/problem+json");
  EXPECT_EQ(a.body, R"({"title":"x"})");
  EXPECT_EQ(a.retry_after, "7");
  EXPECT_NE(peer.request().find("POST /api/sessions HTTP/1.1\r\n"), std::string::npos);
  EXPECT_NE(peer.request().find("Authorization: Bearer s3cret\r\n"), std::string::npos);
  EXPECT_NE(peer.request().find("Host: 127.0.0.1:" + std::to_string(peer.port()) + "\r\n"), std::string::npos);
}

TEST(HttpClientTest, NothingListeningIsUnreachable) {
  std::uint16_t port = 0;
  {
    net::io_context io;
    tcp::acceptor a(io, tcp::endpoint(net::ip::make_address("127.0.0.1"), 0));
    port = a.local_endpoint().port();
  }  // closed: nothing listens there now
  EXPECT_EQ(failure_of([&] { client(port).send({}); }), TransportError::Kind::kUnreachable);
  EXPECT_EQ(failure_of([] { HttpClient(parse_server_url("http://no-such-host.invalid:1"), "", {}).send({}); }),
            TransportError::Kind::kUnreachable);
}

TEST(HttpClientTest, ASilentServerTimesOutByTheDeadline) {
  ScriptedPeer peer("", 2s);
  ClientLimits limits;
  limits.request_timeout = 300ms;
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(failure_of([&] { client(peer.port(), limits).send({}); }), TransportError::Kind::kTimeout);
  // Generous for a loaded machine; the peer holds the connection for 2 s.
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 1800ms);
}

TEST(HttpClientTest, AnAnswerOverTheBoundIsRefused) {
  ScriptedPeer peer(reply(200, std::string(4096, 'x')));
  ClientLimits limits;
  limits.max_answer_bytes = 1024;
  EXPECT_EQ(failure_of([&] { client(peer.port(), limits).send({}); }), TransportError::Kind::kBadAnswer);
}

TEST(HttpClientTest, ADownloadIsWrittenWholeOrNotAtAll) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("remote-http-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  {
    ScriptedPeer peer(reply(200, "a,b\n1,2\n", "text/csv"));
    const HttpAnswer a = client(peer.port()).download("/api/x", dir / "runs.csv");
    EXPECT_EQ(a.status, 200);
    std::ifstream in(dir / "runs.csv");
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "a,b\n1,2\n");
    EXPECT_FALSE(std::filesystem::exists(dir / "runs.csv.part"));
  }
  {
    ScriptedPeer peer(reply(409, R"({"title":"Not finished"})", "application/problem+json"));
    const HttpAnswer a = client(peer.port()).download("/api/x", dir / "plot.png");
    EXPECT_EQ(a.status, 409);
    EXPECT_EQ(a.body, R"({"title":"Not finished"})");
    EXPECT_FALSE(std::filesystem::exists(dir / "plot.png"));
  }
  {
    ScriptedPeer peer(reply(200, std::string(4096, 'x')));
    ClientLimits limits;
    limits.max_download_bytes = 1024;
    EXPECT_EQ(failure_of([&] { client(peer.port(), limits).download("/api/x", dir / "big.bin"); }),
              TransportError::Kind::kBadAnswer);
    EXPECT_FALSE(std::filesystem::exists(dir / "big.bin"));
    EXPECT_FALSE(std::filesystem::exists(dir / "big.bin.part"));
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace curio::remote
