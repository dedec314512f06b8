// curio-server under load on loopback, in one process: REST reads per second
// over kept-alive connections, and 16 sessions × 4 viewers at 5 steps/s
// (budget mode) — late steps, delivery latency from publication to a viewer's
// receipt, dropped frames — plus a session's own memory per map word.
// Run: build/bench/curio_bench_server
#include <boost/asio/connect.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/websocket.hpp>
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <thread>

#include "server/app/server_app.h"
#include "server/http/http_server.h"

namespace net = boost::asio;
namespace beast = boost::beast;
namespace websocket = beast::websocket;
using tcp = net::ip::tcp;
using namespace curio::server;

int main() {
  const auto dir = std::filesystem::temp_directory_path() / ("curio-server-bench-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  net::io_context io;
  net::executor_work_guard<net::io_context::executor_type> work(io.get_executor());
  // The server as curio-server assembles it (store included), without result
  // files: this measures stepping and streaming.
  ServerOptions options;
  options.data_dir = dir;
  options.vocab_dir = CURIO_SOURCE_DIR "/data/vocab";
  options.workers = 2;
  options.results = false;
  ServerApp app(options);
  app.start();
  const Router& router = app.router();
  // All clients come from 127.0.0.1 here: the per-client cap is lifted to
  // measure capacity (the cap itself is tested in tests/server).
  HttpLimits limits;
  limits.max_connections_per_client = limits.max_connections;
  HttpServer server(io, tcp::endpoint(net::ip::make_address("127.0.0.1"), 0), router, nullptr, limits, {},
                    app.stream_endpoint());
  server.start();
  std::thread io_thread([&] { io.run(); });
  const auto port = server.port();

  // A 512×512 map (262 k texton words + ORB).
  cv::Mat img(512, 512, CV_8UC3);
  cv::randu(img, 0, 255);
  std::vector<unsigned char> png;
  cv::imencode(".png", img, png);
  Request up{http::verb::post, "/api/maps?name=bench", 11};
  up.body().assign(png.begin(), png.end());
  up.prepare_payload();
  router.handle(up);
  app.maps().wait_idle();
  const auto words = app.maps().words(1, 16);

  // 1. REST reads: 4 client threads, kept-alive, 5000 GETs each.
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::thread> clients;
  for (int c = 0; c < 4; ++c)
    clients.emplace_back([port] {
      net::io_context cio;
      beast::tcp_stream s(cio);
      s.connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), port));
      beast::flat_buffer b;
      for (int i = 0; i < 5000; ++i) {
        http::request<http::empty_body> req{http::verb::get, "/api/maps/1", 11};
        req.set(http::field::host, "127.0.0.1");
        http::write(s, req);
        http::response<http::string_body> res;
        http::read(s, b, res);
      }
    });
  for (auto& t : clients) t.join();
  const double rest_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("REST reads: %.0f requests/s (20000 GET /api/maps/1 on 4 kept-alive connections, %.2f s)\n",
              20000 / rest_s, rest_s);

  // 2. 16 sessions × 4 viewers, 5 steps/s, 40 steps each (8 s).
  std::vector<int> ids;
  for (int i = 0; i < 16; ++i) {
    Request req{http::verb::post, "/api/sessions", 11};
    req.body() = nlohmann::json{{"map_id", 1}, {"steps", 40}, {"budget", 20000}, {"period_ms", 200},
                                {"seed", i + 1}, {"autostart", false}}
                     .dump();
    req.prepare_payload();
    ids.push_back(nlohmann::json::parse(router.handle(req).body())["id"]);
  }
  std::mutex m;
  std::vector<double> latency_ms;
  std::size_t frames = 0;
  std::vector<std::thread> viewers;
  std::atomic<int> connected{0};
  for (int id : ids)
    for (int v = 0; v < 4; ++v)
      viewers.emplace_back([&, id, port] {
        net::io_context cio;
        websocket::stream<beast::tcp_stream> ws(cio);
        beast::get_lowest_layer(ws).connect(tcp::endpoint(net::ip::make_address("127.0.0.1"), port));
        ws.handshake("127.0.0.1", "/api/sessions/" + std::to_string(id) + "/stream");
        ++connected;
        for (;;) {
          beast::flat_buffer b;
          beast::error_code ec;
          ws.read(b, ec);
          if (ec) return;
          if (!ws.got_text()) continue;  // the binary label grids
          const auto now = std::chrono::duration_cast<std::chrono::microseconds>(
                               std::chrono::steady_clock::now().time_since_epoch())
                               .count();
          const auto f = nlohmann::json::parse(beast::buffers_to_string(b.data()));
          std::lock_guard<std::mutex> lock(m);
          if (f["type"] == "step") {
            latency_ms.push_back((now - f["sent_us"].get<long long>()) / 1000.0);
            ++frames;
          }
          if (f["type"] == "state" && f["data"]["state"] == "finished") return;
        }
      });
  while (connected < 64) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  for (int id : ids) {
    Request req{http::verb::post, "/api/sessions/" + std::to_string(id) + "/start", 11};
    router.handle(req);
  }
  for (auto& t : viewers) t.join();
  std::sort(latency_ms.begin(), latency_ms.end());
  Request metrics_request{http::verb::get, "/api/metrics", 11};
  const std::string metrics = router.handle(metrics_request).body();
  const auto value = [&](const std::string& name) {
    const auto at = metrics.find("\n" + name + " ");
    return at == std::string::npos ? std::string("?") : metrics.substr(at + name.size() + 2, metrics.find('\n', at + 1) - at - name.size() - 2);
  };
  std::printf("16 sessions x 4 viewers, 5 steps/s, budget 20k tokens: %zu frames received; "
              "delivery latency p50 %.2f ms, p99 %.2f ms, max %.2f ms; steps %s, late steps %s, dropped frames %s\n",
              frames, latency_ms[latency_ms.size() / 2], latency_ms[latency_ms.size() * 99 / 100], latency_ms.back(),
              value("curio_session_steps_total").c_str(), value("curio_session_late_steps_total").c_str(),
              value("curio_dropped_frames_total").c_str());
  // 3. 1,000 idle viewers on one session: held, and the memory they cost.
  const auto rss_kib = [] {
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);)
      if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
    return 0L;
  };
  {
    const long before = rss_kib();
    net::io_context cio;
    std::vector<std::unique_ptr<websocket::stream<beast::tcp_stream>>> idle;
    std::atomic<int> held{0};
    for (int i = 0; i < 1000; ++i) {
      idle.push_back(std::make_unique<websocket::stream<beast::tcp_stream>>(cio));
      auto* ws = idle.back().get();
      beast::get_lowest_layer(*ws).async_connect(
          tcp::endpoint(net::ip::make_address("127.0.0.1"), port), [ws, &held, id = ids[0]](beast::error_code ec) {
            if (ec) return;
            ws->async_handshake("127.0.0.1", "/api/sessions/" + std::to_string(id) + "/stream",
                                [&held](beast::error_code e) {
                                  if (!e) ++held;
                                });
          });
    }
    cio.run_for(std::chrono::seconds(20));
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    std::printf("idle viewers: %d of 1000 connected and held (server side %zu); memory +%.1f MiB (%.1f KiB each, "
                "client and server in this process)\n",
                held.load(), app.hub().viewers(), (rss_kib() - before) / 1024.0, (rss_kib() - before) / 1000.0);
  }

  // 4. A session's own memory beyond the shared words: labels + counts.
  curio::ExplorationParams p;
  curio::Exploration run(words, p);
  std::printf("session memory: %.2f bytes per map word (labels and counts; the map's words are shared)\n",
              static_cast<double>(run.model().memory_bytes()) / words->num_words());

  app.shutdown();
  server.stop();
  work.reset();
  io.stop();
  io_thread.join();
  std::filesystem::remove_all(dir);
  return 0;
}
