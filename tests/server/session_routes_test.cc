// The session routes end to end through the server's router (ServerApp, as
// curio-server assembles it): parameters, the life of a session, results,
// restarts, the cell query and the declared parameter table.
#include <gtest/gtest.h>

#include <fstream>

#include "tests/server/test_app.h"

namespace curio::server {
namespace {

using curio::testing::body_json;
using SessionsTest = curio::testing::AppTest;

TEST_F(SessionsTest, BadParametersGetProblemsNamingTheField) {
  EXPECT_EQ(call(http::verb::post, "/api/sessions", R"({"map_id": 99})").result(), http::status::unprocessable_entity);
  EXPECT_EQ(call(http::verb::post, "/api/sessions", "not json").result(), http::status::unprocessable_entity);
  const auto bad_planner = call(http::verb::post, "/api/sessions",
                                nlohmann::json{{"map_id", map_id_}, {"planner", "teleport"}}.dump());
  EXPECT_EQ(bad_planner.result(), http::status::unprocessable_entity);
  EXPECT_NE(body_json(bad_planner)["detail"].get<std::string>().find("topic-perplexity"), std::string::npos);
  const auto bad_steps = call(http::verb::post, "/api/sessions", nlohmann::json{{"map_id", map_id_}, {"steps", 0}}.dump());
  EXPECT_NE(body_json(bad_steps)["detail"].get<std::string>().find("steps"), std::string::npos);
  const auto bad_param = call(http::verb::post, "/api/sessions",
                              nlohmann::json{{"map_id", map_id_}, {"planner_params", {{"min_d2", -1}}}}.dump());
  EXPECT_NE(body_json(bad_param)["detail"].get<std::string>().find("min_d2"), std::string::npos);
  const auto bad_start = call(http::verb::post, "/api/sessions",
                              nlohmann::json{{"map_id", map_id_}, {"start", {100, 0}}}.dump());
  EXPECT_EQ(bad_start.result(), http::status::unprocessable_entity);
}

TEST_F(SessionsTest, UnknownOrMissingFieldsAreRefusedByName) {
  const Response typo = call(http::verb::post, "/api/sessions", nlohmann::json{{"map_id", map_id_}, {"stpes", 80}}.dump());
  EXPECT_EQ(typo.result(), http::status::unprocessable_entity);  // was 201 and a default session
  EXPECT_EQ(body_json(typo)["field"], "stpes");
  EXPECT_NE(body_json(typo)["detail"].get<std::string>().find("did you mean 'steps'"), std::string::npos);
  const Response missing = call(http::verb::post, "/api/sessions", R"({"steps": 3})");
  EXPECT_EQ(missing.result(), http::status::unprocessable_entity);  // was "map 0 does not exist", 409
  EXPECT_EQ(body_json(missing)["field"], "map_id");
  const Response unknown_map = call(http::verb::post, "/api/sessions", R"({"map_id": 99})");
  EXPECT_EQ(unknown_map.result(), http::status::unprocessable_entity);
  EXPECT_NE(body_json(unknown_map)["detail"].get<std::string>().find("no map with id 99"), std::string::npos);
  const Response fraction = call(http::verb::post, "/api/sessions", nlohmann::json{{"map_id", map_id_}, {"steps", 2.5}}.dump());
  EXPECT_EQ(body_json(fraction)["field"], "steps");
}

TEST_F(SessionsTest, ValuesOfTheWrongTypeOrSizeAreRefusedByName) {
  const auto refusal = [&](nlohmann::json extra) {
    extra["map_id"] = map_id_;
    const Response r = call(http::verb::post, "/api/sessions", extra.dump());
    EXPECT_EQ(r.result(), http::status::unprocessable_entity) << extra.dump();
    return body_json(r)["detail"].get<std::string>();
  };
  EXPECT_NE(refusal({{"start", {"a", "b"}}}).find("'start'"), std::string::npos);  // was a 500 with nlohmann's words
  EXPECT_NE(refusal({{"alpha", 1e308}}).find("alpha"), std::string::npos);            // was accepted: null weights
  EXPECT_NE(refusal({{"beta", 1e308}}).find("beta"), std::string::npos);
  EXPECT_NE(refusal({{"K", 1e308}}).find("'K' must be an integer in [1, 1024], got 1e+308"), std::string::npos);  // was "-2147483648"
  EXPECT_NE(refusal({{"seed", -1}}).find("'seed'"), std::string::npos);   // was 18446744073709551615
  EXPECT_NE(refusal({{"seed", 1.5}}).find("'seed'"), std::string::npos);  // was 1
  EXPECT_NE(refusal({{"autostart", "yes"}}).find("true or false"), std::string::npos);
}

TEST_F(SessionsTest, StepsWaitingForABusyWorkerAreCountedLate) {
  // The period is a few times what a step takes here (sanitizer builds and a loaded machine take
  // several times longer), so that only the wait for a worker makes steps late.
  const auto probe_start = std::chrono::steady_clock::now();
  const int probe = create({{"steps", 10}, {"budget", 100}, {"period_ms", 0}})["id"];
  wait_for(probe, [](const auto& s) { return s["state"] == "finished"; });
  const auto step = (std::chrono::steady_clock::now() - probe_start) / 10;
  const auto period = std::max<std::chrono::milliseconds>(std::chrono::milliseconds(20),
                                                          std::chrono::duration_cast<std::chrono::milliseconds>(5 * step));
  const int id = create({{"steps", 30}, {"budget", 100}, {"period_ms", period.count()}})["id"];
  wait_for(id, [](const auto& s) { return s["steps_done"].template get<int>() >= 2; });
  // Both workers busy for 15 periods: the steps due meanwhile start (and end) late.
  for (int i = 0; i < 2; ++i)
    boost::asio::post(app_->workers(), [period] { std::this_thread::sleep_for(15 * period); });
  const auto done = wait_for(id, [](const auto& s) { return s["state"] == "finished"; });
  EXPECT_GE(done["late_steps"].get<int>(), 1);
  EXPECT_LE(done["late_steps"].get<int>(), 10);  // the schedule re-anchors; it does not stay late
}

TEST_F(SessionsTest, RunsToTheEndStreamingEveryStepInOrder) {
  const int id = create({{"steps", 12}, {"budget", 2000}, {"period_ms", 2}, {"K", 4}})["id"];
  const auto done = wait_for(id, [](const auto& s) { return s["state"] == "finished"; });
  EXPECT_EQ(done["steps_done"], 12);
  EXPECT_FALSE(done["last_step"]["candidates"].empty());
  const auto f = finished_frames(id);
  ASSERT_EQ(f.size(), 12u);
  for (std::size_t i = 0; i < f.size(); ++i) EXPECT_EQ(f[i]["step"], i);
}

TEST_F(SessionsTest, SameSeedSameStepsThroughTheServer) {
  const nlohmann::json params = {{"steps", 8}, {"budget", 3000}, {"period_ms", 1}, {"seed", 5}};
  const int a = create(params)["id"], b = create(params)["id"];
  wait_for(a, [](const auto& s) { return s["state"] == "finished"; });
  wait_for(b, [](const auto& s) { return s["state"] == "finished"; });
  const auto fa = finished_frames(a), fb = finished_frames(b);
  ASSERT_EQ(fa.size(), fb.size());
  for (std::size_t i = 0; i < fa.size(); ++i) {
    EXPECT_EQ(fa[i]["cell"], fb[i]["cell"]);
    EXPECT_EQ(fa[i]["labels"], fb[i]["labels"]);
  }
}

TEST_F(SessionsTest, PauseFreezesStepAdvancesByOneResumeAndStop) {
  const int id = create({{"steps", 100000}, {"budget", 500}, {"period_ms", 5}})["id"];
  wait_for(id, [](const auto& s) { return s["steps_done"].template get<int>() >= 3; });
  EXPECT_EQ(call(http::verb::post, "/api/sessions/" + std::to_string(id) + "/pause").result(), http::status::accepted);
  std::this_thread::sleep_for(std::chrono::milliseconds(30));  // let a step in flight land
  const int frozen = get(id)["steps_done"];
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_EQ(get(id)["steps_done"], frozen);
  EXPECT_EQ(get(id)["state"], "paused");
  EXPECT_EQ(call(http::verb::post, "/api/sessions/" + std::to_string(id) + "/step").result(), http::status::accepted);
  wait_for(id, [&](const auto& s) { return s["steps_done"] == frozen + 1; });
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(get(id)["steps_done"], frozen + 1);
  EXPECT_EQ(call(http::verb::post, "/api/sessions/" + std::to_string(id) + "/pause").result(), http::status::conflict);
  EXPECT_EQ(call(http::verb::post, "/api/sessions/" + std::to_string(id) + "/resume").result(), http::status::accepted);
  wait_for(id, [&](const auto& s) { return s["steps_done"].template get<int>() > frozen + 3; });
  EXPECT_EQ(call(http::verb::post, "/api/sessions/" + std::to_string(id) + "/stop").result(), http::status::accepted);
  EXPECT_EQ(get(id)["state"], "finished");
  EXPECT_EQ(call(http::verb::post, "/api/sessions/" + std::to_string(id) + "/fly").result(), http::status::not_found);
}

TEST_F(SessionsTest, DeleteForgetsTheSession) {
  const int id = create({{"steps", 5}, {"budget", 500}, {"autostart", false}})["id"];
  EXPECT_EQ(get(id)["state"], "created");
  EXPECT_EQ(body_json(call(http::verb::get, "/api/sessions"))["sessions"].size(), 1u);
  EXPECT_EQ(call(http::verb::delete_, "/api/sessions/" + std::to_string(id)).result(), http::status::no_content);
  EXPECT_EQ(call(http::verb::get, "/api/sessions/" + std::to_string(id)).result(), http::status::not_found);
}

TEST_F(SessionsTest, RestartKeepsSessionsAndResumesThemFromTheirLastState) {
  const int paused = create({{"steps", 1000}, {"budget", 800}, {"period_ms", 2}, {"seed", 3}})["id"];
  const int running = create({{"steps", 100000}, {"budget", 800}, {"period_ms", 2}})["id"];
  wait_for(paused, [](const auto& s) { return s["steps_done"].template get<int>() >= 5; });
  call(http::verb::post, "/api/sessions/" + std::to_string(paused) + "/pause");
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  const auto before = get(paused);
  wait_for(running, [](const auto& s) { return s["steps_done"].template get<int>() >= 3; });

  // A restart: a new server over the same data folder.
  close();
  open();
  app_->sessions().wait_restored();
  EXPECT_TRUE(app_->sessions().restored());

  const auto after = get(paused);
  EXPECT_EQ(after["state"], "paused");
  EXPECT_EQ(after["steps_done"], before["steps_done"]);
  EXPECT_EQ(after["last_step"]["cell"], before["last_step"]["cell"]);  // replayed exactly
  EXPECT_EQ(after["last_step"]["labels"], before["last_step"]["labels"]);
  EXPECT_EQ(get(running)["state"], "interrupted");
  const int at = get(running)["steps_done"];
  EXPECT_EQ(call(http::verb::post, "/api/sessions/" + std::to_string(running) + "/resume").result(),
            http::status::accepted);
  wait_for(running, [&](const auto& s) { return s["steps_done"].template get<int>() > at + 2; });
  // New sessions get fresh ids.
  EXPECT_GT(create({{"steps", 3}, {"budget", 100}})["id"].get<int>(), running);
}

TEST_F(SessionsTest, FinishedSessionsHaveResultsAndAComparison) {
  const int id = create({{"steps", 10}, {"budget", 2000}, {"period_ms", 1}, {"K", 3}})["id"];
  const std::string base = "/api/sessions/" + std::to_string(id) + "/results/";
  Response summary;
  for (int i = 0; i < 2000; ++i) {
    summary = call(http::verb::get, base + "summary.json");
    if (summary.result() == http::status::ok) break;
    EXPECT_EQ(summary.result(), http::status::conflict);  // not ready yet
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_EQ(summary.result(), http::status::ok);
  wait_for(id, [](const auto& rec) { return rec["results_ready"].template get<bool>(); });
  const auto s = body_json(summary);
  EXPECT_EQ(s["steps"], 10);
  EXPECT_TRUE(s["vs_truth"]["words"].contains("mi_bits"));
  EXPECT_TRUE(s["vs_batch"]["words"].contains("nmi"));
  EXPECT_EQ(call(http::verb::get, base + "labelling.png").body().substr(1, 3), "PNG");
  EXPECT_EQ(call(http::verb::get, base + "path.png").body().substr(1, 3), "PNG");
  EXPECT_EQ(call(http::verb::get, base + "truth.png").body().substr(1, 3), "PNG");
  // MI over the steps, at evenly spread checkpoints ending at the last step.
  ASSERT_FALSE(s["over_steps"].empty());
  EXPECT_EQ(s["over_steps"].back()["steps"], 10);
  EXPECT_EQ(s["over_steps"].back()["vs_truth"]["words"], s["vs_truth"]["words"]);  // the final model
  for (std::size_t i = 1; i < s["over_steps"].size(); ++i)
    EXPECT_LT(s["over_steps"][i - 1]["steps"].get<int>(), s["over_steps"][i]["steps"].get<int>());
  EXPECT_EQ(s["topics"].size(), 3u);
  EXPECT_TRUE(s["batch_vs_truth"]["words"].contains("mi_bits"));  // the ceiling, beside the result
  EXPECT_EQ(call(http::verb::get, base + "model.curio").body().rfind("curio-topic-model", 0), 0u);
  EXPECT_NE(call(http::verb::get, base + "path.csv").body().find("step,col,row"), std::string::npos);
  EXPECT_EQ(call(http::verb::get, base + "secrets.txt").result(), http::status::not_found);
  const std::string metrics = call(http::verb::get, "/api/metrics").body();
  EXPECT_NE(metrics.find("curio_sessions{state=\"finished\"} 1"), std::string::npos) << metrics;
  EXPECT_NE(metrics.find("curio_session_steps_total 10"), std::string::npos) << metrics;
  const auto cmp = body_json(call(http::verb::get, "/api/maps/" + std::to_string(map_id_) + "/comparison"));
  ASSERT_EQ(cmp["sessions"].size(), 1u);
  EXPECT_TRUE(cmp["sessions"][0]["vs_truth"]["words"].contains("mi_bits"));
}

TEST_F(SessionsTest, StoppingEarlyGivesTheResultsOfThePathSoFar) {
  const int id = create({{"steps", 100000}, {"budget", 500}, {"period_ms", 5}, {"K", 3}})["id"];
  wait_for(id, [](const auto& s) { return s["steps_done"].template get<int>() >= 4; });
  ASSERT_EQ(call(http::verb::post, "/api/sessions/" + std::to_string(id) + "/stop").result(), http::status::accepted);
  const auto done = wait_for(id, [](const auto& s) { return s["results_ready"].template get<bool>(); });
  const auto summary = body_json(call(http::verb::get, "/api/sessions/" + std::to_string(id) + "/results/summary.json"));
  EXPECT_EQ(summary["steps"], done["steps_done"]);
  EXPECT_EQ(summary["over_steps"].back()["steps"], done["steps_done"]);
  EXPECT_TRUE(summary["vs_truth"]["words"].contains("mi_bits"));
  // Stopped before its first step: nothing to measure, so no results, and no waiting for them.
  const int idle = create({{"steps", 10}, {"autostart", false}})["id"];
  call(http::verb::post, "/api/sessions/" + std::to_string(idle) + "/stop");
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_FALSE(get(idle)["results_ready"].get<bool>());
  EXPECT_EQ(call(http::verb::get, "/api/sessions/" + std::to_string(idle) + "/results/summary.json").result(),
            http::status::conflict);
}

TEST_F(SessionsTest, ResumingDuringASingleStepKeepsTheSessionGoing) {
  const int id = create({{"steps", 1000}, {"budget", 2000000}, {"period_ms", 1}, {"autostart", false}})["id"];
  const std::string self = "/api/sessions/" + std::to_string(id);
  ASSERT_EQ(call(http::verb::post, self + "/step").result(), http::status::accepted);
  ASSERT_EQ(call(http::verb::post, self + "/resume").result(), http::status::accepted);  // the step is still running
  wait_for(id, [](const auto& s) { return s["steps_done"].template get<int>() >= 3; });
  EXPECT_EQ(get(id)["state"], "running");
}

TEST_F(SessionsTest, DeletingWhileResultsAreComputedLeavesNothingBehind) {
  const int id = create({{"steps", 3}, {"budget", 2000}, {"period_ms", 1}})["id"];
  wait_for(id, [](const auto& s) { return s["state"] == "finished"; });
  ASSERT_EQ(call(http::verb::delete_, "/api/sessions/" + std::to_string(id)).result(), http::status::no_content);
  // The 204 comes once the session's work has ended and its files are gone.
  EXPECT_FALSE(std::filesystem::exists(app_->folder().sessions() / std::to_string(id)));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // and nothing writes them again
  EXPECT_FALSE(std::filesystem::exists(app_->folder().sessions() / std::to_string(id)));
}

TEST_F(SessionsTest, CellSizeIsPerSession) {
  const auto s = create({{"steps", 3}, {"budget", 200}, {"cell_px", 32}, {"autostart", false}});
  EXPECT_EQ(s["cell_px"], 32);
  const auto snapshot = snapshot_json(app_->sessions().snapshot(s["id"]));
  EXPECT_EQ(snapshot["grid"]["cols"], 4);  // 128 px / 32
  EXPECT_EQ(app_->maps().words(map_id_, 32)->num_words(), app_->maps().words(map_id_, 16)->num_words());
  EXPECT_EQ(call(http::verb::post, "/api/sessions", nlohmann::json{{"map_id", map_id_}, {"cell_px", 2}}.dump()).result(),
            http::status::unprocessable_entity);
}

TEST_F(SessionsTest, StepFramesCarryOnlineAgreementAndAlignedColours) {
  const int id = create({{"steps", 6}, {"budget", 2000}, {"period_ms", 1}, {"K", 4}})["id"];
  wait_for(id, [](const auto& s) { return s["state"] == "finished"; });
  const auto f = finished_frames(id);
  ASSERT_EQ(f.size(), 6u);
  for (const auto& frame : f) {
    ASSERT_TRUE(frame["online_vs_truth"].is_object()) << frame.dump();  // the map has labels
    EXPECT_GE(frame["online_vs_truth"]["mi_bits"].get<double>(), 0.0);
    ASSERT_EQ(frame["topic_colours"].size(), 4u);
    EXPECT_GE(frame["late_steps"].get<int>(), 0);
    EXPECT_EQ(frame["topic_colours"][0].get<std::string>().size(), 7u);  // "#rrggbb"
  }
  // A viewer joining now gets the whole history, the colours and what the planner saw.
  const auto snapshot = snapshot_json(app_->sessions().snapshot(id));
  ASSERT_EQ(snapshot["history"].size(), 6u);
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(snapshot["history"][i]["step"], i);
    EXPECT_EQ(snapshot["history"][i]["cell"], f[i]["cell"]);
    EXPECT_EQ(snapshot["history"][i]["path_word_perplexity"], f[i]["path_word_perplexity"]);
  }
  EXPECT_EQ(snapshot["topic_colours"], f.back()["topic_colours"]);
  ASSERT_FALSE(snapshot["seen"].empty());
  for (const auto& seen : snapshot["seen"]) {
    ASSERT_EQ(seen.size(), 6u);  // col, row, step, planner's, word and topic perplexity
    EXPECT_GE(seen[4].get<double>(), 1.0);
    EXPECT_GE(seen[5].get<double>(), 1.0);
  }
  for (const auto& c : f.back()["candidates"]) {
    EXPECT_GE(c["word_perplexity"].get<double>(), 1.0);
    EXPECT_GE(c["topic_perplexity"].get<double>(), 1.0);
  }
  EXPECT_TRUE(snapshot["has_truth"].get<bool>());
}

TEST_F(SessionsTest, CellQueriesGiveTopicCountsOfVisitedCells) {
  const int id = create({{"steps", 4}, {"budget", 1000}, {"period_ms", 1}, {"K", 5}, {"start", {2, 3}}})["id"];
  wait_for(id, [](const auto& s) { return s["state"] == "finished"; });
  const std::string base = "/api/sessions/" + std::to_string(id) + "/cells/";
  const auto visited = body_json(call(http::verb::get, base + "2/3"));
  ASSERT_TRUE(visited["topic_counts"].is_array()) << visited.dump();
  EXPECT_EQ(visited["topic_counts"].size(), 5u);
  int total = 0;
  for (const auto& n : visited["topic_counts"]) total += n.get<int>();
  EXPECT_EQ(total, visited["words"].get<int>());  // every word of the cell has a label
  EXPECT_GE(visited["visits"].get<int>(), 1);
  // The last step's candidates were scored: they carry the perplexities seen then.
  const auto last = get(id)["last_step"];
  const auto candidate = last["candidates"][0]["cell"];
  const auto scored = body_json(call(http::verb::get, base + std::to_string(candidate[0].get<int>()) + "/" +
                                                          std::to_string(candidate[1].get<int>())));
  ASSERT_TRUE(scored["seen"].is_object()) << scored.dump();
  EXPECT_EQ(scored["seen"]["step"], last["step"]);
  EXPECT_EQ(scored["seen"]["word_perplexity"], last["candidates"][0]["word_perplexity"]);
  const auto path = snapshot_json(app_->sessions().snapshot(id))["path"];
  int unvisited_col = -1, unvisited_row = -1;
  for (int c = 0; c < 8 && unvisited_col < 0; ++c)
    for (int r = 0; r < 8 && unvisited_col < 0; ++r)
      if (std::find(path.begin(), path.end(), nlohmann::json{c, r}) == path.end()) unvisited_col = c, unvisited_row = r;
  const auto other =
      body_json(call(http::verb::get, base + std::to_string(unvisited_col) + "/" + std::to_string(unvisited_row)));
  EXPECT_TRUE(other["topic_counts"].is_null());
  EXPECT_EQ(other["visits"], 0);
  EXPECT_EQ(call(http::verb::get, base + "99/0").result(), http::status::not_found);
  EXPECT_EQ(call(http::verb::get, base + "x/0").result(), http::status::not_found);
}

TEST_F(SessionsTest, PeriodChangesWhileRunningAndSurvivesARestart) {
  const int id = create({{"steps", 100000}, {"budget", 200}, {"period_ms", 60000}})["id"];
  wait_for(id, [](const auto& s) { return s["steps_done"].template get<int>() >= 1; });
  const std::string self = "/api/sessions/" + std::to_string(id);
  // One step a minute until the period changes; then they come at once.
  const Response r = call(http::verb::patch, self, R"({"period_ms": 2})");
  ASSERT_EQ(r.result(), http::status::ok) << r.body();
  EXPECT_EQ(body_json(r)["params"]["period_ms"], 2);
  wait_for(id, [](const auto& s) { return s["steps_done"].template get<int>() >= 5; });
  for (const char* bad : {R"({"period_ms": -1})", R"({"period_ms": "fast"})", R"({"steps": 3})", "[]", "nonsense"}) {
    const Response refused = call(http::verb::patch, self, bad);
    EXPECT_EQ(refused.result(), http::status::unprocessable_entity) << bad;
    EXPECT_NE(body_json(refused)["detail"].get<std::string>().find("period_ms"), std::string::npos) << bad;
  }
  call(http::verb::post, self + "/pause");
  close();
  open();
  app_->sessions().wait_restored();
  EXPECT_EQ(get(id)["params"]["period_ms"], 2);
}

TEST_F(SessionsTest, DeclaredParameterRangesAreTheOnesEnforced) {
  const auto specs = body_json(call(http::verb::get, "/api/session-parameters"))["parameters"];
  ASSERT_GE(specs.size(), 10u);
  const auto create_with = [&](const std::string& name, const nlohmann::json& value) {
    nlohmann::json body{{"map_id", map_id_}, {"autostart", false}, {"steps", 1}};
    body[name] = value;
    const Response r = call(http::verb::post, "/api/sessions", body.dump());
    if (r.result() == http::status::created)
      call(http::verb::delete_, "/api/sessions/" + std::to_string(body_json(r)["id"].get<int>()));
    return r.result();
  };
  for (const auto& spec : specs) {
    const std::string name = spec["name"];
    SCOPED_TRACE(name);
    if (name == "map_id") {
      EXPECT_TRUE(spec["required"].get<bool>());
      continue;
    }
    if (spec["type"] == "boolean") {
      EXPECT_EQ(create_with(name, true), http::status::created);
      EXPECT_EQ(create_with(name, "yes"), http::status::unprocessable_entity);
      continue;
    }
    if (spec["type"] == "cell") {
      EXPECT_EQ(create_with(name, {1, 1}), http::status::created);
      EXPECT_EQ(create_with(name, {1}), http::status::unprocessable_entity);
      continue;
    }
    if (spec["type"] == "object") {  // planner_params: each planner's own table
      ASSERT_TRUE(spec["by_planner"].contains("topic-perplexity"));
      for (const auto& p : spec["by_planner"]["topic-perplexity"]) {
        nlohmann::json params = {{p["name"], p["default"]}};
        EXPECT_EQ(create_with(name, params), http::status::created);
        params[p["name"].get<std::string>()] = p["max"].get<double>() * 2;
        EXPECT_EQ(create_with(name, params), http::status::unprocessable_entity);
      }
      EXPECT_EQ(create_with(name, {{"no_such_parameter", 1}}), http::status::unprocessable_entity);
      continue;
    }
    if (spec["type"] == "string") {
      for (const auto& choice : spec["enum"]) EXPECT_EQ(create_with(name, choice), http::status::created);
      EXPECT_EQ(create_with(name, "no-such-choice"), http::status::unprocessable_entity);
      continue;
    }
    const bool integer = spec["type"] == "integer";
    const double lo = spec["min"];
    const auto value = [&](double v) { return integer ? nlohmann::json(static_cast<std::int64_t>(v)) : nlohmann::json(v); };
    EXPECT_EQ(create_with(name, spec["default"]), http::status::created);
    if (spec.value("exclusive_min", false)) {
      EXPECT_EQ(create_with(name, value(lo)), http::status::unprocessable_entity);
    } else {
      EXPECT_EQ(create_with(name, value(lo)), http::status::created);
      if (name != "seed") {
        EXPECT_EQ(create_with(name, value(lo - 1)), http::status::unprocessable_entity);
      }
    }
    if (!spec["max"].is_null() && name != "seed") {
      EXPECT_EQ(create_with(name, value(spec["max"].get<double>() + 1)), http::status::unprocessable_entity);
    }
  }
}

TEST_F(SessionsTest, SessionRoutesAreDocumented) {
  std::ifstream in(testing::source_dir() + "/api/openapi.yaml");
  const std::string doc{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  for (const char* path : {"  /api/sessions:", "  /api/sessions/{id}:", "  /api/sessions/{id}/{action}:",
                           "  /api/sessions/{id}/stream:", "  /api/sessions/{id}/results/{file}:",
                           "  /api/maps/{id}/comparison:", "  /api/sessions/{id}/cells/{col}/{row}:", "    patch:",
                           "  /api/session-parameters:"})
    EXPECT_NE(doc.find(path), std::string::npos) << path;
}

}  // namespace
}  // namespace curio::server
