#include "server/http/router.h"
#include "tests/server/http_test_util.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <thread>

#include "server/http/static_files.h"
#include "server/http/url.h"
#include "server/store/database.h"
#include "tests/lib/test_folder.h"

namespace curio::server {
namespace {

using curio::testing::body_json;
using curio::testing::request;

TEST(Router, MatchesPatternsAndDecodesQueries) {
  Router router;
  RouteOptions sized;
  sized.query = {"size"};
  router.add(http::verb::get, "/api/maps/{id}/image", [](const Request&, const RouteMatch& m) {
    return json_response(http::status::ok, {{"id", m.params.at("id")}, {"size", m.query.at("size")}});
  }, sized);
  const Response r = router.handle(request(http::verb::get, "/api/maps/42/image?size=big%20one"));
  EXPECT_EQ(r.result(), http::status::ok);
  EXPECT_EQ(body_json(r)["id"], "42");
  EXPECT_EQ(body_json(r)["size"], "big one");
}

TEST(Router, UnknownPathsAndMethodsGetProblems) {
  Router router;
  router.add(http::verb::get, "/api/health", [](const Request&, const RouteMatch&) {
    return json_response(http::status::ok, {{"status", "ok"}});
  });
  const Response missing = router.handle(request(http::verb::get, "/api/nope"));
  EXPECT_EQ(missing.result(), http::status::not_found);
  EXPECT_EQ(missing[http::field::content_type], "application/problem+json");
  EXPECT_EQ(body_json(missing)["status"], 404);
  const Response wrong = router.handle(request(http::verb::delete_, "/api/health"));
  EXPECT_EQ(wrong.result(), http::status::method_not_allowed);
  EXPECT_NE(body_json(wrong)["detail"].get<std::string>().find("DELETE"), std::string::npos);
}

TEST(Router, HandlerProblemsAndFailuresBecomeProblemResponses) {
  Router router;
  router.add(http::verb::get, "/a", [](const Request&, const RouteMatch&) -> Response {
    throw HttpProblem{http::status::conflict, "Busy", "try later"};
  });
  router.add(http::verb::get, "/b", [](const Request&, const RouteMatch&) -> Response {
    throw std::runtime_error("disk on fire");
  });
  EXPECT_EQ(router.handle(request(http::verb::get, "/a")).result(), http::status::conflict);
  const Response b = router.handle(request(http::verb::get, "/b"));
  EXPECT_EQ(b.result(), http::status::internal_server_error);
  // The cause goes to the log; the client learns an incident happened, not the library's words.
  EXPECT_EQ(body_json(b)["detail"].get<std::string>().find("disk on fire"), std::string::npos);
  EXPECT_NE(body_json(b)["detail"].get<std::string>().find("incident"), std::string::npos);
}

TEST(Router, ErrorsOfTheLayersBelowBecomeTheirStatus) {
  Router router;
  const auto failing = [&](const std::string& path, auto make_error) {
    router.add(http::verb::get, path, [make_error](const Request&, const RouteMatch&) -> Response { throw make_error(); });
  };
  failing("/full", [] { return std::system_error(ENOSPC, std::generic_category(), "cannot write /data/x"); });
  failing("/ro", [] { return std::system_error(EROFS, std::generic_category(), "cannot write /data/x"); });
  failing("/busy", [] { return ServiceError(ServiceError::Kind::kBusy, "Too many", "retry later"); });
  failing("/gone", [] { return ServiceError(ServiceError::Kind::kNotFound, "Unknown map", "no map 4"); });
  failing("/store", [] { return StoreError(StoreError::Cause::kFull, "the disk holding /data is full"); });
  EXPECT_EQ(router.handle(request(http::verb::get, "/full")).result(), http::status::insufficient_storage);
  EXPECT_EQ(router.handle(request(http::verb::get, "/ro")).result(), http::status::service_unavailable);
  const Response busy = router.handle(request(http::verb::get, "/busy"));
  EXPECT_EQ(busy.result(), http::status::service_unavailable);
  EXPECT_EQ(busy[http::field::retry_after], "5");
  EXPECT_EQ(router.handle(request(http::verb::get, "/gone")).result(), http::status::not_found);
  const Response full = router.handle(request(http::verb::get, "/store"));
  EXPECT_EQ(full.result(), http::status::insufficient_storage);
  EXPECT_NE(body_json(full)["detail"].get<std::string>().find("is full"), std::string::npos);
}

TEST(Router, RefusesQueriesItDoesNotKnowAndTargetsThatAreNotText) {
  Router router;
  RouteOptions named;
  named.query = {"name"};
  router.add(http::verb::get, "/api/maps", [](const Request&, const RouteMatch& m) {
    return json_response(http::status::ok, {{"name", m.query.count("name") ? m.query.at("name") : ""}});
  }, named);
  EXPECT_EQ(body_json(router.handle(request(http::verb::get, "/api/maps?name=a%20b")))["name"], "a b");
  const Response unknown = router.handle(request(http::verb::get, "/api/maps?nmae=x"));
  EXPECT_EQ(unknown.result(), http::status::bad_request);
  EXPECT_NE(body_json(unknown)["detail"].get<std::string>().find("accepted: name"), std::string::npos);
  EXPECT_EQ(router.handle(request(http::verb::get, "/api/maps?name=%ff")).result(), http::status::bad_request);
  EXPECT_EQ(router.handle(request(http::verb::get, "/api/ma%00ps")).result(), http::status::bad_request);
}

TEST(Router, AsyncHandlersAnswerFromAnotherThreadOnce) {
  Router router;
  router.add_async(http::verb::get, "/later", [](const Request&, const RouteMatch&, Reply reply) {
    std::thread([reply] {
      reply(json_response(http::status::ok, {{"late", true}}));
      reply(json_response(http::status::conflict, {}));  // a second answer is ignored
    }).detach();
  });
  const Response r = router.handle(request(http::verb::get, "/later"));
  EXPECT_EQ(r.result(), http::status::ok);
  EXPECT_TRUE(body_json(r)["late"].get<bool>());
}

TEST(Utf8, AcceptsTextAndRefusesEveryMalformedSequence) {
  EXPECT_TRUE(is_valid_utf8("plain"));
  EXPECT_TRUE(is_valid_utf8("Z\xC3\xBCrich \xE2\x82\xAC \xF0\x9F\x8C\x8D"));
  std::size_t at = 0;
  for (const char* bad : {"\xff", "\xe2\x82", "\xc0\xaf", "\xed\xa0\x80", "\xf4\x90\x80\x80", "a\x80"}) {
    EXPECT_FALSE(is_valid_utf8(bad, &at)) << bad;
  }
  EXPECT_FALSE(is_valid_utf8("ok\xff", &at));
  EXPECT_EQ(at, 2u);
}

TEST(Router, BodyLimitsArePerRoute) {
  Router router;
  const auto ok = [](const Request&, const RouteMatch&) { return json_response(http::status::ok, {}); };
  RouteOptions upload;
  upload.max_body = 1 << 20;
  upload.upload = true;
  router.add(http::verb::post, "/api/maps", ok, upload);
  router.add(http::verb::get, "/api/maps", ok);
  ASSERT_NE(router.options(http::verb::post, "/api/maps?name=x"), nullptr);
  EXPECT_EQ(router.options(http::verb::post, "/api/maps?name=x")->max_body, 1u << 20);
  EXPECT_TRUE(router.options(http::verb::post, "/api/maps?name=x")->upload);
  EXPECT_EQ(router.options(http::verb::get, "/api/maps")->max_body, 64u * 1024);
  EXPECT_EQ(router.options(http::verb::post, "/elsewhere"), nullptr);
}

TEST(UrlDecode, HandlesEscapesAndMalformedInput) {
  EXPECT_EQ(url_decode("a%2Fb+c"), "a/b c");
  EXPECT_EQ(url_decode("100%"), "100%");
  EXPECT_EQ(url_decode("%zz"), "%zz");
}

// The root sits inside a folder of the test's own, with a secret beside it
// that no request may reach. Each test runs in its own process, in parallel
// with the others, so the folder is per process (it was once one shared
// "static-root", which a parallel test's SetUp emptied under this one).
class StaticFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::filesystem::create_directories(root_ / "js");
    std::ofstream(root_ / "index.html") << "<h1>hi</h1>";
    std::ofstream(root_ / "js" / "app.js") << "let x = 1;";
    std::ofstream(dir_ / "secret.txt") << "TOP-SECRET-CONTENT";
    std::filesystem::create_symlink(dir_ / "secret.txt", root_ / "link");
  }
  testing::TestFolder dir_{"static-files"};
  std::filesystem::path root_ = dir_ / "root";
};

TEST_F(StaticFilesTest, ServesFilesWithTheirTypes) {
  const StaticFiles files(root_);
  const Response index = files.serve(request(http::verb::get, "/"));
  EXPECT_EQ(index.result(), http::status::ok);
  EXPECT_EQ(index.body(), "<h1>hi</h1>");
  EXPECT_EQ(index[http::field::content_type], "text/html; charset=utf-8");
  EXPECT_EQ(files.serve(request(http::verb::get, "/js/app.js"))[http::field::content_type],
            "text/javascript; charset=utf-8");
}

TEST(Downloads, AreTypedByExtensionAndNamedForSaving) {
  const testing::TestFolder dir("downloads");
  std::ofstream(dir / "runs.csv") << "job,map\n";
  const Response csv = file_download(dir / "runs.csv", "experiment-3-runs.csv");
  EXPECT_EQ(csv.body(), "job,map\n");
  EXPECT_EQ(csv[http::field::content_type], "text/csv");
  EXPECT_EQ(csv[http::field::content_disposition], "attachment; filename=\"experiment-3-runs.csv\"");
  for (const auto& [name, type] : std::vector<std::pair<std::string, std::string>>{
           {"summary.json", "application/json"}, {"labelling.png", "image/png"}, {"results.zip", "application/zip"},
           {"model.curio", "application/octet-stream"}, {"index.html", "text/html; charset=utf-8"}})
    EXPECT_EQ(media_type_of(name), type) << name;
}

TEST_F(StaticFilesTest, NeverEscapesTheRoot) {
  const StaticFiles files(root_);
  for (const char* target : {"/../secret.txt", "/js/../../secret.txt", "/%2e%2e/secret.txt", "/js/%2E%2E/%2E%2E/secret.txt",
                             "/link", "/..%2fsecret.txt", "/js/..%5c..%5csecret.txt", "/%00index.html", "/nope.html"}) {
    const Response r = files.serve(request(http::verb::get, target));
    // A NUL byte is not text: refused before the file system is asked.
    EXPECT_EQ(r.result(), std::string(target).find("%00") != std::string::npos ? http::status::bad_request
                                                                                 : http::status::not_found)
        << target;
    EXPECT_EQ(r.body().find("TOP-SECRET-CONTENT"), std::string::npos) << target;
  }
}

}  // namespace
}  // namespace curio::server
