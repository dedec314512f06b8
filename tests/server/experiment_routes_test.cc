// Experiments through the server's router, as curio-server assembles it: one
// runs to the end with its tables and plots, survives a restart exactly
// (finished jobs kept, the rest rerun), can be cancelled, resumed and deleted,
// and the server's limits refuse what is over them with a problem that says so.
#include <gtest/gtest.h>

#include <fstream>

#include "server/app/server_app.h"
#include "tests/server/test_app.h"

namespace curio::testing {
namespace {

using server::http::status;
using server::http::verb;

class ExperimentTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(::testing::TempDir()) /
           ("exp-" + std::to_string(::getpid()) + "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    options_ = test_options(dir_);
    options_.experiments.parallel_jobs = 1;
  }
  void TearDown() override {
    app_.reset();
    std::filesystem::remove_all(dir_);
  }
  void open() {
    app_ = std::make_unique<server::ServerApp>(options_);
    app_->start();
    if (map_id_ == 0) {
      const auto [png, labels] = two_halves_map();
      map_id_ = body_json(call(verb::post, "/api/maps?name=halves.png", png))["id"].get<int>();
      call(verb::put, "/api/maps/" + std::to_string(map_id_) + "/labels", labels);
    }
    app_->maps().wait_idle();
  }
  Response call(verb m, const std::string& target, std::string body = "") {
    return app_->router().handle(request(m, target, std::move(body)));
  }
  nlohmann::json spec(int restarts = 2) const {
    return {{"map_ids", {map_id_}}, {"planners", {"random-walk", "topic-perplexity"}}, {"lengths", {3, 6}},
            {"restarts", restarts}, {"K", 3}, {"budget", 4000}, {"batch_sweeps", 20}, {"seed", 7}};
  }
  nlohmann::json create(const nlohmann::json& body) {
    const Response r = call(verb::post, "/api/experiments", body.dump());
    EXPECT_EQ(r.result(), status::created) << r.body();
    return body_json(r);
  }
  nlohmann::json get(int id) { return body_json(call(verb::get, "/api/experiments/" + std::to_string(id))); }
  nlohmann::json wait_for(int id, const std::function<bool(const nlohmann::json&)>& pred) {
    for (int i = 0; i < 12000; ++i) {
      const auto e = get(id);
      if (pred(e)) return e;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ADD_FAILURE() << "timed out waiting for experiment " << id << ": " << get(id).dump();
    return get(id);
  }
  nlohmann::json wait_finished(int id) {
    return wait_for(id, [](const nlohmann::json& e) { return e["state"] != "queued" && e["state"] != "running"; });
  }
  std::string runs_csv(int id) { return call(verb::get, "/api/experiments/" + std::to_string(id) + "/runs?format=csv").body(); }

  std::filesystem::path dir_;
  server::ServerOptions options_;
  std::unique_ptr<server::ServerApp> app_;
  int map_id_ = 0;
};

TEST_F(ExperimentTest, RunsEveryJobAtEveryLengthWithTablesAndPlots) {
  open();
  const auto created = create(spec());
  const int id = created["id"];
  EXPECT_EQ(created["progress"]["jobs_total"], 4);
  EXPECT_TRUE(created["links"]["stream"].get<std::string>().ends_with("/stream"));
  const auto done = wait_finished(id);
  ASSERT_EQ(done["state"], "finished") << done.dump();
  EXPECT_EQ(done["progress"]["jobs_done"], 4);
  EXPECT_EQ(done["actions"], nlohmann::json::array());
  EXPECT_TRUE(done["results_ready"].get<bool>());
  EXPECT_FALSE(done["finished_at"].is_null());

  // The runs table: 4 jobs × 2 lengths, the map named by its name's stem, as `curio sweep` names a file.
  const auto runs = body_json(call(verb::get, "/api/experiments/" + std::to_string(id) + "/runs"));
  ASSERT_EQ(runs["rows"].size(), 8u);
  EXPECT_EQ(runs["rows"][0]["map"], "halves");
  EXPECT_EQ(runs["rows"][0]["length"], 3);
  EXPECT_EQ(runs["rows"][1]["length"], 6);
  EXPECT_TRUE(runs["rows"][0]["mi_truth_words"].is_number());
  const std::string csv = runs_csv(id);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 9);
  EXPECT_TRUE(csv.starts_with("job,map,planner,length,restart,seed,"));
  // The stored runs.csv is the same bytes as the live table.
  EXPECT_EQ(call(verb::get, "/api/experiments/" + std::to_string(id) + "/results/runs.csv").body(), csv);

  const auto aggregate = body_json(call(verb::get, "/api/experiments/" + std::to_string(id) + "/aggregate"));
  ASSERT_EQ(aggregate["rows"].size(), 4u);  // 2 planners × 2 lengths
  const auto& first = aggregate["rows"][0];
  EXPECT_EQ(first["planner"], "random-walk");
  EXPECT_EQ(first["metrics"]["mi_truth_words"]["n"], 2);
  EXPECT_TRUE(first["metrics"]["nmi_batch_words"]["mean"].is_number());
  double mean = 0;
  for (int r = 0; r < 2; ++r) mean += runs["rows"][2 * r]["mi_truth_words"].get<double>() / 2;
  EXPECT_NEAR(first["metrics"]["mi_truth_words"]["mean"].get<double>(), mean, 1e-8);

  const auto png = call(verb::get, "/api/experiments/" + std::to_string(id) + "/results/mi_vs_truth.png");
  EXPECT_EQ(png.result(), status::ok);
  EXPECT_EQ(png.body().substr(1, 3), "PNG");
  const auto svg = call(verb::get, "/api/experiments/" + std::to_string(id) + "/results/mi_vs_batch.svg");
  EXPECT_EQ(svg[server::http::field::content_type], "image/svg+xml");
  EXPECT_NE(svg.body().find("<svg"), std::string::npos);
  EXPECT_EQ(call(verb::get, "/api/experiments/" + std::to_string(id) + "/results/model.curio").result(), status::not_found);

  const auto jobs = body_json(call(verb::get, "/api/experiments/" + std::to_string(id) + "/jobs"))["jobs"];
  ASSERT_EQ(jobs.size(), 4u);
  EXPECT_EQ(jobs[2]["planner"], "topic-perplexity");
  EXPECT_EQ(jobs[0]["start"], jobs[2]["start"]);  // restart r starts every planner at the same cell
  EXPECT_EQ(jobs[0]["seed"], jobs[2]["seed"]);
}

TEST_F(ExperimentTest, EveryJobRunsAgainAsASessionThatAgreesWithTheTruthAsTheJobDid) {
  open();
  nlohmann::json body = spec(1);
  body["planners"] = {"topic-perplexity", "word-surprise:gamma=2"};
  body["seed"] = 9007199254740991LL;  // the largest: every restart's seed must still be a session's
  const int id = create(body)["id"];
  ASSERT_EQ(wait_finished(id)["state"], "finished");
  const auto runs = body_json(call(verb::get, "/api/experiments/" + std::to_string(id) + "/runs"))["rows"];
  const auto jobs = body_json(call(verb::get, "/api/experiments/" + std::to_string(id) + "/jobs"))["jobs"];
  ASSERT_EQ(jobs.size(), 2u);
  for (const auto& job : jobs) {
    const auto& replay = job["replay"];
    EXPECT_EQ(replay["seed"], job["seed"]);
    EXPECT_EQ(replay["start"], job["start"]);
    EXPECT_EQ(replay["steps"], 6);
    const Response created = call(verb::post, "/api/sessions", replay.dump());
    ASSERT_EQ(created.result(), status::created) << created.body() << "\n" << replay.dump();
    const std::string session = "/api/sessions/" + std::to_string(body_json(created)["id"].get<int>());
    for (int i = 0; i < 12000 && !body_json(call(verb::get, session))["results_ready"].get<bool>(); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    EXPECT_EQ(body_json(call(verb::get, session))["experiment"], id);
    const auto summary = body_json(call(verb::get, session + "/results/summary.json"));
    EXPECT_EQ(summary["parameters"]["planner"], replay["planner"]);
    // The job's row at its longest length (the table lists a job's lengths in order).
    const auto row = std::find_if(runs.begin(), runs.end(), [&](const auto& r) {
      return r["job"] == job["index"] && r["length"] == 6;
    });
    ASSERT_NE(row, runs.end());
    EXPECT_NEAR(summary["vs_truth"]["words"]["mi_bits"].get<double>(), (*row)["mi_truth_words"].get<double>(), 1e-6)
        << job["planner"];
    EXPECT_EQ(summary["distinct_cells"], (*row)["distinct_cells"]) << job["planner"];
  }
  // The experiment filter lists the replays, and nothing else.
  call(verb::post, "/api/sessions", nlohmann::json{{"map_id", map_id_}, {"steps", 2}, {"K", 3}}.dump());
  const auto listed = body_json(call(verb::get, "/api/sessions?experiment=" + std::to_string(id)))["sessions"];
  EXPECT_EQ(listed.size(), 2u);
  EXPECT_EQ(body_json(call(verb::get, "/api/sessions?experiment=" + std::to_string(id + 1)))["sessions"].size(), 0u);
  EXPECT_EQ(call(verb::get, "/api/sessions?experiment=x").result(), status::bad_request);
}

TEST_F(ExperimentTest, ResumesAfterARestartKeepingFinishedJobsAndEndsWithTheSameTable) {
  open();
  nlohmann::json body = spec(6);
  body["lengths"] = {4, 40};
  body["budget"] = 60000;
  const int reference = create(body)["id"];
  ASSERT_EQ(wait_finished(reference)["state"], "finished");
  const std::string expected = runs_csv(reference);

  const int id = create(body)["id"];
  const auto partial = wait_for(id, [](const nlohmann::json& e) { return e["progress"]["jobs_done"] >= 2; });
  app_.reset();  // a stop: the jobs in flight are cancelled, not recorded
  const int kept = partial["progress"]["jobs_done"];
  ASSERT_LT(kept, 12) << "the experiment finished before the restart: give it more work";

  open();
  const auto back = get(id);
  EXPECT_GE(back["progress"]["jobs_done"].get<int>(), kept);  // finished jobs were kept
  EXPECT_EQ(get(reference)["state"], "finished");
  const auto done = wait_finished(id);
  ASSERT_EQ(done["state"], "finished") << done.dump();
  EXPECT_EQ(runs_csv(id), expected);  // rerun exactly: budget mode is reproducible
  EXPECT_EQ(call(verb::get, "/api/experiments/" + std::to_string(id) + "/results/runs.csv").body(), expected);
}

TEST_F(ExperimentTest, CancelResumeAndDelete) {
  open();
  nlohmann::json body = spec(10);
  body["budget"] = 60000;
  body["lengths"] = {60};
  const int id = create(body)["id"];
  const auto cancelled = call(verb::post, "/api/experiments/" + std::to_string(id) + "/cancel");
  ASSERT_EQ(cancelled.result(), status::accepted) << cancelled.body();
  EXPECT_EQ(body_json(cancelled)["state"], "cancelled");
  EXPECT_EQ(body_json(cancelled)["actions"], nlohmann::json::array({"resume"}));
  const auto again = call(verb::post, "/api/experiments/" + std::to_string(id) + "/cancel");
  EXPECT_EQ(again.result(), status::conflict);
  EXPECT_NE(body_json(again)["detail"].get<std::string>().find("allowed now: resume"), std::string::npos);
  EXPECT_EQ(call(verb::get, "/api/experiments/" + std::to_string(id) + "/results/runs.csv").result(), status::conflict);
  EXPECT_EQ(call(verb::post, "/api/experiments/" + std::to_string(id) + "/pause").result(), status::not_found);

  // Resumed, it runs the jobs it had not finished.
  EXPECT_EQ(call(verb::post, "/api/experiments/" + std::to_string(id) + "/resume").result(), status::accepted);
  wait_for(id, [](const nlohmann::json& e) { return e["progress"]["jobs_done"] >= 1; });
  EXPECT_EQ(call(verb::delete_, "/api/experiments/" + std::to_string(id)).result(), status::no_content);
  EXPECT_EQ(call(verb::get, "/api/experiments/" + std::to_string(id)).result(), status::not_found);
  EXPECT_EQ(call(verb::delete_, "/api/experiments/" + std::to_string(id)).result(), status::not_found);
  app_.reset();  // the deleted experiment's files go once its job in flight has ended
  EXPECT_FALSE(std::filesystem::exists(dir_ / "experiments" / std::to_string(id)));
  open();
  EXPECT_EQ(body_json(call(verb::get, "/api/experiments"))["experiments"].size(), 0u);
}

TEST_F(ExperimentTest, LimitsAreProblemsThatSaySo) {
  options_.experiments.max_active = 1;
  options_.experiments.max_experiments = 2;
  options_.experiments.limits.max_jobs = 30;
  open();
  nlohmann::json body = spec(10);
  body["budget"] = 60000;
  body["lengths"] = {60};
  const int first = create(body)["id"];
  const auto busy = call(verb::post, "/api/experiments", spec().dump());
  EXPECT_EQ(busy.result(), status::service_unavailable) << busy.body();
  EXPECT_FALSE(busy[server::http::field::retry_after].empty());
  EXPECT_EQ(busy[server::http::field::content_type], "application/problem+json");
  call(verb::post, "/api/experiments/" + std::to_string(first) + "/cancel");
  create(spec());
  const auto full = call(verb::post, "/api/experiments", spec().dump());
  EXPECT_EQ(full.result(), status::conflict) << full.body();
  EXPECT_NE(body_json(full)["detail"].get<std::string>().find("delete one"), std::string::npos);

  nlohmann::json too_many = spec(16);  // 2 planners × 16 restarts = 32 jobs > 30
  const auto over = call(verb::post, "/api/experiments", too_many.dump());
  EXPECT_EQ(over.result(), status::unprocessable_entity);
  EXPECT_EQ(body_json(over)["field"], "restarts");
}

TEST_F(ExperimentTest, BadInputNamesTheField) {
  open();
  nlohmann::json typo = spec();
  typo["restrats"] = 3;
  const auto r = call(verb::post, "/api/experiments", typo.dump());
  EXPECT_EQ(r.result(), status::unprocessable_entity);
  EXPECT_EQ(body_json(r)["field"], "restrats");
  EXPECT_NE(body_json(r)["detail"].get<std::string>().find("did you mean 'restarts'"), std::string::npos);
  nlohmann::json unknown_map = spec();
  unknown_map["map_ids"] = {map_id_, 99};
  const auto m = call(verb::post, "/api/experiments", unknown_map.dump());
  EXPECT_EQ(m.result(), status::unprocessable_entity);
  EXPECT_EQ(body_json(m)["field"], "map_ids[1]");
  EXPECT_EQ(call(verb::post, "/api/experiments", "{not json").result(), status::unprocessable_entity);
  EXPECT_EQ(call(verb::get, "/api/experiments/1/runs?format=xml").result(), status::not_found);  // no experiment 1 yet
  const int id = create(spec())["id"];
  EXPECT_EQ(call(verb::get, "/api/experiments/" + std::to_string(id) + "/runs?format=xml").result(), status::bad_request);
  const auto listing = body_json(call(verb::get, "/api/experiment-parameters"));
  EXPECT_EQ(listing["lists"][0]["name"], "map_ids");
  EXPECT_FALSE(listing["parameters"].empty());
}

TEST_F(ExperimentTest, ExperimentsBeyondTheRunningLimitWaitQueued) {
  open();
  nlohmann::json body = spec(10);
  body["budget"] = 60000;
  body["lengths"] = {60};
  const int first = create(body)["id"];
  const auto second = create(spec());
  EXPECT_EQ(second["state"], "queued");
  EXPECT_EQ(second["actions"], nlohmann::json::array({"cancel"}));
  EXPECT_EQ(get(first)["state"], "running");
  call(verb::post, "/api/experiments/" + std::to_string(first) + "/cancel");
  EXPECT_EQ(wait_finished(second["id"])["state"], "finished");
}

}  // namespace
}  // namespace curio::testing
