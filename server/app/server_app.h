// curio-server assembled, HTTP listener aside: the data folder and its store,
// the map catalogue, the session service, the viewers' hub and every route.
// curio_server_main.cc, the tests, the benchmarks and the fuzzers all build
// the server through this one class, so they exercise what users run.
#pragma once

#include <boost/asio/thread_pool.hpp>
#include <filesystem>
#include <functional>
#include <memory>

#include "server/api/experiment_stream.h"
#include "server/api/health_routes.h"
#include "server/api/session_stream.h"
#include "server/http/http_server.h"
#include "server/maps/map_catalog.h"
#include "server/sessions/session_service.h"
#include "server/store/experiment_store.h"
#include "server/store/data_folder.h"
#include "server/stream/frame_queue.h"

namespace curio::server {

struct ServerOptions {
  std::filesystem::path data_dir = "var/server";
  std::filesystem::path vocab_dir;  // textons-1000.dict and orb-5000.dict
  std::filesystem::path openapi;    // served at /api/openapi.yaml
  unsigned workers = 2;
  MapLimits maps;
  std::size_t max_sessions = 64;            // not ended (created, running, paused, interrupted)
  std::size_t max_stored_sessions = 10000;  // in all
  bool results = true;  // compute sessions' results (summary.json, pictures, ...)
  // Experiments: limits and how many jobs run at once (parallel_jobs 0: one per worker).
  ExperimentServiceOptions experiments;
};

class ServerApp {
 public:
  // Opens (or creates) the data folder, cleaning what a crash left; throws
  // StoreError/std::runtime_error naming the folder if it cannot.
  explicit ServerApp(ServerOptions options);
  ~ServerApp();  // shutdown()
  ServerApp(const ServerApp&) = delete;
  ServerApp& operator=(const ServerApp&) = delete;

  // Queues extraction of the stored maps and restores the stored sessions (each once its map is ready).
  void start();
  // Stops the sessions (running ones become interrupted), says goodbye to every viewer and waits for the workers.
  void shutdown();

  const Router& router() const { return router_; }
  Router& router() { return router_; }
  MapCatalog& maps() { return *maps_; }
  SessionService& sessions() { return *sessions_; }
  ExperimentService& experiments() { return *experiments_; }
  StreamHub& hub() { return hub_; }
  HttpCounters& http_counters() { return http_; }
  // Every session event goes here (the streams are its first watcher); add more before sessions run.
  SessionEventsFanout& events() { return events_; }
  boost::asio::thread_pool& workers() { return workers_; }
  const DataFolder& folder() const { return folder_; }
  std::size_t temporaries_removed() const { return temporaries_removed_; }
  // The WebSocket endpoint for HttpServer.
  UpgradeHandler stream_endpoint(QueueLimits queue = {}, std::size_t max_viewers = 4096);
  // After shutdown(): calls `done` once every viewer of sessions and
  // experiments has had its goodbye and close go out (at once if there are
  // none). An empty function forgets the one given before.
  void when_viewers_gone(std::function<void()> done);

 private:
  ServerOptions options_;
  DataFolder folder_;
  std::size_t temporaries_removed_ = 0;
  boost::asio::thread_pool workers_;
  std::unique_ptr<Database> db_;
  std::unique_ptr<MapStore> map_store_;
  std::unique_ptr<SessionStore> session_store_;
  std::unique_ptr<MapCatalog> maps_;
  StreamHub hub_;
  SessionStream stream_{hub_};
  SessionEventsFanout events_;
  std::unique_ptr<SessionService> sessions_;
  // Experiments: their own store, stream hub (ids of their own) and service.
  std::unique_ptr<ExperimentStore> experiment_store_;
  StreamHub experiment_hub_;
  ExperimentStream experiment_stream_{experiment_hub_};
  std::unique_ptr<ExperimentService> experiments_;
  HttpCounters http_;
  Router router_;
  bool shut_down_ = false;
};

}  // namespace curio::server
