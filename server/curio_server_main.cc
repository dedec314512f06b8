// curio-server: hosts maps (and, next, exploration sessions) over HTTP on
// 127.0.0.1 by default, data kept in an embedded store.
#include <CLI/CLI.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/thread_pool.hpp>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <thread>

#include "core/image/gimp_pattern.h"
#include "core/util/allocator_tuning.h"
#include "core/world/texture_mosaic.h"
#include "server/app/map_service.h"
#include "server/app/session_manager.h"
#include "server/app/stream_endpoint.h"
#include "server/http/http_server.h"

namespace {

std::string encode_png(const cv::Mat& m) {
  std::vector<unsigned char> out;
  cv::imencode(".png", m, out);
  return {out.begin(), out.end()};
}

// Uploads the demo maps into an empty store: a mosaic of real textures with its
// labels, and NASA's Blue Marble (both from scripts/fetch-data.sh).
void add_demo_maps(curio::server::MapStore& store, curio::server::MapService& service, const std::string& data) {
  if (!store.list().empty()) return;
  std::vector<cv::Mat> textures;
  for (const char* name : {"Plant_leaves", "Wood_walnut", "Stone_granite1", "Water_ice"})
    textures.push_back(curio::load_gimp_pattern(data + "/textures/" + name + ".pat"));
  curio::WorldParams p;
  p.cols = p.rows = 64;
  p.cell_px = 16;
  p.alpha = 0.01;
  const auto mosaic = curio::make_texture_mosaic(textures, p, 4);
  const auto m = store.add("texture-mosaic", mosaic.image.cols, mosaic.image.rows, "PNG", encode_png(mosaic.image));
  store.set_labels(m.id, encode_png(mosaic.labels));
  std::ifstream in(data + "/maps/bluemarble.jpg", std::ios::binary);
  const std::string jpeg{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  store.add("blue-marble", 2700, 1350, "JPEG", jpeg);
  service.resume_pending();
}

}  // namespace

int main(int argc, char** argv) {
  curio::keep_large_allocations_in_heap();
  CLI::App app{"curio-server: exploration sessions over uploaded maps, over HTTP"};
  std::string bind = "127.0.0.1", data_dir = "var/server", static_root = CURIO_SOURCE_DIR "/web";
  std::string vocab = CURIO_SOURCE_DIR "/data/vocab", demo_data = CURIO_SOURCE_DIR "/var/data";
  unsigned short port = 8080;
  unsigned io_threads = 2, workers = std::max(1u, std::thread::hardware_concurrency());
  bool demo = false;
  curio::server::ServiceLimits limits;
  curio::server::HttpLimits http_limits;
  std::size_t upload_mib = limits.max_upload_bytes >> 20;
  app.add_option("--bind", bind, "address to listen on (127.0.0.1: this machine only)")->capture_default_str();
  app.add_option("--port", port, "TCP port (0: any free port)")->capture_default_str();
  app.add_option("--data", data_dir, "data directory (SQLite store and files)")->capture_default_str();
  app.add_option("--static", static_root, "static root served at /")->capture_default_str();
  app.add_option("--vocab", vocab, "directory with textons-1000.dict and orb-5000.dict")->capture_default_str();
  app.add_option("--io-threads", io_threads, "threads running network I/O")->check(CLI::Range(1u, 64u))->capture_default_str();
  app.add_option("--workers", workers, "threads for word extraction and sampling")->check(CLI::Range(1u, 256u))->capture_default_str();
  app.add_option("--max-upload-mib", upload_mib, "largest upload accepted")->check(CLI::Range(1, 4096))->capture_default_str();
  app.add_option("--max-connections", http_limits.max_connections, "open connections at most")->capture_default_str();
  std::uint64_t max_image_mp = limits.image.max_pixels / 1'000'000;
  std::size_t header_kib = http_limits.max_header_bytes / 1024, max_viewers = 4096, queue_frames = 64;
  int idle_s = static_cast<int>(http_limits.idle_timeout.count());
  curio::server::SessionLimits session_limits;
  app.add_option("--max-image-mp", max_image_mp, "largest map accepted, in megapixels")->check(CLI::Range(1, 1000))->capture_default_str();
  app.add_option("--max-header-kib", header_kib, "largest request header")->check(CLI::Range(1, 1024))->capture_default_str();
  app.add_option("--idle-timeout-s", idle_s, "close connections idle this long")->check(CLI::Range(1, 3600))->capture_default_str();
  app.add_option("--max-sessions", session_limits.max_sessions, "sessions held at once")->check(CLI::Range(1, 100000))->capture_default_str();
  app.add_option("--max-viewers", max_viewers, "open stream viewers at once")->check(CLI::Range(1, 1000000))->capture_default_str();
  app.add_option("--viewer-queue", queue_frames, "frames queued per viewer before the oldest are dropped")->check(CLI::Range(1, 100000))->capture_default_str();
  app.add_option("--token", http_limits.access_token,
                 "require this access token for every change and every stream (default: none; "
                 "also read from $CURIO_TOKEN)")
      ->envname("CURIO_TOKEN");
  app.add_flag("--demo", demo, "upload the demo maps into an empty store (needs scripts/fetch-data.sh)");
  app.add_option("--demo-data", demo_data, "where scripts/fetch-data.sh put the imagery")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  limits.max_upload_bytes = upload_mib << 20;
  limits.image.max_pixels = max_image_mp * 1'000'000;
  http_limits.max_header_bytes = header_kib * 1024;
  http_limits.idle_timeout = std::chrono::seconds(idle_s);
  limits.openapi_path = CURIO_SOURCE_DIR "/api/openapi.yaml";

  try {
    namespace net = boost::asio;
    net::io_context io;
    net::thread_pool pool(workers);
    curio::server::MapStore store(data_dir);
    curio::server::MapService maps(store, pool, curio::features::load_texton_dictionary(vocab + "/textons-1000.dict"),
                                   curio::features::load_orb_dictionary(vocab + "/orb-5000.dict"), limits);
    curio::server::Router router;
    maps.register_routes(router);
    curio::server::SessionStore session_store(data_dir);
    session_limits.results_dir = data_dir + "/sessions";
    session_limits.batch_cache = data_dir + "/cache";
    curio::server::SessionManager sessions(io, pool, maps, session_limits, &session_store);
    curio::server::StreamHub hub;
    sessions.set_stream_hub(&hub);
    maps.add_metrics_source([&sessions] { return sessions.metrics_text(); });
    sessions.register_routes(router);
    maps.resume_pending();
    if (demo) add_demo_maps(store, maps, demo_data);
    // Sessions come back once their maps' words are extracted; a thread of its
    // own, because waiting on the pool from inside the pool could deadlock it.
    maps.add_health_field("sessions_restored", [&sessions] { return sessions.restored(); });
    std::thread restorer([&] {
      maps.wait_idle();
      sessions.restore();
    });
    curio::server::StaticFiles files(static_root);
    auto& metrics = maps.metrics();
    curio::server::HttpServer server(io, {net::ip::make_address(bind), port}, router, &files, http_limits,
                                     [&metrics](auto, unsigned status, double seconds) {
                                       ++metrics.requests;
                                       if (status >= 400) ++metrics.errors;
                                       metrics.latency_micros_total += static_cast<std::uint64_t>(seconds * 1e6);
                                     },
                                     curio::server::make_stream_endpoint(sessions, hub, queue_frames, max_viewers));
    server.start();
    std::printf("curio-server listening on http://%s:%u (data in %s)\n", bind.c_str(), server.port(), data_dir.c_str());
    std::fflush(stdout);
    net::signal_set signals(io, SIGINT, SIGTERM);
    signals.async_wait([&](auto, int) {
      std::printf("curio-server: shutting down\n");
      sessions.shutdown();
      hub.close_all("the server is shutting down");
      server.stop();
      io.stop();
    });
    std::vector<std::thread> threads;
    for (unsigned i = 1; i < io_threads; ++i) threads.emplace_back([&io] { io.run(); });
    io.run();
    for (auto& t : threads) t.join();
    restorer.join();
    pool.join();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "curio-server: %s\n", e.what());
    return 1;
  }
  return 0;
}
