// An experiment's progress over a real WebSocket: a hello with the experiment
// and its aggregate, a progress frame per finished job whose aggregate grows,
// a results frame at the end, and a goodbye when it is deleted; an unknown
// experiment's stream is a 404 that says so.
#include <gtest/gtest.h>

#include "tests/server/live_server.h"

namespace curio::testing {
namespace {

namespace websocket = beast::websocket;

struct Viewer {
  net::io_context io;
  websocket::stream<beast::tcp_stream> ws{io};
  nlohmann::json read() {
    beast::flat_buffer b;
    ws.read(b);
    return nlohmann::json::parse(beast::buffers_to_string(b.data()));
  }
};

std::unique_ptr<Viewer> watch(LiveServer& server, const std::string& target) {
  auto v = std::make_unique<Viewer>();
  beast::get_lowest_layer(v->ws).connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), server.port()));
  beast::get_lowest_layer(v->ws).expires_after(std::chrono::seconds(60));
  v->ws.handshake(server.host(), target);
  return v;
}

TEST(ExperimentStream, ProgressFramesThenResultsThenGoodbye) {
  LiveServer server("experiment-stream");
  const auto map = server.upload_map(96, 96);
  const nlohmann::json spec = {{"map_ids", {map}}, {"planners", {"random-walk", "stochastic-coverage"}},
                               {"lengths", {2, 5}}, {"restarts", 2}, {"K", 3}, {"budget", 2000}, {"batch_sweeps", 10}};
  // Queued behind a first experiment, so the viewer is there before any of its jobs finish.
  nlohmann::json first = spec;
  first["budget"] = 60000;
  first["lengths"] = {40};
  const auto a = server.send(verb::post, "/api/experiments", first.dump());
  ASSERT_EQ(a.result(), server::http::status::created) << a.body();
  const auto b = server.send(verb::post, "/api/experiments", spec.dump());
  const int id = nlohmann::json::parse(b.body())["id"];
  auto viewer = watch(server, "/api/experiments/" + std::to_string(id) + "/stream");
  const auto hello = viewer->read();
  EXPECT_EQ(hello["type"], "hello");
  EXPECT_EQ(hello["session"], id);  // the shared envelope carries the experiment's id
  EXPECT_EQ(hello["data"]["experiment"]["id"], id);
  EXPECT_TRUE(hello["data"]["aggregate"].is_array());

  std::vector<nlohmann::json> progress;
  nlohmann::json results;
  for (int i = 0; i < 50 && results.is_null(); ++i) {
    const auto f = viewer->read();
    if (f["type"] == "progress") progress.push_back(f);
    if (f["type"] == "results") results = f;
  }
  ASSERT_EQ(progress.size(), 4u);
  for (std::size_t i = 0; i < progress.size(); ++i) {
    EXPECT_EQ(progress[i]["data"]["experiment"]["progress"]["jobs_done"], i + 1);
    EXPECT_TRUE(progress[i]["data"]["job"].is_number());
  }
  ASSERT_FALSE(results.is_null());
  EXPECT_EQ(results["data"]["experiment"]["state"], "finished");
  EXPECT_EQ(results["data"]["aggregate"].size(), 4u);  // 2 planners × 2 lengths
  EXPECT_EQ(results["data"]["aggregate"][0]["metrics"]["mi_batch_words"]["n"], 2);
  EXPECT_TRUE(results["data"]["aggregate"][0]["metrics"]["mi_truth_words"]["mean"].is_null());  // no labels

  server.send(verb::delete_, "/api/experiments/" + std::to_string(id));
  EXPECT_EQ(viewer->read()["type"], "goodbye");

  const auto unknown = server.send([&] {
    server::http::request<server::http::string_body> req{verb::get, "/api/experiments/999/stream", 11};
    req.set(server::http::field::connection, "upgrade");
    req.set(server::http::field::upgrade, "websocket");
    req.set(server::http::field::sec_websocket_version, "13");
    req.set(server::http::field::sec_websocket_key, "dGhlIHNhbXBsZSBub25jZQ==");
    return req;
  }());
  EXPECT_EQ(unknown.result(), server::http::status::not_found);
  EXPECT_NE(unknown.body().find("no experiment with id 999"), std::string::npos) << unknown.body();
}

}  // namespace
}  // namespace curio::testing
