// A refusal from the server (any answer of status 400 or more) as a person or
// a script reads it: curio-server's application/problem+json fields, or what
// can be told of an answer that is not one (a proxy's error page), and the one
// line `curio remote` prints for it.
#pragma once

#include <stdexcept>
#include <string>

#include "tools/remote/http_client.h"

namespace curio::remote {

struct Problem {
  int status = 0;
  std::string title;   // "Unknown session"
  std::string detail;  // what was wrong and how to fix it
  std::string field;   // the request field or query parameter at fault, if one is
  std::string retry_after;
};

// The problem an answer of status >= 400 carries. A body that is not
// problem+json gives the status's reason as the title and the body's first
// line (shortened) as the detail.
Problem problem_of(const HttpAnswer& answer);

// "Unknown session: no session with id 9: GET /api/sessions lists them (HTTP 404)";
// with a field: "... (field steps; HTTP 422)"; with Retry-After: "... (HTTP 503; retry after 10 s)".
std::string problem_line(const Problem& problem);

class ApiError : public std::runtime_error {
 public:
  explicit ApiError(Problem problem) : std::runtime_error(problem_line(problem)), problem_(std::move(problem)) {}
  const Problem& problem() const { return problem_; }

 private:
  Problem problem_;
};

}  // namespace curio::remote
