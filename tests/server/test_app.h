// The whole server in process (ServerApp, as curio-server assembles it) over a
// data folder of its own, with a 128×128 map of two halves and its labels,
// requests sent through its router, and every session event recorded.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <mutex>
#include <opencv2/imgcodecs.hpp>
#include <thread>

#include "server/app/server_app.h"
#include "server/wire/session_json.h"
#include "tests/core/test_data.h"
#include "tests/server/http_test_util.h"

namespace curio::testing {

// What sessions told their watchers, per session, as the streams send it.
class RecordedEvents : public server::SessionEvents {
 public:
  void step(std::int64_t s, const CellGrid& g, const server::StepView& v, const std::string&) override {
    std::lock_guard<std::mutex> lock(mutex_);
    steps_[s].push_back(server::step_json(v, g));
  }
  void state(std::int64_t s, server::SessionState st, const std::string&) override {
    std::lock_guard<std::mutex> lock(mutex_);
    states_[s].push_back(st);
  }
  void results(std::int64_t s, std::int64_t, const RunReport* r, const std::string& error) override {
    std::lock_guard<std::mutex> lock(mutex_);
    results_[s].push_back(r ? "" : error);
  }
  void ended_without_results(std::int64_t s) override {
    std::lock_guard<std::mutex> lock(mutex_);
    results_[s].push_back("(none)");
  }
  void gone(std::int64_t s, const std::string&) override {
    std::lock_guard<std::mutex> lock(mutex_);
    ++gone_[s];
  }
  std::vector<nlohmann::json> steps(std::int64_t s) {
    std::lock_guard<std::mutex> lock(mutex_);
    return steps_[s];
  }
  std::vector<server::SessionState> states(std::int64_t s) {
    std::lock_guard<std::mutex> lock(mutex_);
    return states_[s];
  }
  std::vector<std::string> results(std::int64_t s) {
    std::lock_guard<std::mutex> lock(mutex_);
    return results_[s];
  }
  int gone(std::int64_t s) {
    std::lock_guard<std::mutex> lock(mutex_);
    return gone_[s];
  }

 private:
  std::mutex mutex_;
  std::map<std::int64_t, std::vector<nlohmann::json>> steps_;
  std::map<std::int64_t, std::vector<server::SessionState>> states_;
  std::map<std::int64_t, std::vector<std::string>> results_;
  std::map<std::int64_t, int> gone_;
};

inline server::ServerOptions test_options(const std::filesystem::path& dir) {
  server::ServerOptions o;
  o.data_dir = dir;
  o.vocab_dir = source_dir() + "/data/vocab";
  o.openapi = source_dir() + "/api/openapi.yaml";
  o.workers = 2;
  return o;
}

// A map with some structure: its left half one flat colour (class 1), its right half noise (class 0).
inline std::pair<std::string, std::string> two_halves_map(int size = 128) {
  cv::Mat img(size, size, CV_8UC3), labels(size, size, CV_8UC1, cv::Scalar(0));
  cv::randu(img, 0, 255);
  img(cv::Rect(0, 0, size / 2, size)).setTo(cv::Scalar(20, 200, 40));
  labels(cv::Rect(0, 0, size / 2, size)).setTo(cv::Scalar(1));
  std::vector<unsigned char> png, label_png;
  cv::imencode(".png", img, png);
  cv::imencode(".png", labels, label_png);
  return {{png.begin(), png.end()}, {label_png.begin(), label_png.end()}};
}

class AppTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(::testing::TempDir()) /
           ("app-" + std::to_string(::getpid()) + "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    open();
    const auto [png, labels] = two_halves_map();
    map_id_ = body_json(call(server::http::verb::post, "/api/maps?name=m", png))["id"].get<int>();
    call(server::http::verb::put, "/api/maps/" + std::to_string(map_id_) + "/labels", labels);
    app_->maps().wait_idle();
  }
  void TearDown() override {
    app_.reset();
    std::filesystem::remove_all(dir_);
  }
  // A server over the data folder (again, after close(): a restart).
  void open() {
    events_ = std::make_unique<RecordedEvents>();
    server::ServerOptions options = test_options(dir_);
    customise(options);
    app_ = std::make_unique<server::ServerApp>(options);
    app_->events().add(events_.get());
    app_->start();
  }
  // A test's own limits and settings, before the server is built.
  virtual void customise(server::ServerOptions&) {}
  void close() {
    app_.reset();
    events_.reset();
  }
  server::Response call(server::http::verb m, const std::string& target, std::string body = "") {
    return app_->router().handle(request(m, target, std::move(body)));
  }
  nlohmann::json create(nlohmann::json body) {
    body["map_id"] = map_id_;
    const server::Response r = call(server::http::verb::post, "/api/sessions", body.dump());
    EXPECT_EQ(r.result(), server::http::status::created) << r.body();
    return body_json(r);
  }
  nlohmann::json get(int id) { return body_json(call(server::http::verb::get, "/api/sessions/" + std::to_string(id))); }
  server::Response act(int id, const std::string& action) {
    return call(server::http::verb::post, "/api/sessions/" + std::to_string(id) + "/" + action);
  }
  // Polls (bounded) until pred holds for the session's record.
  nlohmann::json wait_for(int id, const std::function<bool(const nlohmann::json&)>& pred) {
    for (int i = 0; i < 4000; ++i) {
      const auto s = get(id);
      if (pred(s)) return s;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ADD_FAILURE() << "timed out waiting for session " << id;
    return get(id);
  }
  // The step events of a session that has ended. Its record says "finished" a moment before
  // the last step's event is out (the event is delivered outside the session's lock), so this
  // waits (bounded) for the ending's state event, which is published after the last step's.
  std::vector<nlohmann::json> finished_frames(int id) {
    for (int i = 0; i < 4000; ++i) {
      const auto states = events_->states(id);
      if (std::find_if(states.begin(), states.end(), server::has_ended) != states.end()) return events_->steps(id);
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ADD_FAILURE() << "session " << id << " published no ending";
    return events_->steps(id);
  }

  std::filesystem::path dir_;
  std::unique_ptr<RecordedEvents> events_;
  std::unique_ptr<server::ServerApp> app_;
  int map_id_ = 0;
};

}  // namespace curio::testing
