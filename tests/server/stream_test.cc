// Sessions streamed over WebSocket on a loopback port, with real Beast clients.
#include <gtest/gtest.h>

#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <atomic>
#include <future>
#include <opencv2/imgcodecs.hpp>
#include <thread>

#include "server/app/server_app.h"
#include "server/stream/frame_queue.h"
#include "server/stream/stream_hub.h"
#include "server/stream/websocket_viewer.h"
#include "tests/core/test_data.h"
#include "tests/server/http_test_util.h"
#include "tests/server/test_app.h"

namespace curio::server {
namespace {

namespace net = boost::asio;
namespace beast = boost::beast;
namespace websocket = beast::websocket;
using tcp = net::ip::tcp;
using curio::testing::body_json;
using curio::testing::request;

TEST(FrameQueue, DropsTheOldestAndReportsHowMany) {
  FrameQueue q(QueueLimits{3});
  for (int i = 0; i < 5; ++i) q.push(std::make_shared<const std::string>(std::to_string(i)));
  EXPECT_EQ(q.size(), 3u);
  EXPECT_EQ(q.dropped_total(), 2u);
  const auto notice = q.pop();
  ASSERT_TRUE(notice);
  EXPECT_NE((*notice)->find("\"dropped\",\"count\":2"), std::string::npos);
  EXPECT_EQ(**q.pop(), "2");
  EXPECT_EQ(**q.pop(), "3");
  EXPECT_EQ(**q.pop(), "4");
  EXPECT_FALSE(q.pop());
}

TEST(FrameQueue, BoundsBytesAndKeepsOneWaitingSnapshot) {
  FrameQueue q(QueueLimits{1000, 1 << 20});
  const auto frame = [](std::size_t bytes) { return std::make_shared<const std::string>(bytes, 'x'); };
  // A viewer asking for snapshots faster than it reads holds one, not a hundred.
  for (int i = 0; i < 100; ++i) {
    q.push(frame(100'000), FrameRole::kSnapshot);
    q.push(frame(1'000), FrameRole::kSnapshotPart);  // its label grid
  }
  EXPECT_EQ(q.size(), 2u);
  EXPECT_EQ(q.dropped_total(), 0u);  // replaced, not lost
  // Frames beyond the byte bound push out the oldest live ones.
  for (int i = 0; i < 100; ++i) q.push(frame(100'000));
  EXPECT_LE(q.bytes(), std::size_t{1} << 20);
  EXPECT_GT(q.dropped_total(), 80u);
  // A frame larger than the bound is still sent, alone among the live ones.
  q.push(frame(3 << 20));
  EXPECT_EQ(q.size(), 3u);  // the waiting snapshot's two frames and it
  EXPECT_EQ(q.bytes(), (std::size_t{3} << 20) + 101'000);
}

TEST(FrameQueue, AWaitingSnapshotIsNeverDroppedForRoom) {
  // A viewer so slow that its queue holds one frame: its resync's hello and
  // label grid must still reach it, or it asks again for ever.
  FrameQueue q(QueueLimits{1});
  q.push(std::make_shared<const std::string>("live-0"));
  q.push(std::make_shared<const std::string>("hello"), FrameRole::kSnapshot);
  q.push(std::make_shared<const std::string>("grid"), FrameRole::kSnapshotPart);
  for (int i = 1; i <= 10; ++i) q.push(std::make_shared<const std::string>("live-" + std::to_string(i)));
  EXPECT_NE((**q.pop()).find("\"dropped\",\"count\":10"), std::string::npos);
  EXPECT_EQ(**q.pop(), "hello");
  EXPECT_EQ(**q.pop(), "grid");
  EXPECT_EQ(**q.pop(), "live-10");
  EXPECT_FALSE(q.pop());
}

TEST(StreamHub, TheLastConnectionToCloseIsHeardOnceAndAForgottenWaitIsNot) {
  StreamHub hub;
  int heard = 0;
  hub.when_no_connections([&] { ++heard; });
  EXPECT_EQ(heard, 1) << "with no connection open, at once";
  hub.connection_opened();
  hub.connection_opened();
  hub.when_no_connections([&] { ++heard; });
  hub.connection_closed();
  EXPECT_EQ(heard, 1) << "one connection is still open";
  hub.connection_closed();
  EXPECT_EQ(heard, 2);
  hub.connection_opened();
  hub.connection_closed();
  EXPECT_EQ(heard, 2) << "once, not every time the count reaches zero";
  hub.connection_opened();
  hub.when_no_connections([&] { ++heard; });
  hub.when_no_connections({});
  hub.connection_closed();
  EXPECT_EQ(heard, 2) << "forgotten";
}

TEST(ViewerMessages, OnlyAResyncIsAcceptedAndEveryOtherShapeIsExplained) {
  std::string error;
  EXPECT_EQ(parse_viewer_message(R"({"type":"resync"})", true, error), ViewerRequest::kResync);
  for (const char* bad : {R"({"type":123})", R"({"type":null})", R"({"type":true})", R"({"type":[1]})",
                          R"({"type":{}})", "{}", "[]", "42", R"("resync")", "not json", R"({"type":"hello"})",
                          R"({"type":"resync","extra":1})", "{\"type\":\"\xff\"}"}) {
    error.clear();
    EXPECT_EQ(parse_viewer_message(bad, true, error), ViewerRequest::kInvalid) << bad;
    EXPECT_NE(error.find("{\"type\":\"resync\"}"), std::string::npos) << bad;
  }
  EXPECT_EQ(parse_viewer_message(R"({"type":"resync"})", false, error), ViewerRequest::kInvalid);  // binary
}

class StreamTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(::testing::TempDir()) / ("stream-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    app_ = std::make_unique<ServerApp>(testing::test_options(dir_));
    app_->start();
    server_ = std::make_unique<HttpServer>(*io_, tcp::endpoint(net::ip::make_address("127.0.0.1"), 0), app_->router(),
                                           nullptr, HttpLimits{}, RequestObserver{}, app_->stream_endpoint(QueueLimits{8}));
    server_->start();
    for (int i = 0; i < 2; ++i) threads_.emplace_back([this] { io_->run(); });
    cv::Mat img(96, 96, CV_8UC3);
    cv::randu(img, 0, 255);
    std::vector<unsigned char> png;
    cv::imencode(".png", img, png);
    map_id_ = body_json(app_->router().handle(request(http::verb::post, "/api/maps?name=m", {png.begin(), png.end()})))["id"];
    app_->maps().wait_idle();
  }
  void TearDown() override {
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
  int create_paused(int steps) {
    const Response r = app_->router().handle(request(
        http::verb::post, "/api/sessions",
        nlohmann::json{{"map_id", map_id_}, {"steps", steps}, {"budget", 500}, {"period_ms", 1}, {"autostart", false}}
            .dump()));
    EXPECT_EQ(r.result(), http::status::created) << r.body();
    return body_json(r)["id"];
  }
  struct Client {
    net::io_context io;
    websocket::stream<beast::tcp_stream> ws{io};
    // Text frames as JSON; binary label grids as {"type":"grid", ...} with their header fields.
    nlohmann::json read() {
      beast::flat_buffer b;
      ws.read(b);
      const std::string bytes = beast::buffers_to_string(b.data());
      if (ws.got_text()) return nlohmann::json::parse(bytes);
      const auto u16 = [&](std::size_t at) { return static_cast<unsigned char>(bytes[at]) | static_cast<unsigned char>(bytes[at + 1]) << 8; };
      return {{"type", "grid"}, {"magic", bytes.substr(0, 4)}, {"steps", u16(8) | u16(10) << 16}, {"cols", u16(12)},
              {"rows", u16(14)}, {"size", bytes.size()}, {"first_label", u16(16)}};
    }
  };
  std::unique_ptr<Client> connect(int session, const std::string& origin = "") {
    return connect_to(server_->port(), session, origin);
  }
  std::unique_ptr<Client> connect_to(unsigned short port, int session, const std::string& origin = "") {
    auto c = std::make_unique<Client>();
    beast::get_lowest_layer(c->ws).connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), port));
    beast::get_lowest_layer(c->ws).expires_after(std::chrono::seconds(20));
    const std::string host = "127.0.0.1:" + std::to_string(port);
    c->ws.set_option(websocket::stream_base::decorator([origin](websocket::request_type& req) {
      if (!origin.empty()) req.set(http::field::origin, origin);
    }));
    c->ws.handshake(host, "/api/sessions/" + std::to_string(session) + "/stream");
    return c;
  }
  // Every frame until the server closes the stream, which must be a close, not an error.
  static std::vector<nlohmann::json> frames_until_close(Client& c) {
    std::vector<nlohmann::json> frames;
    try {
      for (;;) frames.push_back(c.read());
    } catch (const beast::system_error& e) {
      EXPECT_EQ(e.code(), websocket::error::closed) << e.code().message();
    }
    return frames;
  }
  static std::vector<std::string> types_of(const std::vector<nlohmann::json>& frames) {
    std::vector<std::string> types;
    for (const auto& f : frames) types.push_back(f["type"]);
    return types;
  }
  // A server whose streams are each one WebsocketViewer of `session` on `hub`
  // with these callbacks, so that a race with the session can be made
  // deterministic. Viewers leave their hub in their destructors: call
  // expect_viewers_let_go(hub) before the hub goes.
  std::unique_ptr<HttpServer> serve_viewers(StreamHub& hub, std::int64_t session, WebsocketViewer::Snapshot snapshot,
                                            WebsocketViewer::Ending ending) {
    const UpgradeHandler endpoint = [&hub, session, snapshot, ending](beast::tcp_stream& stream,
                                                                      Request& req) -> std::optional<Response> {
      auto viewer = std::make_shared<WebsocketViewer>(std::move(stream), hub, session, snapshot,
                                                      WebsocketViewer::Snapshot{}, ending);
      viewer->start(std::move(req));
      return std::nullopt;
    };
    auto server = std::make_unique<HttpServer>(*io_, tcp::endpoint(net::ip::make_address("127.0.0.1"), 0),
                                               app_->router(), nullptr, HttpLimits{}, RequestObserver{}, endpoint);
    server->start();
    return server;
  }
  static void expect_viewers_let_go(StreamHub& hub) {
    std::promise<void> let_go;
    hub.when_no_connections([&let_go] { let_go.set_value(); });
    EXPECT_EQ(let_go.get_future().wait_for(std::chrono::seconds(10)), std::future_status::ready);
  }

  std::filesystem::path dir_;
  // Before the app goes: handlers still queued own viewers, whose destructors leave the app's hub
  // (curio-server's main destroys its io_context before its ServerApp too).
  std::optional<net::io_context> io_{std::in_place};
  std::optional<net::executor_work_guard<net::io_context::executor_type>> work_{io_->get_executor()};
  std::unique_ptr<ServerApp> app_;
  std::unique_ptr<HttpServer> server_;
  std::vector<std::thread> threads_;
  int map_id_ = 0;
};

TEST_F(StreamTest, TwoViewersSeeIdenticalStepSequences) {
  const int id = create_paused(6);
  auto a = connect(id), b = connect(id);
  const auto hello_a = a->read(), hello_b = b->read();
  EXPECT_EQ(hello_a["type"], "hello");
  EXPECT_EQ(hello_a["data"]["state"], "created");
  EXPECT_EQ(hello_b["data"]["grid"]["cols"], 6);
  app_->router().handle(request(http::verb::post, "/api/sessions/" + std::to_string(id) + "/start"));
  const auto collect = [](Client& c) {
    std::vector<nlohmann::json> steps;
    for (int i = 0; i < 100; ++i) {
      const auto f = c.read();
      if (f["type"] == "step") steps.push_back(f);
      if (f["type"] == "state" && f["data"]["state"] == "finished") break;
    }
    return steps;
  };
  const auto sa = collect(*a), sb = collect(*b);
  // After each step came its binary label grid: 16-byte header, one u16 per cell.
  // A finished session's stream closes once its results are out, so the
  // snapshot is read by a viewer joining now (a resync on `a` would race the close).
  auto late = connect(id);
  const auto hello = late->read();
  EXPECT_EQ(hello["type"], "hello");
  const auto grid = late->read();
  EXPECT_EQ(grid["type"], "grid");
  EXPECT_EQ(grid["magic"], "CLG1");
  EXPECT_EQ(grid["steps"], 6);
  EXPECT_EQ(grid["size"], 16 + 6 * 6 * 2);
  ASSERT_EQ(sa.size(), 6u);
  ASSERT_EQ(sa.size(), sb.size());
  for (std::size_t i = 0; i < sa.size(); ++i) {
    EXPECT_EQ(sa[i], sb[i]);  // the same frame, serialised once
    EXPECT_EQ(sa[i]["data"]["step"], i);
    if (i > 0) {
      EXPECT_GT(sa[i]["seq"].get<int>(), sa[i - 1]["seq"].get<int>());
    }
  }
  // A resync request returns a fresh snapshot with the whole path (then its grid).
  a->ws.write(net::buffer(std::string(R"({"type":"resync"})")));
  auto snapshot = a->read();
  while (snapshot["type"] != "hello") snapshot = a->read();  // (the results frame may come first)
  EXPECT_EQ(snapshot["type"], "hello");
  EXPECT_EQ(snapshot["data"]["path"].size(), 6u);
}

TEST_F(StreamTest, PauseFreezesTheStream) {
  const int id = create_paused(100000);
  auto c = connect(id);
  EXPECT_EQ(c->read()["type"], "hello");
  app_->router().handle(request(http::verb::post, "/api/sessions/" + std::to_string(id) + "/start"));
  for (int steps = 0; steps < 3;)
    if (c->read()["type"] == "step") ++steps;
  app_->router().handle(request(http::verb::post, "/api/sessions/" + std::to_string(id) + "/pause"));
  // Drain until the "paused" state frame; after it, nothing more may come.
  for (int i = 0; i < 1000; ++i) {
    const auto f = c->read();
    if (f["type"] == "state" && f["data"]["state"] == "paused") break;
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // a step in flight may still land
  auto& socket = beast::get_lowest_layer(c->ws).socket();
  int after_pause = 0;
  while (socket.available() > 0)
    if (c->read()["type"] == "step") ++after_pause;
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  EXPECT_EQ(socket.available(), 0u) << "frames kept coming while paused";
  EXPECT_LE(after_pause, 1);  // at most the step that was already running
}

TEST_F(StreamTest, AViewerThatNeverReadsDoesNotStallTheSession) {
  const int id = create_paused(400);
  auto idle = connect(id);  // never reads
  app_->router().handle(request(http::verb::post, "/api/sessions/" + std::to_string(id) + "/start"));
  for (int i = 0; i < 4000; ++i) {
    if (body_json(app_->router().handle(request(http::verb::get, "/api/sessions/" + std::to_string(id))))["state"] ==
        "finished")
      break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  EXPECT_EQ(body_json(app_->router().handle(request(http::verb::get, "/api/sessions/" + std::to_string(id))))["steps_done"],
            400);
}

TEST_F(StreamTest, DeletingTheSessionSaysGoodbyeAndCloses) {
  const int id = create_paused(5);
  auto c = connect(id);
  EXPECT_EQ(c->read()["type"], "hello");
  app_->router().handle(request(http::verb::delete_, "/api/sessions/" + std::to_string(id)));
  nlohmann::json last;
  for (int i = 0; i < 10; ++i) {
    last = c->read();
    if (last["type"] == "goodbye") break;
  }
  EXPECT_EQ(last["type"], "goodbye");
  beast::flat_buffer b;
  beast::error_code ec;
  c->ws.read(b, ec);
  EXPECT_EQ(ec, websocket::error::closed);
}

TEST_F(StreamTest, ShutdownTellsEveryViewer) {
  // What curio-server does on SIGTERM/SIGINT: save sessions, then say goodbye.
  const int a = create_paused(5), b = create_paused(5);
  auto ca = connect(a), cb = connect(b);
  EXPECT_EQ(ca->read()["type"], "hello");
  EXPECT_EQ(cb->read()["type"], "hello");
  app_->shutdown();
  for (auto* c : {ca.get(), cb.get()}) {
    nlohmann::json last = nlohmann::json::object();
    for (int i = 0; i < 10 && last.value("type", "") != "goodbye"; ++i) last = c->read();
    EXPECT_EQ(last["type"], "goodbye");
    EXPECT_EQ(last["reason"], "the server is shutting down");
  }
}

TEST_F(StreamTest, AStoppingServerHearsWhenItsLastViewerHasLetGo) {
  // curio-server stops its I/O threads on this signal instead of polling the viewer count.
  const int a = create_paused(5), b = create_paused(5);
  auto ca = connect(a), cb = connect(b);
  EXPECT_EQ(ca->read()["type"], "hello");
  EXPECT_EQ(cb->read()["type"], "hello");
  app_->shutdown();
  std::promise<void> gone;
  std::future<void> heard = gone.get_future();
  app_->when_viewers_gone([&gone] { gone.set_value(); });
  // Each viewer's close waits for the client's answer, which comes only when it reads on.
  EXPECT_EQ(heard.wait_for(std::chrono::milliseconds(200)), std::future_status::timeout);
  for (auto* c : {ca.get(), cb.get()}) {
    beast::error_code ec;
    for (int i = 0; i < 10 && !ec; ++i) {
      beast::flat_buffer frame;
      c->ws.read(frame, ec);
    }
    EXPECT_EQ(ec, websocket::error::closed);
  }
  EXPECT_EQ(heard.wait_for(std::chrono::seconds(10)), std::future_status::ready);
}

TEST_F(StreamTest, AnyMessageIsAnsweredAndTheStreamGoesOn) {
  const int id = create_paused(3);
  auto c = connect(id);
  EXPECT_EQ(c->read()["type"], "hello");  // (no label grid before the first step)
  for (const char* message : {R"({"type":123})", R"({"type":null})", R"({"type":true})", R"({"type":[]})",
                              R"({"type":{}})", "[1,2]", "garbage"}) {
    c->ws.text(true);
    c->ws.write(net::buffer(std::string(message)));
    const auto answer = c->read();
    EXPECT_EQ(answer["type"], "error") << message;
  }
  c->ws.binary(true);
  c->ws.write(net::buffer(std::string("\x01\x02")));
  EXPECT_EQ(c->read()["type"], "error");
  c->ws.text(true);
  c->ws.write(net::buffer(std::string(R"({"type":"resync"})")));
  EXPECT_EQ(c->read()["type"], "hello");
}

TEST_F(StreamTest, AResyncFloodIsThrottled) {
  const int id = create_paused(3);
  auto c = connect(id);
  for (int i = 0; i < 40; ++i) c->ws.write(net::buffer(std::string(R"({"type":"resync"})")));
  int hellos = 0, refusals = 0;
  // Every answer, up to the one to a last, distinct message. (Not "while the
  // socket has bytes": the WebSocket stream buffers frames it has read past,
  // so that stopped early whenever the frames happened to split differently.)
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the queue drains into the socket meanwhile
  c->ws.write(net::buffer(std::string(R"({"type":"sentinel-7"})")));
  for (;;) {
    const auto f = c->read();
    if (f["type"] == "error" && f["detail"].get<std::string>().find("sentinel-7") != std::string::npos) break;
    hellos += f["type"] == "hello";
    refusals += f["type"] == "error";
    if (f["type"] == "dropped") refusals += f["count"].get<int>();  // this viewer's queue holds 8 frames
  }
  EXPECT_GE(refusals, 25);        // (how many the bucket refills meanwhile depends on the machine)
  EXPECT_LE(hellos, 1 + 4 + 2);  // the first, the burst, and what the time taken refills
}

TEST_F(StreamTest, AViewerOfAFinishedSessionGetsItsHelloResultsAndANormalClose) {
  const int id = create_paused(4);
  auto live = connect(id);  // watching while it runs: the results end its stream too
  EXPECT_EQ(live->read()["type"], "hello");
  app_->router().handle(request(http::verb::post, "/api/sessions/" + std::to_string(id) + "/start"));
  const auto seen = types_of(frames_until_close(*live));
  EXPECT_EQ(live->ws.reason().code, websocket::close_code::normal);
  ASSERT_GE(seen.size(), 3u);
  EXPECT_EQ(seen[seen.size() - 2], "results");
  EXPECT_EQ(seen.back(), "goodbye");
  for (int i = 0; i < 400 && !body_json(app_->router().handle(request(http::verb::get, "/api/sessions/" + std::to_string(id))))["results_ready"]; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  // Joining afterwards: before, a hello and then silence on an open socket.
  auto late = connect(id);
  const auto frames = frames_until_close(*late);
  EXPECT_EQ(late->ws.reason().code, websocket::close_code::normal);
  EXPECT_EQ(types_of(frames), (std::vector<std::string>{"hello", "grid", "results", "goodbye"}));
  ASSERT_EQ(frames.size(), 4u);
  EXPECT_EQ(frames[0]["data"]["state"], "finished");
  EXPECT_EQ(frames[2]["data"]["source"]["session"], id);
  EXPECT_TRUE(frames[2]["data"].contains("vs_batch"));
  EXPECT_EQ(frames[3]["reason"], "the session has ended");
}

TEST_F(StreamTest, AViewerOfASessionStoppedBeforeItsFirstStepIsClosedNormally) {
  const int id = create_paused(4);
  auto live = connect(id);
  EXPECT_EQ(live->read()["type"], "hello");
  app_->router().handle(request(http::verb::post, "/api/sessions/" + std::to_string(id) + "/stop"));
  // Before: the "finished" state frame, then an open socket for ever (no results come).
  const auto types = types_of(frames_until_close(*live));
  EXPECT_EQ(live->ws.reason().code, websocket::close_code::normal);
  EXPECT_EQ(types, (std::vector<std::string>{"state", "goodbye"}));
}

// CI found this race: the stop landed after the viewer's hello was made and
// before its ending was judged, so the viewer was closed at once and the stop's
// state frame, published a moment later, was dropped. Here the session "ends"
// inside the snapshot, deterministically; its state frame and close then come
// from the hub, as the session's strand sends them.
TEST_F(StreamTest, ASessionThatEndsWhileItsHelloIsMadeIsHeardOfFromTheHub) {
  StreamHub hub;
  constexpr std::int64_t kSession = 7;
  std::atomic<bool> ended{false};
  const auto server = serve_viewers(
      hub, kSession,
      [&ended] {
        ended = true;  // the stop's state change, synchronous in the request that asks for it
        return std::string(R"({"state":"created"})");
      },
      [&ended]() -> std::optional<std::string> { return ended ? std::optional<std::string>("") : std::nullopt; });
  auto c = connect_to(server->port(), kSession);
  EXPECT_EQ(c->read()["type"], "hello");
  hub.publish(kSession, "state", R"({"state":"stopped"})");
  hub.close_session(kSession, "the session has ended", CloseKind::kEnded);
  EXPECT_EQ(types_of(frames_until_close(*c)), (std::vector<std::string>{"state", "goodbye"}));
  expect_viewers_let_go(hub);
  server->stop();
}

// A session deleted between the upgrade and the hello: no snapshot, and its
// ending reads as "no results will come". The viewer is let go as gone.
TEST_F(StreamTest, ASessionDeletedWhileItsViewerJoinsIsGoneNotEnded) {
  StreamHub hub;
  constexpr std::int64_t kSession = 8;
  const auto server = serve_viewers(
      hub, kSession, [] { return std::string(); }, []() -> std::optional<std::string> { return std::string(); });
  auto c = connect_to(server->port(), kSession);
  const auto frames = frames_until_close(*c);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0]["type"], "goodbye");
  EXPECT_EQ(frames[0]["reason"], "the session no longer exists");
  EXPECT_EQ(c->ws.reason().code, websocket::close_code::going_away);
  expect_viewers_let_go(hub);
  server->stop();
}

TEST_F(StreamTest, AForeignOriginIsA403ThatSaysWhy) {
  const int id = create_paused(5);
  beast::tcp_stream s(*io_);
  s.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), server_->port()));
  http::request<http::string_body> req{http::verb::get, "/api/sessions/" + std::to_string(id) + "/stream", 11};
  req.set(http::field::host, "127.0.0.1:" + std::to_string(server_->port()));
  req.set(http::field::connection, "Upgrade");
  req.set(http::field::upgrade, "websocket");
  req.set(http::field::sec_websocket_key, "dGhlIHNhbXBsZSBub25jZQ==");
  req.set(http::field::sec_websocket_version, "13");
  req.set(http::field::origin, "http://evil.example");
  s.expires_after(std::chrono::seconds(10));
  http::write(s, req);
  beast::flat_buffer buffer;
  http::response<http::string_body> res;
  http::read(s, buffer, res);
  EXPECT_EQ(res.result(), http::status::forbidden);  // not a 404 naming the URL it used
  EXPECT_EQ(res[http::field::content_type], "application/problem+json");
  EXPECT_NE(res.body().find("http://evil.example"), std::string::npos) << res.body();
}

TEST_F(StreamTest, ForeignOriginsAndUnknownSessionsAreRefused) {
  const int id = create_paused(5);
  EXPECT_THROW(connect(id, "http://evil.example"), beast::system_error);
  EXPECT_THROW(connect(999), beast::system_error);
  EXPECT_NO_THROW(connect(id, "http://127.0.0.1:" + std::to_string(server_->port())));
}

}  // namespace
}  // namespace curio::server
