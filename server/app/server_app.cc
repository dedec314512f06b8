#include "server/app/server_app.h"

#include "core/features/dictionaries.h"
#include "server/api/catalogue_routes.h"
#include "server/api/experiment_routes.h"
#include "server/api/map_routes.h"
#include "server/api/session_routes.h"
#include "server/api/stream_endpoint.h"
#include "server/log/logger.h"

namespace curio::server {

ServerApp::ServerApp(ServerOptions options)
    : options_(std::move(options)), folder_{options_.data_dir}, temporaries_removed_(prepare_data_folder(folder_)),
      workers_(options_.workers) {
  db_ = std::make_unique<Database>(folder_.root);
  map_store_ = std::make_unique<MapStore>(*db_, folder_);
  session_store_ = std::make_unique<SessionStore>(*db_, folder_);
  maps_ = std::make_unique<MapCatalog>(*map_store_, workers_,
                                       features::load_texton_dictionary((options_.vocab_dir / "textons-1000.dict").string()),
                                       features::load_orb_dictionary((options_.vocab_dir / "orb-5000.dict").string()),
                                       options_.maps);
  SessionServiceOptions sessions;
  sessions.max_sessions = options_.max_sessions;
  sessions.max_stored_sessions = options_.max_stored_sessions;
  if (options_.results) {
    sessions.results_dir = folder_.sessions();
    sessions.batch_cache = folder_.cache();
    sessions.scratch_dir = folder_.scratch();
  }
  sessions_ = std::make_unique<SessionService>(workers_, *maps_, sessions, session_store_.get());
  events_.add(&stream_);
  sessions_->set_events(&events_);
  add_health_routes(router_, *maps_, *sessions_, &hub_, http_);
  add_catalogue_routes(router_, options_.openapi);
  add_map_routes(router_, *maps_, workers_, *sessions_);
  add_session_routes(router_, *sessions_);
  experiment_store_ = std::make_unique<ExperimentStore>(*db_, folder_);
  ExperimentServiceOptions experiments = options_.experiments;
  if (experiments.parallel_jobs == 0) experiments.parallel_jobs = std::max(1u, options_.workers);
  experiments.results_dir = folder_.experiments();
  experiments.batch_cache = folder_.cache();
  experiments_ = std::make_unique<ExperimentService>(workers_, *maps_, experiments, experiment_store_.get());
  experiments_->set_events(&experiment_stream_);
  add_experiment_routes(router_, *experiments_);
  if (temporaries_removed_ > 0)
    log_info("store", "removed " + std::to_string(temporaries_removed_) + " temporary files left by an earlier run");
}

ServerApp::~ServerApp() { shutdown(); }

void ServerApp::start() {
  maps_->resume_pending();
  sessions_->restore();
  experiments_->restore();
}

void ServerApp::shutdown() {
  if (shut_down_) return;
  shut_down_ = true;
  sessions_->shutdown();
  experiments_->shutdown();
  hub_.close_all("the server is shutting down");
  experiment_hub_.close_all("the server is shutting down");
  maps_->wait_idle();
  workers_.join();
}

void ServerApp::when_viewers_gone(std::function<void()> done) {
  if (!done) {
    hub_.when_no_connections({});
    experiment_hub_.when_no_connections({});
    return;
  }
  // No viewer connects after shutdown (the server stops accepting first), so
  // one hub after the other sees every last one.
  hub_.when_no_connections([this, done] { experiment_hub_.when_no_connections(done); });
}

UpgradeHandler ServerApp::stream_endpoint(QueueLimits queue, std::size_t max_viewers) {
  const auto open = [this] { return hub_.viewers() + experiment_hub_.viewers(); };
  UpgradeHandler sessions = make_stream_endpoint(*sessions_, hub_, queue, max_viewers);
  UpgradeHandler experiments = make_experiment_stream_endpoint(*experiments_, experiment_hub_, open, queue, max_viewers);
  return [sessions, experiments](boost::beast::tcp_stream& stream, Request& req) {
    return is_experiment_stream_target(req.target()) ? experiments(stream, req) : sessions(stream, req);
  };
}

}  // namespace curio::server
