// What every session of a server shares: the workers its strand runs on, the
// maps, the store, whoever watches, where results go, and the counters the
// metrics read.
#pragma once

#include <atomic>
#include <boost/asio/thread_pool.hpp>
#include <filesystem>

#include "server/sessions/map_source.h"
#include "server/sessions/session_events.h"
#include "server/store/session_store.h"

namespace curio::server {

struct SessionCounters {
  std::atomic<std::uint64_t> steps{0}, late{0};
  std::atomic<std::uint64_t> replayed_steps{0};  // run again after a restart to rebuild a session
};

struct SessionContext {
  SessionContext(boost::asio::thread_pool& pool, MapSource& map_source, SessionStore* session_store)
      : workers(pool), maps(map_source), store(session_store) {}
  boost::asio::thread_pool& workers;
  MapSource& maps;
  SessionStore* store = nullptr;      // null: sessions are not kept across restarts
  SessionEvents* events = nullptr;    // null: nobody watches
  std::filesystem::path results_dir;  // empty: no results are computed
  std::filesystem::path batch_cache;  // where Z_b is cached (empty: not cached)
  std::filesystem::path scratch_dir;  // where labellings wait for the report (empty: in memory)
  bool early_evaluation = true;       // begin the results' labellings during the walk
  SessionCounters counters;
  std::atomic<bool> stopping{false};  // the server is shutting down: start no new work
};

}  // namespace curio::server
