#include "server/api/experiment_stream.h"

#include "server/api/stream_endpoint.h"

#include "json/json_text.h"
#include "server/errors/service_error.h"
#include "server/http/url.h"
#include "server/stream/websocket_viewer.h"
#include "server/wire/experiment_json.h"

namespace curio::server {

namespace {

constexpr std::string_view kPrefix = "/api/experiments/";

nlohmann::json frame_data(const ExperimentInfo& info, const std::vector<AggregateRow>& aggregate) {
  return {{"experiment", experiment_json(info)}, {"aggregate", aggregate_json(aggregate)}};
}

}  // namespace

void ExperimentStream::progress(const ExperimentInfo& info, const std::vector<AggregateRow>& aggregate,
                                std::optional<std::size_t> job) {
  nlohmann::json data = frame_data(info, aggregate);
  data["job"] = job ? nlohmann::json(*job) : nlohmann::json(nullptr);
  const std::string type = job ? "progress" : info.state == ExperimentState::kFinished ? "results" : "state";
  hub_.publish(info.id, type, json::json_text(data));
}

void ExperimentStream::gone(std::int64_t experiment, const std::string& reason) { hub_.close_session(experiment, reason); }

bool is_experiment_stream_target(std::string_view target) {
  return split_target(target).path.starts_with(kPrefix);
}

UpgradeHandler make_experiment_stream_endpoint(ExperimentService& experiments, StreamHub& hub,
                                               std::function<std::size_t()> open_viewers, QueueLimits queue,
                                               std::size_t max_viewers) {
  return [&experiments, &hub, open_viewers, queue, max_viewers](boost::beast::tcp_stream& stream,
                                                                Request& req) -> std::optional<Response> {
    const std::optional<std::int64_t> target_id = stream_target_id(split_target(req.target()).path, kPrefix);
    if (!target_id)
      return problem_response(http::status::not_found, "No stream here",
                              "an experiment's stream is served at /api/experiments/{id}/stream, {id} an experiment id",
                              req.version());
    const std::int64_t id = *target_id;
    if (!experiments.exists(id))
      return problem_response(http::status::not_found, "Unknown experiment",
                              "no experiment with id " + std::to_string(id) + ": GET /api/experiments lists them",
                              req.version());
    if (open_viewers() >= max_viewers) return too_many_viewers(max_viewers, req.version());
    auto viewer = std::make_shared<WebsocketViewer>(
        std::move(stream), hub, id,
        [&experiments, id] {
          try {
            return json::json_text(frame_data(experiments.info(id), experiments.aggregate(id)));
          } catch (const ServiceError&) {
            return std::string();  // deleted meanwhile: the viewer says goodbye
          }
        },
        WebsocketViewer::Snapshot{}, WebsocketViewer::Ending{}, queue);
    viewer->start(std::move(req));
    return std::nullopt;
  };
}

}  // namespace curio::server
