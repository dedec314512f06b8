// The session service on its own, without HTTP or JSON: the state machine as
// data, actions from many threads at once, shutdown and deletion while work
// is in flight, and restoring after a restart once the map is ready.
#include "server/sessions/session_service.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <boost/asio/post.hpp>
#include <fstream>
#include <nlohmann/json.hpp>
#include <future>
#include <random>
#include <thread>

#include "core/world/generative_world.h"
#include "server/sessions/once_work.h"
#include "server/sessions/run_view_file.h"
#include "server/wire/session_json.h"
#include "tests/server/test_app.h"
#include "tests/server/test_store.h"

namespace curio::server {
namespace {

// Maps for the service: one generated world, whose extraction "ends" when the test says so.
class WorldMaps : public MapSource {
 public:
  explicit WorldMaps(boost::asio::thread_pool& workers) : workers_(workers) {
    WorldParams p;
    p.cols = p.rows = 12;
    p.cell_px = 8;
    p.num_topics = 3;
    p.words_per_cell = 40;
    world_ = sample_world(p, 7);
  }
  bool exists(std::int64_t map) override { return map == 1; }
  std::string name(std::int64_t) override { return "world"; }
  std::shared_ptr<const CellWords> words(std::int64_t map, int) override { return map == 1 && ready_ ? world_.words : nullptr; }
  bool has_labels(std::int64_t) override { return true; }
  std::optional<GroundTruth> ground_truth(std::int64_t, const CellWords&) override { return ground_truth_from_world(world_); }
  cv::Mat image(std::int64_t) override { return cv::Mat(96, 96, CV_8UC3, cv::Scalar(90, 90, 90)); }
  void when_settled(std::int64_t, std::function<void()> then) override {
    std::lock_guard<std::mutex> lock(mutex_);
    if (ready_) boost::asio::post(workers_, std::move(then));
    else waiting_.push_back(std::move(then));
  }
  void settle(bool ready) {
    std::lock_guard<std::mutex> lock(mutex_);
    ready_ = ready;
    for (auto& f : waiting_) boost::asio::post(workers_, std::move(f));
    waiting_.clear();
  }

 private:
  boost::asio::thread_pool& workers_;
  World world_;
  std::mutex mutex_;
  bool ready_ = true;
  std::vector<std::function<void()>> waiting_;
};

SessionRequest request(std::int64_t steps, std::int64_t budget, bool autostart, std::int64_t period_ms = 2) {
  params::RawValue given;
  given.kind = params::RawValue::Kind::kObject;
  const auto integer = [](std::int64_t v) {
    params::RawValue r;
    r.kind = params::RawValue::Kind::kInteger;
    r.integer = v;
    r.shown = std::to_string(v);
    return r;
  };
  params::RawValue flag;
  flag.kind = params::RawValue::Kind::kBool;
  flag.flag = autostart;
  given.members = {{"map_id", integer(1)}, {"steps", integer(steps)}, {"budget", integer(budget)},
                   {"period_ms", integer(period_ms)}, {"K", integer(3)}, {"autostart", flag}};
  return parse_session_request(given);
}

class ServiceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(::testing::TempDir()) /
           ("service-" + std::to_string(::getpid()) + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    open();
  }
  void TearDown() override {
    service_.reset();
    store_.reset();
    std::filesystem::remove_all(dir_);
  }
  void open() {
    service_.reset();
    store_ = std::make_unique<testing::TestStore>(dir_);
    SessionServiceOptions options;
    options.results_dir = dir_ / "sessions";
    service_ = std::make_unique<SessionService>(workers_, maps_, options, &store_->sessions);
    service_->set_events(&events_);
  }
  SessionInfo wait_for(std::int64_t id, const std::function<bool(const SessionInfo&)>& pred) {
    for (int i = 0; i < 4000; ++i) {
      const SessionInfo s = service_->info(id);
      if (pred(s)) return s;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ADD_FAILURE() << "timed out waiting for session " << id;
    return service_->info(id);
  }

  std::filesystem::path dir_;
  boost::asio::thread_pool workers_{2};
  WorldMaps maps_{workers_};
  testing::RecordedEvents events_;
  std::unique_ptr<testing::TestStore> store_;
  std::unique_ptr<SessionService> service_;
};

TEST(SessionStates, TheRulesAreDataAndEveryRefusalSaysWhatIsPossible) {
  for (const SessionState state : all_session_states()) {
    const auto allowed = allowed_actions(state);
    for (const SessionAction action : {SessionAction::kStart, SessionAction::kResume, SessionAction::kPause,
                                       SessionAction::kStep, SessionAction::kStop}) {
      const bool listed = std::find(allowed.begin(), allowed.end(), action) != allowed.end();
      EXPECT_EQ(next_state(state, action).has_value(), listed) << to_string(state) << " " << to_string(action);
      if (listed) continue;
      const std::string why = refusal(state, action);
      EXPECT_NE(why.find("this one is " + to_string(state)), std::string::npos) << why;
      for (const SessionAction a : allowed) EXPECT_NE(why.find(to_string(a)), std::string::npos) << why;
    }
    EXPECT_EQ(allowed.empty(), has_ended(state)) << to_string(state);  // only ended sessions take no action
  }
  EXPECT_EQ(next_state(SessionState::kRunning, SessionAction::kPause), SessionState::kPaused);
  EXPECT_EQ(next_state(SessionState::kCreated, SessionAction::kStep), SessionState::kPaused);
  EXPECT_EQ(parse_session_action("resume"), SessionAction::kResume);
  EXPECT_FALSE(parse_session_action("fly"));
}

TEST_F(ServiceTest, InfoListsTheActionsAllowedNow) {
  const SessionInfo created = service_->create(request(1000, 200, false));
  EXPECT_EQ(created.state, SessionState::kCreated);
  EXPECT_EQ(created.actions, allowed_actions(SessionState::kCreated));
  const SessionInfo running = service_->control(created.id, SessionAction::kStart);
  EXPECT_EQ(running.state, SessionState::kRunning);
  EXPECT_EQ(running.actions, (std::vector<SessionAction>{SessionAction::kPause, SessionAction::kStop}));
  try {
    service_->control(created.id, SessionAction::kStart);
    ADD_FAILURE() << "a running session was started again";
  } catch (const ServiceError& e) {
    EXPECT_EQ(e.kind(), ServiceError::Kind::kConflict);
    EXPECT_NE(std::string(e.what()).find("possible now: pause, stop"), std::string::npos) << e.what();
  }
  EXPECT_EQ(service_->control(created.id, SessionAction::kStop).state, SessionState::kFinished);
  EXPECT_TRUE(service_->info(created.id).actions.empty());
}

TEST_F(ServiceTest, ActionsFromManyThreadsLeaveOneConsistentRun) {
  const std::int64_t id = service_->create(request(100000, 300, true)).id;
  std::atomic<int> accepted{0}, refused{0};
  std::vector<std::thread> clients;
  for (int t = 0; t < 8; ++t)
    clients.emplace_back([&, t] {
      std::mt19937 rng(t);
      const SessionAction actions[] = {SessionAction::kPause, SessionAction::kResume, SessionAction::kStep};
      for (int i = 0; i < 150; ++i) {
        try {
          service_->control(id, actions[rng() % 3]);
          ++accepted;
        } catch (const ServiceError& e) {
          EXPECT_EQ(e.kind(), ServiceError::Kind::kConflict);
          ++refused;
        }
        (void)service_->info(id);
        (void)service_->snapshot(id);
        std::this_thread::sleep_for(std::chrono::microseconds(300));
      }
    });
  for (auto& c : clients) c.join();
  service_->control(id, SessionAction::kStop);
  const SessionInfo done = wait_for(id, [](const SessionInfo& s) { return s.results_ready || !s.results_error.empty(); });
  EXPECT_TRUE(done.results_ready) << done.results_error;
  EXPECT_GT(accepted.load(), 0);
  // Every step happened once, in order, and the record agrees with the stream.
  const auto frames = events_.steps(id);
  ASSERT_EQ(frames.size(), done.steps_done);
  for (std::size_t i = 0; i < frames.size(); ++i) EXPECT_EQ(frames[i]["step"], i);
  EXPECT_EQ(events_.results(id).size(), 1u);  // results once
  EXPECT_EQ(service_->snapshot(id).path.size(), done.steps_done);
}

// Labelling the checkpoints while the walk goes on (EarlyEvaluation) must not
// change a number: the same session with it on and off writes the same
// summary.json but for ids and times.
TEST_F(ServiceTest, EarlyEvaluationChangesNoReportedNumber) {
  const auto summary_of = [&](bool early, const std::string& folder, bool parked = false) {
    SessionServiceOptions options;
    options.results_dir = dir_ / folder;
    options.batch_cache = dir_ / (folder + "-cache");
    if (parked) options.scratch_dir = dir_ / (folder + "-scratch");
    options.early_evaluation = early;
    SessionService service(workers_, maps_, options);
    const std::int64_t id = service.create(request(24, 4000, true, 2)).id;
    for (int i = 0; i < 4000 && !service.info(id).results_ready && service.info(id).results_error.empty(); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    EXPECT_TRUE(service.info(id).results_ready) << service.info(id).results_error;
    std::ifstream in(options.results_dir / std::to_string(id) / "summary.json");
    nlohmann::json j = nlohmann::json::parse(in);
    for (const char* key : {"source", "timings_s", "started_at", "finished_at"}) j.erase(key);
    return j;
  };
  const nlohmann::json early = summary_of(true, "early"), late = summary_of(false, "late");
  ASSERT_EQ(early["over_steps"].size(), 8u);  // every checkpoint compared, not only the end
  EXPECT_EQ(early, late) << early.dump(1) << "\n" << late.dump(1);
  EXPECT_EQ(summary_of(true, "parked", true), late) << "checkpoint labellings read back from the scratch folder";
}

// While a session runs, the Z_p of each checkpoint it has passed waits for the
// report in the scratch folder, not in memory (issue #10: a long session's RSS
// grew by one whole-map labelling per checkpoint), and goes once the report is made.
TEST_F(ServiceTest, CheckpointLabellingsWaitOnDiskAndGoWithTheReport) {
  SessionServiceOptions options;
  options.results_dir = dir_ / "results";
  options.batch_cache = dir_ / "cache";
  options.scratch_dir = dir_ / "scratch";
  SessionService service(workers_, maps_, options);
  const std::int64_t id = service.create(request(24, 4000, false)).id;  // checkpoints at 3, 6, ..., 24
  for (std::size_t taken = 1; taken <= 7; ++taken) {
    // The step before counts as taken a moment before it lets the next be asked for.
    for (int i = 0; i < 4000; ++i) {
      try {
        service.control(id, SessionAction::kStep);
        break;
      } catch (const ServiceError&) {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
    }
    for (int i = 0; i < 4000 && service.info(id).steps_done < taken; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  const auto parked = [&] {
    std::vector<std::string> names;
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(options.scratch_dir, ec))
      names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  };
  const std::string prefix = "session-" + std::to_string(id) + "-checkpoint-";
  const std::vector<std::string> expected = {prefix + "3.labels", prefix + "6.labels"};
  for (int i = 0; i < 4000 && parked() != expected; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  EXPECT_EQ(parked(), expected);
  service.control(id, SessionAction::kResume);
  for (int i = 0; i < 4000 && !service.info(id).results_ready && service.info(id).results_error.empty(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ASSERT_TRUE(service.info(id).results_ready) << service.info(id).results_error;
  EXPECT_TRUE(parked().empty());
  std::ifstream in(options.results_dir / std::to_string(id) / "summary.json");
  EXPECT_EQ(nlohmann::json::parse(in)["over_steps"].size(), 8u);
}

TEST(OnceWork, WhoeverComesFirstDoesItOnceAndTheOtherGetsTheResult) {
  boost::asio::thread_pool pool(2);
  std::atomic<int> runs{0};
  auto posted = std::make_shared<OnceWork<int>>([&] { return ++runs, 7; });
  posted->post(pool);
  pool.join();
  EXPECT_EQ(posted->take(), 7);  // done by a worker
  auto taken = std::make_shared<OnceWork<int>>([&] { return ++runs, 8; });
  EXPECT_EQ(taken->take(), 8);  // nobody began it: done here
  auto cancelled = std::make_shared<OnceWork<int>>([&] { return ++runs, 9; });
  cancelled->cancel();
  boost::asio::thread_pool other(1);
  cancelled->post(other);
  other.join();
  EXPECT_EQ(runs.load(), 2);  // a cancelled work is not begun by a worker
  EXPECT_EQ(cancelled->take(), 9);  // but still runs if asked for
  EXPECT_EQ(runs.load(), 3);
  auto failing = std::make_shared<OnceWork<int>>([]() -> int { throw std::runtime_error("no room"); });
  EXPECT_THROW(failing->take(), std::runtime_error);
}

TEST_F(ServiceTest, ShutdownWaitsForTheStepInFlightAndSavesItInterrupted) {
  const std::int64_t id = service_->create(request(1000, 3'000'000, true, 1)).id;  // each step a few tens of ms
  wait_for(id, [](const SessionInfo& s) { return s.steps_done >= 1; });
  service_->shutdown();  // returns once the step in flight has ended: nothing runs after it
  const std::size_t steps = events_.steps(id).size();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  EXPECT_EQ(events_.steps(id).size(), steps);
  const auto records = store_->sessions.list();
  ASSERT_EQ(records.size(), 1u);
  EXPECT_EQ(records[0].state, "interrupted");
  EXPECT_EQ(records[0].steps_done, static_cast<std::int64_t>(steps));
}

TEST_F(ServiceTest, DeletingWhileResultsAreComputedLeavesNothing) {
  const std::int64_t id = service_->create(request(3, 2000, true, 1)).id;
  wait_for(id, [](const SessionInfo& s) { return s.state == SessionState::kFinished; });
  std::promise<void> removed;
  service_->remove(id, [&] { removed.set_value(); });  // the results may be being written right now
  removed.get_future().wait();
  EXPECT_FALSE(std::filesystem::exists(dir_ / "sessions" / std::to_string(id)));
  EXPECT_TRUE(store_->sessions.list().empty());
  EXPECT_EQ(events_.gone(id), 1);
  EXPECT_THROW(service_->info(id), ServiceError);
}

TEST_F(ServiceTest, RestoreWaitsForTheMapThenReplaysExactly) {
  const std::int64_t id = service_->create(request(1000, 500, true)).id;
  wait_for(id, [](const SessionInfo& s) { return s.steps_done >= 6; });
  service_->control(id, SessionAction::kPause);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const SessionInfo before = service_->info(id);
  // A restart whose map is still being extracted: nothing comes back until it is ready.
  maps_.settle(false);
  open();
  service_->restore();
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_FALSE(service_->restored());
  EXPECT_FALSE(service_->exists(id));
  maps_.settle(true);
  service_->wait_restored();
  const SessionInfo after = service_->info(id);
  EXPECT_EQ(after.state, SessionState::kPaused);
  EXPECT_EQ(after.steps_done, before.steps_done);
  ASSERT_TRUE(after.last_step && before.last_step);
  EXPECT_EQ(after.last_step->record.cell, before.last_step->record.cell);  // replayed exactly (budget mode)
  EXPECT_EQ(after.last_step->record.labels, before.last_step->record.labels);
}

// A finished session comes back from the view it kept beside its results, not
// by running every step again: the same hello, info, cells and label grid, and
// no step replayed (the replay cost as long as the run: issue #10's notes).
TEST_F(ServiceTest, AFinishedSessionComesBackFromItsKeptViewWithoutReplaying) {
  const std::int64_t id = service_->create(request(12, 500, true)).id;
  wait_for(id, [](const SessionInfo& s) { return s.results_ready; });
  const auto view_file = run_view_file(dir_ / "sessions" / std::to_string(id));
  ASSERT_TRUE(std::filesystem::exists(view_file));
  const nlohmann::json hello = snapshot_json(service_->snapshot(id));
  const nlohmann::json info = session_json(service_->info(id));
  const std::string grid = service_->label_grid(id);
  std::vector<nlohmann::json> cells;
  for (int col = 0; col < 12; ++col) cells.push_back(cell_json(service_->cell(id, col, col % 12)));

  open();
  service_->restore();
  service_->wait_restored();
  EXPECT_EQ(service_->metrics().replayed_steps, 0u);
  EXPECT_EQ(snapshot_json(service_->snapshot(id)), hello);
  EXPECT_EQ(session_json(service_->info(id)), info);
  EXPECT_EQ(service_->label_grid(id), grid);
  for (int col = 0; col < 12; ++col) EXPECT_EQ(cell_json(service_->cell(id, col, col % 12)), cells[col]) << col;
  EXPECT_TRUE(service_->info(id).results_ready);
}

// Without its view (a data folder from before views were kept, or a file that
// went bad) a finished session is replayed as before, keeps the view then, and
// the next restart uses it. A paused session is always replayed: it goes on.
TEST_F(ServiceTest, WithoutAGoodKeptViewTheSessionIsReplayedOnceAndKeepsOne) {
  const std::int64_t done = service_->create(request(12, 500, true)).id;
  wait_for(done, [](const SessionInfo& s) { return s.results_ready; });
  const std::int64_t paused = service_->create(request(1000, 500, true)).id;
  wait_for(paused, [](const SessionInfo& s) { return s.steps_done >= 3; });
  service_->control(paused, SessionAction::kPause);
  wait_for(paused, [](const SessionInfo& s) { return s.state == SessionState::kPaused; });
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const std::size_t paused_steps = service_->info(paused).steps_done;
  const SessionInfo before = service_->info(done);
  const auto view_file = run_view_file(dir_ / "sessions" / std::to_string(done));
  std::ofstream(view_file, std::ios::binary | std::ios::trunc) << "curio-session-view 1\nsession 1\n";  // torn by hand

  open();
  service_->restore();
  service_->wait_restored();
  EXPECT_EQ(service_->metrics().replayed_steps, 12u + paused_steps);
  const SessionInfo after = service_->info(done);
  EXPECT_EQ(after.state, SessionState::kFinished);
  EXPECT_TRUE(after.results_ready);
  ASSERT_TRUE(after.last_step && before.last_step);
  EXPECT_EQ(after.last_step->record.cell, before.last_step->record.cell);  // replayed exactly (budget mode)
  EXPECT_EQ(after.last_step->record.labels, before.last_step->record.labels);
  EXPECT_NO_THROW(load_run_view(view_file, done, after.grid, 12));  // kept again, whole

  open();
  service_->restore();
  service_->wait_restored();
  EXPECT_EQ(service_->metrics().replayed_steps, paused_steps);  // the paused one only
  EXPECT_EQ(service_->info(paused).state, SessionState::kPaused);
  EXPECT_EQ(service_->info(done).last_step->record.labels, before.last_step->record.labels);
}

}  // namespace
}  // namespace curio::server
