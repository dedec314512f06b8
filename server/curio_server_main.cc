// curio-server: hosts maps and exploration sessions over HTTP on 127.0.0.1 by
// default, data kept in an embedded store.
#include <CLI/CLI.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/thread_pool.hpp>
#include <chrono>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <thread>

#include "core/image/gimp_pattern.h"
#include "core/util/allocator_tuning.h"
#include "core/world/texture_mosaic.h"
#include "server/app/server_app.h"
#include "server/http/http_server.h"
#include "server/log/logger.h"

namespace {

using curio::server::log_error;
using curio::server::log_info;
using curio::server::log_warn;

std::string encode_png(const cv::Mat& m) {
  std::vector<unsigned char> out;
  cv::imencode(".png", m, out);
  return {out.begin(), out.end()};
}

// Uploads the demo maps into an empty store: a mosaic of real textures with its
// labels, and NASA's Blue Marble (both from scripts/fetch-data.sh).
void add_demo_maps(curio::server::MapCatalog& maps, const std::string& data) {
  if (!maps.list().empty()) return;
  std::vector<cv::Mat> textures;
  for (const char* name : {"Plant_leaves", "Wood_walnut", "Stone_granite1", "Water_ice"})
    textures.push_back(curio::load_gimp_pattern(data + "/textures/" + name + ".pat"));
  curio::WorldParams p;
  p.cols = p.rows = 64;
  p.cell_px = 16;
  p.alpha = 0.01;
  const auto mosaic = curio::make_texture_mosaic(textures, p, 4);
  auto image = curio::server::memory_upload(encode_png(mosaic.image));
  const auto m = maps.add("texture-mosaic", *image);
  auto labels = curio::server::memory_upload(encode_png(mosaic.labels));
  maps.set_labels(m.id, *labels);
  std::ifstream in(data + "/maps/bluemarble.jpg", std::ios::binary);
  auto jpeg = curio::server::memory_upload({std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()});
  maps.add("blue-marble", *jpeg);
}

// io_context::run, kept going if a handler lets an exception escape: it is
// logged, and the server goes on serving everyone else.
void run_io(boost::asio::io_context& io) {
  for (;;) {
    try {
      io.run();
      return;
    } catch (const std::exception& e) {
      log_error("io", std::string("a network handler failed and was dropped: ") + e.what());
    } catch (...) {
      log_error("io", "a network handler failed and was dropped");
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  curio::keep_large_allocations_in_heap();
  CLI::App app{"curio-server: exploration sessions over uploaded maps, over HTTP"};
  std::string bind = "127.0.0.1", data_dir = "var/server", static_root = CURIO_SOURCE_DIR "/web";
  std::string vocab = CURIO_SOURCE_DIR "/data/vocab", demo_data = CURIO_SOURCE_DIR "/var/data";
  std::string log_level = "info";
  std::vector<std::string> allow_hosts;
  unsigned short port = 8080;
  unsigned io_threads = 2, workers = std::max(1u, std::thread::hardware_concurrency());
  bool demo = false;
  curio::server::MapLimits limits;
  curio::server::HttpLimits http_limits;
  curio::server::QueueLimits queue;
  std::size_t upload_mib = limits.max_upload_bytes >> 20, queue_kib = queue.max_bytes >> 10;
  app.add_option("--bind", bind, "address to listen on (127.0.0.1: this machine only)")->capture_default_str();
  app.add_option("--port", port, "TCP port (0: any free port)")->capture_default_str();
  app.add_option("--data", data_dir, "data directory (SQLite store and files)")->capture_default_str();
  app.add_option("--static", static_root, "static root served at /")->capture_default_str();
  app.add_option("--vocab", vocab, "directory with textons-1000.dict and orb-5000.dict")->capture_default_str();
  app.add_option("--io-threads", io_threads, "threads running network I/O")->check(CLI::Range(1u, 64u))->capture_default_str();
  app.add_option("--workers", workers, "threads for word extraction and sampling")->check(CLI::Range(1u, 256u))->capture_default_str();
  app.add_option("--max-upload-mib", upload_mib, "largest upload accepted")->check(CLI::Range(1, 4096))->capture_default_str();
  app.add_option("--max-uploads", http_limits.max_concurrent_uploads, "uploads received at once (more: 503)")
      ->check(CLI::Range(1, 1024))
      ->capture_default_str();
  app.add_option("--max-connections", http_limits.max_connections, "open connections at most")->capture_default_str();
  app.add_option("--max-connections-per-client", http_limits.max_connections_per_client,
                 "open connections from one address at most")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  std::uint64_t max_image_mp = limits.image.max_pixels / 1'000'000;
  std::size_t header_kib = http_limits.max_header_bytes / 1024, max_viewers = 4096;
  int idle_s = static_cast<int>(http_limits.idle_timeout.count());
  int header_s = static_cast<int>(http_limits.header_timeout.count());
  std::size_t max_sessions = 64, max_stored_sessions = 10000;
  app.add_option("--max-image-mp", max_image_mp, "largest map accepted, in megapixels")->check(CLI::Range(1, 1000))->capture_default_str();
  app.add_option("--max-header-kib", header_kib, "largest request header")->check(CLI::Range(1, 1024))->capture_default_str();
  app.add_option("--header-timeout-s", header_s,
                 "a request's header must arrive within this long (also how long idle connections are kept)")
      ->check(CLI::Range(1, 3600))
      ->capture_default_str();
  app.add_option("--idle-timeout-s", idle_s, "cut a body or response that makes no progress for this long")
      ->check(CLI::Range(1, 3600))
      ->capture_default_str();
  app.add_option("--max-sessions", max_sessions,
                 "sessions not yet ended (created, running, paused, interrupted) at once; finished ones do not count")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  app.add_option("--max-stored-sessions", max_stored_sessions, "sessions kept in all, finished ones included")
      ->check(CLI::Range(1, 10000000))
      ->capture_default_str();
  curio::server::ExperimentServiceOptions experiments;
  app.add_option("--max-experiments", experiments.max_experiments, "experiments held at once, whatever their state")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  app.add_option("--max-active-experiments", experiments.max_active, "experiments queued or running at once")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  app.add_option("--max-running-experiments", experiments.max_running, "experiments running at once (the rest wait)")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_option("--experiment-jobs", experiments.parallel_jobs,
                 "experiment jobs on the workers at once, over all experiments (0: one per worker)")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  app.add_option("--max-experiment-jobs", experiments.limits.max_jobs, "jobs (maps x planners x restarts) per experiment")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  app.add_option("--max-viewers", max_viewers, "open stream viewers at once")->check(CLI::Range(1, 1000000))->capture_default_str();
  app.add_option("--viewer-queue", queue.max_frames, "frames queued per viewer before the oldest are dropped")->check(CLI::Range(1, 100000))->capture_default_str();
  app.add_option("--viewer-queue-kib", queue_kib, "bytes queued per viewer before the oldest frames are dropped")
      ->check(CLI::Range(64, 1 << 20))
      ->capture_default_str();
  app.add_option("--token", http_limits.guard.access_token,
                 "require this access token for every change and every stream (default: none; "
                 "also read from $CURIO_TOKEN)")
      ->envname("CURIO_TOKEN");
  app.add_option("--allow-host", allow_hosts,
                 "another host name this server answers to (besides localhost, 127.0.0.1, [::1] and the bound "
                 "address); repeat for several")
      ->take_all();
  app.add_option("--log-level", log_level, "debug, info, warn, error or off")
      ->check(CLI::IsMember({"debug", "info", "warn", "error", "off"}))
      ->capture_default_str();
  app.add_flag("--demo", demo, "upload the demo maps into an empty store (needs scripts/fetch-data.sh)");
  app.add_option("--demo-data", demo_data, "where scripts/fetch-data.sh put the imagery")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  curio::server::set_log_level(*curio::server::parse_log_level(log_level));
  limits.max_upload_bytes = upload_mib << 20;
  limits.image.max_pixels = max_image_mp * 1'000'000;
  http_limits.max_header_bytes = header_kib * 1024;
  http_limits.idle_timeout = std::chrono::seconds(idle_s);
  http_limits.header_timeout = std::chrono::seconds(header_s);
  http_limits.guard.allowed_hosts =
      curio::server::default_allowed_hosts(bind, {allow_hosts.begin(), allow_hosts.end()});
  queue.max_bytes = queue_kib << 10;

  namespace net = boost::asio;
  boost::system::error_code address_error;
  const auto address = net::ip::make_address(bind, address_error);
  if (address_error) {
    std::fprintf(stderr, "curio-server: --bind %s is not an IP address (%s)\n", bind.c_str(),
                 address_error.message().c_str());
    return 1;
  }
  if (!address.is_loopback() && http_limits.guard.access_token.empty())
    log_warn("server", "listening on " + bind + " WITHOUT an access token: anyone who can reach this address can "
                       "upload, start and delete. Start with --token (or $CURIO_TOKEN) to require one.");
  if (http_limits.guard.allowed_hosts.empty())
    log_warn("server", "answering to any Host name (a wildcard bind without --allow-host): pages on other sites "
                       "can reach this server through DNS rebinding; name this machine's hosts with --allow-host");

  try {
    curio::server::ServerOptions options;
    options.data_dir = data_dir;
    options.vocab_dir = vocab;
    options.openapi = CURIO_SOURCE_DIR "/api/openapi.yaml";
    options.workers = workers;
    options.maps = limits;
    options.max_sessions = max_sessions;
    options.max_stored_sessions = max_stored_sessions;
    options.experiments = experiments;
    curio::server::ServerApp server_app(options);
    http_limits.spool_dir = server_app.folder().scratch();
    net::io_context io;
    curio::server::StaticFiles files(static_root);
    auto& counters = server_app.http_counters();
    // Bound before anything runs in the background, so a busy port ends here cleanly.
    curio::server::HttpServer server(io, {address, port}, server_app.router(), &files, http_limits,
                                     [&counters](auto, unsigned status, double seconds) { counters.count(status, seconds); },
                                     server_app.stream_endpoint(queue, max_viewers));
    if (demo) add_demo_maps(server_app.maps(), demo_data);
    server_app.start();
    server.start();
    std::printf("curio-server listening on http://%s:%u (data in %s)\n", bind.c_str(), server.port(), data_dir.c_str());
    std::fflush(stdout);
    net::signal_set signals(io, SIGINT, SIGTERM);
    // After shutdown() every viewer has its goodbye and a close queued: the I/O
    // threads stop once those have gone out (the viewers have let go), or after
    // a grace period — stopping at once cut every viewer off without a word.
    net::steady_timer grace(io);
    signals.async_wait([&](auto, int) {
      log_info("server", "shutting down");
      server_app.shutdown();
      server.stop();
      grace.expires_after(std::chrono::seconds(2));
      grace.async_wait([&io](auto) { io.stop(); });
      server_app.when_viewers_gone([&io] { io.stop(); });
    });
    std::vector<std::jthread> threads;
    for (unsigned i = 1; i < io_threads; ++i) threads.emplace_back([&io] { run_io(io); });
    run_io(io);
    threads.clear();
    // Viewers still held by queued handlers go with the io_context, after it stopped.
    server_app.when_viewers_gone({});
  } catch (const std::exception& e) {
    std::fprintf(stderr, "curio-server: %s\n", e.what());
    return 1;
  }
  return 0;
}
