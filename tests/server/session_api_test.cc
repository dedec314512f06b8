// What a script leans on in the session API (issue #14): "as fast as
// possible", an explicit start, separate limits for active and stored
// sessions, filtered and paged listings, timestamps, links, the results as one
// archive, and maps that cannot be deleted from under their sessions.
#include <gtest/gtest.h>

#include <archive.h>
#include <archive_entry.h>

#include <fstream>
#include <set>

#include "tests/server/test_app.h"

namespace curio::server {
namespace {

using curio::testing::body_json;
using SessionApiTest = curio::testing::AppTest;

std::map<std::string, std::string> unzip(const std::string& bytes) {
  std::map<std::string, std::string> files;
  struct archive* a = archive_read_new();
  archive_read_support_format_zip(a);
  EXPECT_EQ(archive_read_open_memory(a, bytes.data(), bytes.size()), ARCHIVE_OK) << archive_error_string(a);
  struct archive_entry* e = nullptr;
  while (archive_read_next_header(a, &e) == ARCHIVE_OK) {
    std::string data(static_cast<std::size_t>(archive_entry_size(e)), '\0');
    archive_read_data(a, data.data(), data.size());
    files[archive_entry_pathname(e)] = data;
  }
  archive_read_free(a);
  return files;
}

std::string file_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST_F(SessionApiTest, PeriodZeroRunsAsFastAsPossibleAndIsNeverLate) {
  // Before: period_ms 0 was refused, and 1 ms counted nearly every step late.
  const int id = create({{"steps", 30}, {"budget", 20000}, {"period_ms", 0}})["id"];
  const auto done = wait_for(id, [](const auto& s) { return s["state"] == "finished"; });
  EXPECT_EQ(done["steps_done"], 30);
  EXPECT_EQ(done["late_steps"], 0);
  EXPECT_EQ(done["params"]["period_ms"], 0);
  // Wall-clock steps refine for their period: 0 is refused there, naming the field.
  const Response wall = call(http::verb::post, "/api/sessions",
                             nlohmann::json{{"map_id", map_id_}, {"mode", "wall-clock"}, {"period_ms", 0}}.dump());
  EXPECT_EQ(wall.result(), http::status::unprocessable_entity);
  EXPECT_EQ(body_json(wall)["field"], "period_ms");
  const int clock = create({{"mode", "wall-clock"}, {"period_ms", 5}, {"autostart", false}})["id"];
  const Response patch = call(http::verb::patch, "/api/sessions/" + std::to_string(clock), R"({"period_ms":0})");
  EXPECT_EQ(patch.result(), http::status::unprocessable_entity);
  EXPECT_EQ(body_json(patch)["field"], "period_ms");
}

TEST_F(SessionApiTest, ACreatedSessionStartsWithStartAndCarriesItsTimes) {
  const auto created = create({{"steps", 4}, {"budget", 2000}, {"period_ms", 0}, {"autostart", false}});
  const int id = created["id"];
  EXPECT_EQ(created["actions"], nlohmann::json::array({"start", "step", "stop"}));
  EXPECT_TRUE(created["created_at"].is_string());
  EXPECT_TRUE(created["started_at"].is_null());
  EXPECT_TRUE(created["finished_at"].is_null());
  const Response resume = act(id, "resume");  // resume continues a session; it does not begin one
  EXPECT_EQ(resume.result(), http::status::conflict);
  EXPECT_NE(body_json(resume)["detail"].get<std::string>().find("possible now: start, step, stop"), std::string::npos);
  ASSERT_EQ(act(id, "start").result(), http::status::accepted);
  const auto done = wait_for(id, [](const auto& s) { return s["results_ready"] == true; });
  EXPECT_TRUE(done["started_at"].is_string());
  ASSERT_TRUE(done["finished_at"].is_string());
  EXPECT_LE(done["created_at"].get<std::string>(), done["started_at"].get<std::string>());
  EXPECT_LE(done["started_at"].get<std::string>(), done["finished_at"].get<std::string>());
  const std::string self = "/api/sessions/" + std::to_string(id);
  EXPECT_EQ(done["links"]["results_archive"], self + "/results.zip");
  EXPECT_EQ(done["links"]["stream"], self + "/stream");
  EXPECT_EQ(done["links"]["map"], "/api/maps/" + std::to_string(map_id_));
  // Kept across a restart.
  close();
  open();
  app_->sessions().wait_restored();
  const auto back = get(id);
  for (const char* t : {"created_at", "started_at", "finished_at"}) EXPECT_EQ(back[t], done[t]) << t;
}

class SessionLimitsTest : public curio::testing::AppTest {
  void customise(ServerOptions& o) override {
    o.max_sessions = 2;
    o.max_stored_sessions = 3;
  }
};

TEST_F(SessionLimitsTest, FinishedSessionsCostStorageNotASlot) {
  const int a = create({{"autostart", false}})["id"];
  create({{"autostart", false}});
  const Response busy = call(http::verb::post, "/api/sessions", nlohmann::json{{"map_id", map_id_}}.dump());
  ASSERT_EQ(busy.result(), http::status::service_unavailable);
  EXPECT_FALSE(busy[http::field::retry_after].empty());
  EXPECT_NE(body_json(busy)["detail"].get<std::string>().find("finished ones do not count"), std::string::npos);
  // Before: a finished session still held its slot.
  ASSERT_EQ(act(a, "stop").result(), http::status::accepted);
  create({{"autostart", false}});  // a third, stored beside the finished one
  ::testing::internal::CaptureStderr();
  const Response full = call(http::verb::post, "/api/sessions", nlohmann::json{{"map_id", map_id_}}.dump());
  const std::string logged = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(full.result(), http::status::insufficient_storage);
  // The server's own limit, not a disk fault: nothing for the operator's error log.
  EXPECT_EQ(logged.find("error store"), std::string::npos) << logged;
  EXPECT_NE(body_json(full)["detail"].get<std::string>().find("results.zip"), std::string::npos);
}

TEST_F(SessionApiTest, ListingsFilterPageAndStayCompact) {
  std::vector<int> ids;
  for (const char* planner : {"random-walk", "lawnmower", "random-walk", "stochastic-coverage", "random-walk"})
    ids.push_back(create({{"planner", planner}, {"steps", 2}, {"budget", 1000}, {"period_ms", 0}})["id"]);
  for (int id : ids) wait_for(id, [](const auto& s) { return s["state"] == "finished"; });
  act(create({{"autostart", false}})["id"], "step");  // one paused
  const auto list = [&](const std::string& query) {
    const Response r = call(http::verb::get, "/api/sessions" + query);
    EXPECT_EQ(r.result(), http::status::ok) << query << ": " << r.body();
    return body_json(r);
  };
  const auto ids_of = [](const nlohmann::json& page) {
    std::vector<int> out;
    for (const auto& s : page["sessions"]) out.push_back(s["id"]);
    return out;
  };
  EXPECT_EQ(ids_of(list("?planner=random-walk")), (std::vector<int>{ids[0], ids[2], ids[4]}));
  EXPECT_EQ(list("?state=finished")["sessions"].size(), 5u);
  EXPECT_EQ(list("?state=paused&planner=random-walk")["sessions"].size(), 0u);
  EXPECT_EQ(list("?map_id=999")["sessions"].size(), 0u);  // before: the filter was ignored
  EXPECT_EQ(list("?map_id=" + std::to_string(map_id_))["sessions"].size(), 6u);
  // Compact unless asked: no last step.
  const auto compact = list("");
  EXPECT_FALSE(compact["sessions"][0].contains("last_step"));
  EXPECT_TRUE(compact["next_cursor"].is_null());
  EXPECT_TRUE(list("?include=last_step")["sessions"][0]["last_step"].is_object());
  // Pages of two cover every session once, in id order, each carrying the next page's link.
  std::vector<int> seen;
  std::string next = "/api/sessions?limit=2";
  for (int pages = 0; !next.empty() && pages < 10; ++pages) {
    const auto page = list(next.substr(std::string("/api/sessions").size()));
    for (int id : ids_of(page)) seen.push_back(id);
    next = page["next"].is_null() ? "" : page["next"].get<std::string>();
    if (!next.empty()) {
      EXPECT_NE(next.find("limit=2"), std::string::npos);
    }
  }
  EXPECT_EQ(seen.size(), 6u);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_EQ(std::set<int>(seen.begin(), seen.end()).size(), 6u);
  // What is not a filter, or not a valid one, is refused by name.
  for (const auto& [query, field] : std::vector<std::pair<std::string, std::string>>{
           {"?experiment=0", "experiment"}, {"?colour=red", "colour"}, {"?state=done", "state"}, {"?planner=greedy", "planner"},
           {"?limit=0", "limit"}, {"?limit=5000", "limit"}, {"?cursor=x", "cursor"}, {"?include=path", "include"}}) {
    const Response r = call(http::verb::get, "/api/sessions" + query);
    EXPECT_EQ(r.result(), http::status::bad_request) << query;
    EXPECT_NE(r.body().find(field), std::string::npos) << query << ": " << r.body();
  }
}

TEST_F(SessionApiTest, ResultsComeAsOneArchive) {
  const int id = create({{"steps", 5}, {"budget", 2000}, {"period_ms", 0}, {"autostart", false}})["id"];
  const std::string zip = "/api/sessions/" + std::to_string(id) + "/results.zip";
  EXPECT_EQ(call(http::verb::get, zip).result(), http::status::conflict);  // not yet
  act(id, "start");
  wait_for(id, [](const auto& s) { return s["results_ready"] == true; });
  const Response r = call(http::verb::get, zip);
  ASSERT_EQ(r.result(), http::status::ok);
  EXPECT_EQ(r[http::field::content_type], "application/zip");
  const auto files = unzip(r.body());
  const std::string folder = "session-" + std::to_string(id) + "/";
  for (const char* name : {"summary.json", "path.csv", "labelling.png", "truth.png", "path.png", "model.curio"}) {
    ASSERT_TRUE(files.contains(folder + name)) << name;
    EXPECT_EQ(files.at(folder + name), file_bytes(app_->folder().sessions() / std::to_string(id) / name)) << name;
  }
}

TEST_F(SessionApiTest, AMapWithSessionsIsDeletedOnlyWithThem) {
  const int id = create({{"steps", 3}, {"budget", 1000}, {"period_ms", 0}})["id"];
  wait_for(id, [](const auto& s) { return s["results_ready"] == true; });
  const std::string map = "/api/maps/" + std::to_string(map_id_);
  const Response refused = call(http::verb::delete_, map);
  ASSERT_EQ(refused.result(), http::status::conflict);  // before: deleted, leaving the session a dangling map_id
  EXPECT_NE(body_json(refused)["detail"].get<std::string>().find("?with_sessions=true"), std::string::npos);
  EXPECT_EQ(call(http::verb::get, map).result(), http::status::ok);
  EXPECT_EQ(call(http::verb::delete_, map + "?with_sessions=maybe").result(), http::status::bad_request);
  ASSERT_EQ(call(http::verb::delete_, map + "?with_sessions=true").result(), http::status::no_content);
  EXPECT_EQ(call(http::verb::get, "/api/sessions/" + std::to_string(id)).result(), http::status::not_found);
  EXPECT_FALSE(std::filesystem::exists(app_->folder().sessions() / std::to_string(id)));
  EXPECT_EQ(call(http::verb::get, map).result(), http::status::not_found);
  EXPECT_EQ(call(http::verb::get, map + "/comparison").result(), http::status::not_found);  // before: 200
}

}  // namespace
}  // namespace curio::server
