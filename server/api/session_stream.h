// Sessions' events as stream frames: each step, state change and result is
// turned into JSON once and published to the session's viewers (StreamHub),
// with the binary label grid after each step.
#pragma once

#include "server/sessions/session_events.h"
#include "server/stream/stream_hub.h"

namespace curio::server {

class SessionStream : public SessionEvents {
 public:
  explicit SessionStream(StreamHub& hub) : hub_(hub) {}
  void step(std::int64_t session, const CellGrid& grid, const StepView& step, const std::string& label_grid) override;
  void state(std::int64_t session, SessionState state, const std::string& error) override;
  void results(std::int64_t session, std::int64_t map_id, const RunReport* report, const std::string& error) override;
  void ended_without_results(std::int64_t session) override;
  void gone(std::int64_t session, const std::string& reason) override;

 private:
  StreamHub& hub_;
};

}  // namespace curio::server
