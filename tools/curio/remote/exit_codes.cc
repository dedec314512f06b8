#include "tools/curio/remote/exit_codes.h"

#include "tools/remote/problem.h"
#include "tools/remote/transport_error.h"

namespace curio::cli::remote {

using curio::remote::ApiError;
using curio::remote::TransportError;

ExitCode exit_code_of_status(int status) { return status >= 400 && status < 500 ? ExitCode::kRefused : ExitCode::kServerError; }

ExitCode exit_code_of(const std::exception& error) {
  if (const auto* api = dynamic_cast<const ApiError*>(&error)) return exit_code_of_status(api->problem().status);
  if (const auto* transport = dynamic_cast<const TransportError*>(&error)) {
    switch (transport->kind()) {
      case TransportError::Kind::kUnreachable: return ExitCode::kUnreachable;
      case TransportError::Kind::kTimeout: return ExitCode::kTimeout;
      case TransportError::Kind::kBadAnswer: return ExitCode::kServerError;
    }
  }
  if (dynamic_cast<const DeadlinePassed*>(&error)) return ExitCode::kTimeout;
  if (dynamic_cast<const RunFailed*>(&error)) return ExitCode::kRunFailed;
  if (dynamic_cast<const UsageError*>(&error)) return ExitCode::kUsage;
  return ExitCode::kLocal;
}

std::string exit_codes_help() {
  return "Exit status:\n"
         "  0  done (for wait and watch: the run finished and its results are ready)\n"
         "  1  a local failure (a file could not be read or written)\n"
         "  2  usage: a flag or argument is wrong, or --server is not an http:// URL\n"
         "  3  the server cannot be reached (nothing listens there, or the connection was lost)\n"
         "  4  the server refused the request (HTTP 4xx: unknown id, missing or wrong token, invalid value);\n"
         "     the problem's title and detail are printed on one line\n"
         "  5  the server failed (HTTP 5xx: busy or out of space, see Retry-After; or an answer that is not the API's)\n"
         "  6  timed out: --timeout passed, or a request took longer than --request-timeout-s\n"
         "  7  the session or experiment failed or was cancelled, its results could not be made,\n"
         "     or a map's words could not be extracted\n";
}

}  // namespace curio::cli::remote
