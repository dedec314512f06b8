// What sessions tell whoever watches them (the stream adapter, tests), from
// the thread that did the work, in the order it happened for each session.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/grid/cell_grid.h"
#include "core/report/run_report.h"
#include "server/sessions/session_views.h"

namespace curio::server {

class SessionEvents {
 public:
  virtual ~SessionEvents() = default;
  // label_grid: the online label grid as a binary frame (see live_view.h).
  virtual void step(std::int64_t session, const CellGrid& grid, const StepView& step, const std::string& label_grid) = 0;
  virtual void state(std::int64_t session, SessionState state, const std::string& error) = 0;
  // report is null when the results could not be computed (error says why).
  virtual void results(std::int64_t session, std::int64_t map_id, const RunReport* report, const std::string& error) = 0;
  // The session has ended and no results will come (stopped before its first
  // step, failed, or a server without a results folder): what results would end ends here.
  virtual void ended_without_results(std::int64_t session) = 0;
  // The session is gone (deleted, or the server stops): viewers are told and let go.
  virtual void gone(std::int64_t session, const std::string& reason) = 0;
};

// Tells several watchers (the streams, and a test's recorder) the same events.
// Watchers are added before sessions run and outlive them.
class SessionEventsFanout : public SessionEvents {
 public:
  void add(SessionEvents* watcher) { watchers_.push_back(watcher); }
  void step(std::int64_t s, const CellGrid& g, const StepView& v, const std::string& grid) override {
    for (auto* w : watchers_) w->step(s, g, v, grid);
  }
  void state(std::int64_t s, SessionState st, const std::string& error) override {
    for (auto* w : watchers_) w->state(s, st, error);
  }
  void results(std::int64_t s, std::int64_t map, const RunReport* r, const std::string& error) override {
    for (auto* w : watchers_) w->results(s, map, r, error);
  }
  void ended_without_results(std::int64_t s) override {
    for (auto* w : watchers_) w->ended_without_results(s);
  }
  void gone(std::int64_t s, const std::string& reason) override {
    for (auto* w : watchers_) w->gone(s, reason);
  }

 private:
  std::vector<SessionEvents*> watchers_;
};

}  // namespace curio::server
