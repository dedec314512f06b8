#include "server/api/experiment_routes.h"

#include "core/explore/planner.h"
#include "json/json_text.h"
#include "json/parameters_json.h"
#include "server/api/json_body.h"
#include "server/errors/service_error.h"
#include "server/wire/experiment_json.h"

namespace curio::server {
namespace {

std::int64_t experiment_id(const RouteMatch& m) { return path_id(m, "experiment"); }

// ?format=json (the default) or csv.
bool wants_csv(const RouteMatch& m) {
  const auto it = m.query.find("format");
  if (it == m.query.end() || it->second == "json") return false;
  if (it->second == "csv") return true;
  throw ServiceError(ServiceError::Kind::kBadRequest, "Unknown format",
                     "format '" + it->second + "' is not served: use format=json or format=csv");
}

Response csv_response(std::string text, const std::string& filename) {
  return download_response(std::move(text), "text/csv", filename);
}

nlohmann::json parameters_listing() {
  nlohmann::json lists = nlohmann::json::array();
  for (const params::Spec& s : experiment_list_fields()) {
    nlohmann::json j = json::spec_json(s);
    j["type"] = "list";
    lists.push_back(std::move(j));
  }
  nlohmann::json planners = nlohmann::json::object();
  for (const auto& p : planner_catalogue()) planners[p.name] = json::table_json(p.params);
  return {{"lists", lists}, {"parameters", json::table_json(experiment_parameters())}, {"planner_params", planners}};
}

}  // namespace

void add_experiment_routes(Router& router, ExperimentService& experiments) {
  router.add(http::verb::get, "/api/experiment-parameters",
             [](const Request&, const RouteMatch&) { return json_response(http::status::ok, parameters_listing()); });
  router.add(http::verb::post, "/api/experiments", [&experiments](const Request& req, const RouteMatch&) {
    const ExperimentInfo info =
        experiments.create(parse_experiment_request(raw_body(req, "experiment"), experiments.options().limits));
    Response r = json_response(http::status::created, experiment_json(info));
    r.set(http::field::location, "/api/experiments/" + std::to_string(info.id));
    return r;
  });
  router.add(http::verb::get, "/api/experiments", [&experiments](const Request&, const RouteMatch&) {
    nlohmann::json list = nlohmann::json::array();
    for (const ExperimentInfo& i : experiments.list()) list.push_back(experiment_json(i));
    return json_response(http::status::ok, {{"experiments", list}});
  });
  router.add(http::verb::get, "/api/experiments/{id}", [&experiments](const Request&, const RouteMatch& m) {
    return json_response(http::status::ok, experiment_json(experiments.info(experiment_id(m))));
  });
  router.add(http::verb::post, "/api/experiments/{id}/{action}", [&experiments](const Request&, const RouteMatch& m) {
    const std::int64_t id = experiment_id(m);
    const std::string& name = m.params.at("action");
    const auto action = parse_experiment_action(name);
    if (!action) {
      experiments.info(id);  // unknown experiments first
      std::string names;
      for (const ExperimentAction a : all_experiment_actions()) names += (names.empty() ? "" : ", ") + to_string(a);
      throw ServiceError(ServiceError::Kind::kNotFound, "Unknown action",
                         "'" + name + "' is not an experiment action: use " + names);
    }
    return json_response(http::status::accepted, experiment_json(experiments.control(id, *action)));
  });
  router.add(
      http::verb::get, "/api/experiments/{id}/runs",
      [&experiments](const Request&, const RouteMatch& m) {
        const std::int64_t id = experiment_id(m);
        const CsvTable table = experiments.runs(id);  // an unknown experiment is a 404 before the query is judged
        const bool csv = wants_csv(m);
        if (csv) return csv_response(csv_text(table), "experiment-" + std::to_string(id) + "-runs.csv");
        return json_response(http::status::ok, runs_json(table));
      },
      {.query = {"format"}});
  router.add(
      http::verb::get, "/api/experiments/{id}/aggregate",
      [&experiments](const Request&, const RouteMatch& m) {
        const std::int64_t id = experiment_id(m);
        const auto rows = experiments.aggregate(id);
        const bool csv = wants_csv(m);
        if (csv) return csv_response(aggregate_csv(rows), "experiment-" + std::to_string(id) + "-aggregate.csv");
        return json_response(http::status::ok, {{"metrics", aggregated_metrics()}, {"rows", aggregate_json(rows)}});
      },
      {.query = {"format"}});
  router.add(http::verb::get, "/api/experiments/{id}/jobs", [&experiments](const Request&, const RouteMatch& m) {
    return json_response(http::status::ok, {{"jobs", jobs_json(experiments.jobs(experiment_id(m)))}});
  });
  router.add(http::verb::get, "/api/experiments/{id}/results/{file}", [&experiments](const Request&, const RouteMatch& m) {
    const std::int64_t id = experiment_id(m);
    const std::string& file = m.params.at("file");
    return file_download(experiments.results_file(id, file), "experiment-" + std::to_string(id) + "-" + file);
  });
  router.add(http::verb::delete_, "/api/experiments/{id}", [&experiments](const Request& req, const RouteMatch& m) {
    experiments.remove(experiment_id(m));
    return Response{http::status::no_content, req.version()};
  });
}

}  // namespace curio::server
