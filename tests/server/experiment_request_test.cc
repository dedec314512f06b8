// Experiment requests are checked where they enter, once: every refusal names
// the field at fault, unknown names come with the closest known one, and the
// limits say what they are.
#include <gtest/gtest.h>

#include "json/parameters_json.h"
#include "server/errors/service_error.h"
#include "server/experiments/experiment_request.h"

namespace curio::server {
namespace {

nlohmann::json valid() {
  return {{"map_ids", {1}}, {"planners", {"random-walk"}}, {"lengths", {2, 4}}, {"restarts", 2}};
}

// The field the request is refused for, with its message.
std::pair<std::string, std::string> refusal_of(const nlohmann::json& body, ExperimentLimits limits = {}) {
  try {
    parse_experiment_request(json::raw_value(body), limits);
  } catch (const ServiceError& e) {
    EXPECT_EQ(e.kind(), ServiceError::Kind::kInvalid);
    return {e.field(), e.what()};
  }
  ADD_FAILURE() << "accepted " << body.dump();
  return {};
}

TEST(ExperimentRequest, TakesTheSweepsChoicesAndSharedRunParameters) {
  nlohmann::json body = valid();
  body["K"] = 4;
  body["budget"] = 3000;
  body["seed"] = 9;
  body["planners"] = {"random-walk", "word-surprise:momentum=0",
                      {{"planner", "topic-perplexity"}, {"planner_params", {{"min_d2", 0.5}}}}};
  const ExperimentRequest r = parse_experiment_request(json::raw_value(body));
  EXPECT_EQ(r.map_ids, std::vector<std::int64_t>{1});
  EXPECT_EQ(r.planners, (std::vector<std::string>{"random-walk", "word-surprise:momentum=0", "topic-perplexity:min_d2=0.5"}));
  EXPECT_EQ(r.lengths, (std::vector<int>{2, 4}));
  EXPECT_EQ(r.restarts, 2);
  EXPECT_EQ(r.seed, 9u);
  EXPECT_EQ(r.values.integer("K"), 4);
  EXPECT_EQ(r.values.integer("budget"), 3000);
  EXPECT_EQ(r.values.text("mode"), "budget");
  EXPECT_EQ(r.jobs(), 6u);
}

TEST(ExperimentRequest, UnknownNamesAreRefusedWithTheClosestOne) {
  nlohmann::json body = valid();
  body["lenghts"] = {3};
  const auto [field, message] = refusal_of(body);
  EXPECT_EQ(field, "lenghts");
  EXPECT_NE(message.find("did you mean 'lengths'"), std::string::npos) << message;
  nlohmann::json scalar = valid();
  scalar["budgte"] = 5;
  EXPECT_NE(refusal_of(scalar).second.find("did you mean 'budget'"), std::string::npos);
}

TEST(ExperimentRequest, PerJobAndWallClockParametersAreNotTaken) {
  for (const char* name : {"steps", "planner", "mode", "period_ms", "start"}) {
    nlohmann::json body = valid();
    body[name] = 1;
    EXPECT_EQ(refusal_of(body).first, name);
  }
}

TEST(ExperimentRequest, EachBadValueNamesItsField) {
  const auto with = [](const char* name, nlohmann::json v) {
    nlohmann::json b = valid();
    b[name] = std::move(v);
    return b;
  };
  EXPECT_EQ(refusal_of(with("K", 0)).first, "K");
  EXPECT_EQ(refusal_of(with("restarts", 0)).first, "restarts");
  EXPECT_EQ(refusal_of(with("lengths", {2, 1.5})).first, "lengths[1]");
  EXPECT_EQ(refusal_of(with("lengths", nlohmann::json::array())).first, "lengths");
  EXPECT_EQ(refusal_of(with("lengths", 3)).first, "lengths");
  EXPECT_EQ(refusal_of(with("map_ids", {1, 0})).first, "map_ids[1]");
  EXPECT_EQ(refusal_of(with("map_ids", {1, 1})).first, "map_ids[1]");
  EXPECT_EQ(refusal_of(with("planners", {"random-walk", "random-wlak"})).first, "planners[1]");
  EXPECT_EQ(refusal_of(with("planners", {{{"planner", "word-surprise"}, {"planner_params", {{"gamma", -1}}}}})).first,
            "planners[0].planner_params.gamma");
  nlohmann::json missing = valid();
  missing.erase("map_ids");
  EXPECT_EQ(refusal_of(missing).first, "map_ids");
}

TEST(ExperimentRequest, TheJobLimitIsChargedToTheRestarts) {
  nlohmann::json body = valid();
  body["planners"] = {"random-walk", "topic-perplexity"};
  body["restarts"] = 6;
  ExperimentLimits limits;
  limits.max_jobs = 10;
  const auto [field, message] = refusal_of(body, limits);
  EXPECT_EQ(field, "restarts");
  EXPECT_NE(message.find("12 jobs"), std::string::npos) << message;
  EXPECT_NE(message.find("at most 10"), std::string::npos) << message;
  limits.max_lengths = 1;
  EXPECT_EQ(refusal_of(valid(), limits).first, "lengths");
}

}  // namespace
}  // namespace curio::server
