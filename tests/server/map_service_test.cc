#include "core/explore/planner.h"
#include "server/app/server_app.h"
#include "tests/server/http_test_util.h"
#include "tests/server/test_app.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <opencv2/imgcodecs.hpp>
#include <fstream>
#include <sstream>

#include "tests/core/test_data.h"

namespace curio::server {
namespace {

std::string png(int w, int h, int type = CV_8UC3) {
  cv::Mat m(h, w, type);
  cv::randu(m, 0, 255);
  std::vector<unsigned char> out;
  cv::imencode(".png", m, out);
  return {out.begin(), out.end()};
}

using curio::testing::body_json;
using curio::testing::request;

class MapServiceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(::testing::TempDir()) / ("maps-" + std::to_string(::getpid()) + "-" +
                                                           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    open();
  }
  void TearDown() override {
    close();
    std::filesystem::remove_all(dir_);
  }
  void open() {
    ServerOptions options = testing::test_options(dir_);
    options.maps.image.max_pixels = 4'000'000;
    app_ = std::make_unique<ServerApp>(options);
    app_->start();
  }
  void close() { app_.reset(); }
  Response call(http::verb m, const std::string& target, std::string body = "") {
    return app_->router().handle(request(m, target, std::move(body)));
  }
  MapCatalog& maps() { return app_->maps(); }

  std::filesystem::path dir_;
  std::unique_ptr<ServerApp> app_;
};

TEST_F(MapServiceTest, UploadExtractsWordsInTheBackground) {
  const std::string image = png(96, 64);
  const Response created = call(http::verb::post, "/api/maps?name=test%20map", image);
  ASSERT_EQ(created.result(), http::status::accepted) << created.body();
  const auto id = body_json(created)["id"].get<int>();
  EXPECT_EQ(created[http::field::location], "/api/maps/" + std::to_string(id));
  maps().wait_idle();
  const auto map = body_json(call(http::verb::get, "/api/maps/" + std::to_string(id)));
  EXPECT_EQ(map["name"], "test map");
  EXPECT_EQ(map["status"], "ready");
  EXPECT_EQ(map["width"], 96);
  EXPECT_GT(map["words"].get<int>(), 96 * 64 - 1);
  EXPECT_EQ(map["words_summary"]["vocabulary"], 6000);
  ASSERT_NE(maps().words(id, 16), nullptr);
  EXPECT_EQ(call(http::verb::get, "/api/maps/" + std::to_string(id) + "/image").body(), image);
  EXPECT_EQ(call(http::verb::get, "/api/maps/" + std::to_string(id) + "/thumbnail")[http::field::content_type], "image/png");
  const Response preview = call(http::verb::get, "/api/maps/" + std::to_string(id) + "/preview");
  EXPECT_EQ(preview[http::field::content_type], "image/jpeg");
  const cv::Mat decoded = cv::imdecode(std::vector<unsigned char>(preview.body().begin(), preview.body().end()), cv::IMREAD_COLOR);
  EXPECT_EQ(decoded.cols, 96);  // small maps keep their size
  EXPECT_EQ(body_json(call(http::verb::get, "/api/maps"))["maps"].size(), 1u);
}

TEST_F(MapServiceTest, BadUploadsGetTheDocumentedProblems) {
  EXPECT_EQ(call(http::verb::post, "/api/maps", png(8, 8)).result(), http::status::bad_request);  // no name
  EXPECT_EQ(call(http::verb::post, "/api/maps?name=x", "").result(), http::status::unprocessable_entity);
  EXPECT_EQ(call(http::verb::post, "/api/maps?name=x", "GIF89a....").result(), http::status::unsupported_media_type);
  std::string corrupt = png(8, 8).substr(0, 20);
  EXPECT_EQ(call(http::verb::post, "/api/maps?name=x", corrupt).result(), http::status::unprocessable_entity);
  const Response big = call(http::verb::post, "/api/maps?name=x", png(3000, 2000, CV_8UC1));
  EXPECT_EQ(big.result(), http::status::payload_too_large);
  EXPECT_NE(body_json(big)["detail"].get<std::string>().find("3000x2000"), std::string::npos);
  EXPECT_EQ(call(http::verb::get, "/api/maps/77").result(), http::status::not_found);
  EXPECT_EQ(call(http::verb::get, "/api/maps/abc").result(), http::status::not_found);
  EXPECT_TRUE(body_json(call(http::verb::get, "/api/maps"))["maps"].empty());  // nothing stored
}

TEST_F(MapServiceTest, CorruptImageDataFailsExtractionWithAReason) {
  std::string bytes = png(64, 64);
  for (std::size_t i = 60; i < bytes.size() - 20; ++i) bytes[i] = static_cast<char>(i * 7);
  const auto id = body_json(call(http::verb::post, "/api/maps?name=broken", bytes))["id"].get<int>();
  maps().wait_idle();
  const auto map = body_json(call(http::verb::get, "/api/maps/" + std::to_string(id)));
  EXPECT_EQ(map["status"], "failed");
  EXPECT_FALSE(map["error"].get<std::string>().empty());
}

TEST_F(MapServiceTest, LabelsMustMatchTheMapSize) {
  const auto id = body_json(call(http::verb::post, "/api/maps?name=m", png(40, 30)))["id"].get<int>();
  const std::string labels = "/api/maps/" + std::to_string(id) + "/labels";
  EXPECT_EQ(call(http::verb::put, labels, png(41, 30, CV_8UC1)).result(), http::status::unprocessable_entity);
  const Response ok = call(http::verb::put, labels, png(40, 30, CV_8UC1));
  EXPECT_EQ(ok.result(), http::status::ok);
  EXPECT_TRUE(body_json(ok)["has_labels"].get<bool>());
}

TEST_F(MapServiceTest, BrokenLabelsAreRefusedAndTheGoodOnesKept) {
  const auto id = body_json(call(http::verb::post, "/api/maps?name=m", png(40, 30)))["id"].get<int>();
  const std::string labels = "/api/maps/" + std::to_string(id) + "/labels";
  const std::string good = png(40, 30, CV_8UC1);
  ASSERT_EQ(call(http::verb::put, labels, good).result(), http::status::ok);
  const auto stored = [&] {
    std::ifstream in(maps().store().labels_path(id), std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  // Cut short: no IEND chunk.
  const Response truncated = call(http::verb::put, labels, good.substr(0, good.size() - 40));
  EXPECT_EQ(truncated.result(), http::status::unprocessable_entity);
  // Whole in shape, damaged inside: only decoding finds it.
  std::string damaged = good;
  const std::size_t idat = damaged.find("IDAT");
  ASSERT_NE(idat, std::string::npos);
  for (std::size_t i = idat + 8; i < idat + 40 && i < damaged.size() - 12; ++i) damaged[i] = static_cast<char>(~damaged[i]);
  const Response corrupt = call(http::verb::put, labels, damaged);
  EXPECT_EQ(corrupt.result(), http::status::unprocessable_entity) << corrupt.body();
  EXPECT_NE(body_json(corrupt)["detail"].get<std::string>().find("unchanged"), std::string::npos);
  EXPECT_EQ(stored(), good);
}

TEST_F(MapServiceTest, DeleteRemovesTheMap) {
  const auto id = body_json(call(http::verb::post, "/api/maps?name=m", png(40, 30)))["id"].get<int>();
  maps().wait_idle();
  EXPECT_EQ(call(http::verb::delete_, "/api/maps/" + std::to_string(id)).result(), http::status::no_content);
  EXPECT_EQ(call(http::verb::get, "/api/maps/" + std::to_string(id)).result(), http::status::not_found);
  EXPECT_EQ(maps().words(id, 16), nullptr);
  EXPECT_FALSE(std::filesystem::exists(dir_ / "maps" / std::to_string(id)));
}

TEST_F(MapServiceTest, RestartKeepsMapsAndRecomputesTheirWords) {
  const auto id = body_json(call(http::verb::post, "/api/maps?name=kept", png(48, 48)))["id"].get<int>();
  maps().wait_idle();
  const auto words_before = maps().words(id, 16)->num_words();
  close();
  open();
  const auto map = body_json(call(http::verb::get, "/api/maps/" + std::to_string(id)));
  EXPECT_EQ(map["name"], "kept");
  EXPECT_EQ(map["status"], "ready");
  maps().resume_pending();
  maps().wait_idle();
  ASSERT_NE(maps().words(id, 16), nullptr);
  EXPECT_EQ(maps().words(id, 16)->num_words(), words_before);
}

// A thumbnail that cannot be written (here a folder in its place; on a real
// server a full disk) must not mark the map failed: failed maps are never
// extracted again, so a passing full disk would lose the map for good.
TEST_F(MapServiceTest, AMapWhosePicturesCannotBeWrittenStaysReady) {
  const auto id = body_json(call(http::verb::post, "/api/maps?name=pictures", png(48, 48)))["id"].get<int>();
  maps().wait_idle();
  close();
  const auto thumbnail = dir_ / "maps" / std::to_string(id) / "thumbnail.png";
  std::filesystem::remove(thumbnail);
  std::filesystem::create_directories(thumbnail / "in-the-way");
  open();
  maps().resume_pending();
  maps().wait_idle();
  const auto map = body_json(call(http::verb::get, "/api/maps/" + std::to_string(id)));
  EXPECT_EQ(map["status"], "ready") << map.dump();
  EXPECT_NE(maps().words(id, 16), nullptr);
}

TEST_F(MapServiceTest, PlannersAndHealthAnswer) {
  const auto planners = body_json(call(http::verb::get, "/api/planners"))["planners"];
  ASSERT_EQ(planners.size(), planner_catalogue().size());
  EXPECT_EQ(planners[3]["name"], "topic-perplexity");
  EXPECT_EQ(planners[3]["params"][0]["name"], "min_d2");
  EXPECT_EQ(body_json(call(http::verb::get, "/api/health"))["status"], "ok");
  EXPECT_NE(call(http::verb::get, "/api/metrics").body().find("curio_maps_ready"), std::string::npos);
}

// The API document and the router agree for the map service's routes: every
// documented map path answers (not 404), and every route it registers is documented.
TEST_F(MapServiceTest, OpenApiDocumentMatchesTheRoutes) {
  const Response doc = call(http::verb::get, "/api/openapi.yaml");
  ASSERT_EQ(doc.result(), http::status::ok);
  std::vector<std::string> documented;
  std::istringstream lines(doc.body());
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("  /api/", 0) == 0 && line.back() == ':') documented.push_back(line.substr(2, line.size() - 3));
  EXPECT_GE(documented.size(), 8u);
  for (std::string path : documented) {
    if (path.rfind("/api/session", 0) == 0 || path.ends_with("/comparison"))
      continue;  // the session routes: checked in their own test
    const auto brace = path.find("{id}");
    if (brace != std::string::npos) path.replace(brace, 4, "999");
    const Response r = call(http::verb::get, path);
    if (r.result() == http::status::not_found) {
      EXPECT_NE(nlohmann::json::parse(r.body())["title"], "Not found") << path << " is documented but not routed";
    }
  }
  for (const char* routed : {"/api/health", "/api/metrics", "/api/planners", "/api/maps", "/api/maps/{id}",
                             "/api/maps/{id}/labels", "/api/maps/{id}/image", "/api/maps/{id}/thumbnail", "/api/maps/{id}/preview"})
    EXPECT_NE(std::find(documented.begin(), documented.end(), routed), documented.end()) << routed << " undocumented";
}

}  // namespace
}  // namespace curio::server
