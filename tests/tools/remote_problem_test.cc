// A server's refusal as `curio remote` prints it, and which exit status it is
// (tools/remote/problem, tools/curio/remote/exit_codes).
#include <gtest/gtest.h>

#include "tools/curio/remote/exit_codes.h"
#include "tools/remote/problem.h"
#include "tools/remote/transport_error.h"

namespace curio::remote {
namespace {

using cli::remote::ExitCode;
using cli::remote::exit_code_of;

HttpAnswer answer(int status, std::string body, std::string retry_after = "") {
  HttpAnswer a;
  a.status = status;
  a.content_type = "application/problem+json";
  a.body = std::move(body);
  a.retry_after = std::move(retry_after);
  return a;
}

TEST(ProblemTest, OneLineNamesTitleDetailFieldAndStatus) {
  const Problem p = problem_of(answer(
      422, R"({"type":"about:blank","title":"Invalid session parameters","status":422,"detail":"'steps' must be at least 1, got 0","field":"steps"})"));
  EXPECT_EQ(p.status, 422);
  EXPECT_EQ(p.field, "steps");
  EXPECT_EQ(problem_line(p), "Invalid session parameters: 'steps' must be at least 1, got 0 (field steps; HTTP 422)");

  const Problem missing = problem_of(answer(404, R"({"title":"Unknown session","status":404,"detail":"no session with id 9"})"));
  EXPECT_EQ(problem_line(missing), "Unknown session: no session with id 9 (HTTP 404)");

  const Problem busy = problem_of(answer(503, R"({"title":"Busy","status":503,"detail":"8 sessions are running"})", "10"));
  EXPECT_EQ(problem_line(busy), "Busy: 8 sessions are running (HTTP 503; retry after 10 s)");
}

TEST(ProblemTest, AnAnswerThatIsNotAProblemStillSaysWhatCameBack) {
  const Problem proxy = problem_of(answer(502, "<html>\n<body>upstream down</body></html>"));
  EXPECT_EQ(problem_line(proxy), "Bad Gateway: <html> (HTTP 502)");
  const Problem empty = problem_of(answer(401, ""));
  EXPECT_EQ(problem_line(empty), "Unauthorized (HTTP 401)");
  const Problem long_line = problem_of(answer(500, std::string(500, 'x')));
  EXPECT_EQ(long_line.detail.size(), 203u);  // 200 characters and "..."
  const Problem control = problem_of(answer(400, "a\tb\x01" "c"));
  EXPECT_EQ(control.detail, "a b c");
}

TEST(ExitCodeTest, EachOutcomeHasItsOwnStatus) {
  EXPECT_EQ(exit_code_of(ApiError(problem_of(answer(404, "{}")))), ExitCode::kRefused);
  EXPECT_EQ(exit_code_of(ApiError(problem_of(answer(401, "{}")))), ExitCode::kRefused);
  EXPECT_EQ(exit_code_of(ApiError(problem_of(answer(422, "{}")))), ExitCode::kRefused);
  EXPECT_EQ(exit_code_of(ApiError(problem_of(answer(500, "{}")))), ExitCode::kServerError);
  EXPECT_EQ(exit_code_of(ApiError(problem_of(answer(503, "{}")))), ExitCode::kServerError);
  EXPECT_EQ(exit_code_of(TransportError(TransportError::Kind::kUnreachable, "")), ExitCode::kUnreachable);
  EXPECT_EQ(exit_code_of(TransportError(TransportError::Kind::kTimeout, "")), ExitCode::kTimeout);
  EXPECT_EQ(exit_code_of(TransportError(TransportError::Kind::kBadAnswer, "")), ExitCode::kServerError);
  EXPECT_EQ(exit_code_of(cli::remote::DeadlinePassed("")), ExitCode::kTimeout);
  EXPECT_EQ(exit_code_of(cli::remote::RunFailed("")), ExitCode::kRunFailed);
  EXPECT_EQ(exit_code_of(cli::remote::UsageError("")), ExitCode::kUsage);
  EXPECT_EQ(exit_code_of(std::runtime_error("disk full")), ExitCode::kLocal);
}

TEST(ExitCodeTest, TheHelpListsEveryStatusOnce) {
  const std::string help = cli::remote::exit_codes_help();
  for (int code = 0; code <= 7; ++code)
    EXPECT_NE(help.find("\n  " + std::to_string(code) + "  "), std::string::npos) << code;
  EXPECT_EQ(help.find("\n  8  "), std::string::npos);
}

}  // namespace
}  // namespace curio::remote
