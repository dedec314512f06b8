// Experiments' progress as stream frames, over the same machinery as sessions'
// (StreamHub, WebsocketViewer) on a hub of their own: a hello with the
// experiment and its aggregate table, then a "progress" frame per finished job
// and a "state" frame per state change (a "results" frame when it has
// finished), each with the experiment and the aggregate so far. Frames carry
// the experiment's id in the envelope's "session" field (the envelope is shared).
// The endpoint serves ws://.../api/experiments/{id}/stream.
#pragma once

#include "server/experiments/experiment_service.h"
#include "server/http/http_server.h"
#include "server/stream/frame_queue.h"
#include "server/stream/stream_hub.h"

namespace curio::server {

class ExperimentStream : public ExperimentEvents {
 public:
  explicit ExperimentStream(StreamHub& hub) : hub_(hub) {}
  void progress(const ExperimentInfo& info, const std::vector<AggregateRow>& aggregate,
                std::optional<std::size_t> job) override;
  void gone(std::int64_t experiment, const std::string& reason) override;

 private:
  StreamHub& hub_;
};

// True for targets under /api/experiments/ (the ones make_experiment_stream_endpoint serves).
bool is_experiment_stream_target(std::string_view target);
// `open_viewers` counts every open stream (sessions' too), bounded by max_viewers.
UpgradeHandler make_experiment_stream_endpoint(ExperimentService& experiments, StreamHub& hub,
                                               std::function<std::size_t()> open_viewers, QueueLimits queue = {},
                                               std::size_t max_viewers = 4096);

}  // namespace curio::server
