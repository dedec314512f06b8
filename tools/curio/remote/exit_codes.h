// The exit statuses of `curio remote`, the contract a script tests: one per
// kind of outcome, listed in `curio remote --help`, and the one place that
// decides which outcome an error is.
#pragma once

#include <exception>
#include <stdexcept>
#include <string>

namespace curio::cli::remote {

enum class ExitCode : int {
  kOk = 0,
  kLocal = 1,          // anything else: a local file could not be read or written
  kUsage = 2,          // the command line is wrong (a flag, a missing argument, a bad --server URL)
  kUnreachable = 3,    // no connection to the server (or it was lost)
  kRefused = 4,        // the server refused the request: a 4xx problem (unknown id, bad token, invalid field)
  kServerError = 5,    // the server failed: a 5xx problem (busy, full), or an answer that is not the API's
  kTimeout = 6,        // --timeout passed (wait, watch), or a request took longer than --request-timeout-s
  kRunFailed = 7,      // the session or experiment ended failed or cancelled, or its results could not be made
};

// The code of an HTTP status >= 400: kRefused for 4xx, kServerError otherwise.
ExitCode exit_code_of_status(int status);

// The code for an exception thrown by a `curio remote` command: ApiError by
// its status, TransportError by its kind, RunFailed and UsageError as such,
// anything else kLocal.
ExitCode exit_code_of(const std::exception& error);

// The table of codes for `curio remote --help`.
std::string exit_codes_help();

// A session or experiment that did not end well: the command did its job, the run did not.
class RunFailed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A deadline of the command's own (--timeout) passed.
class DeadlinePassed : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A command line that parses but cannot be used ("--json" with "--format csv").
class UsageError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

}  // namespace curio::cli::remote
