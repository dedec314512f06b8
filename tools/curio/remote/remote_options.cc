#include "tools/curio/remote/remote_options.h"

#include <cmath>
#include <cstdio>
#include <fstream>

#include "tools/curio/exit_status.h"
#include "tools/curio/remote/exit_codes.h"

namespace curio::cli::remote {

void add_remote_options(CLI::App& remote, RemoteOptions& o) {
  remote.add_option("--server", o.server, "the curio-server's URL, http://HOST[:PORT][/PREFIX]")
      ->envname("CURIO_SERVER")
      ->capture_default_str();
  remote.add_option("--token", o.token, "the server's access token (curio-server --token), sent as a Bearer token")
      ->envname("CURIO_TOKEN");
  remote.add_option("--token-file", o.token_file, "read the token from the first line of this file (keeps it out of ps)");
  remote.add_flag("--json", o.json, "print the server's JSON as it sent it (streams: one frame per line, its line breaks dropped)");
  remote.add_flag("-q,--quiet", o.quiet, "no progress bars and no notes on stderr");
  remote.add_option("--request-timeout-s", o.request_timeout_s, "longest wait for one request's answer, uploads included")
      ->check(CLI::Range(0.1, 86400.0))
      ->capture_default_str();
  remote.add_option("--max-answer-mib", o.max_answer_mib, "largest answer or stream frame held in memory")
      ->check(CLI::Range(1u, 4096u))
      ->capture_default_str();
}

curio::remote::RemoteApi connect(const RemoteOptions& o) {
  curio::remote::ServerUrl url;
  try {
    url = curio::remote::parse_server_url(o.server);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--server: ") + e.what());
  }
  std::string token = o.token;
  if (!o.token_file.empty()) {
    std::ifstream in(o.token_file);
    if (!in || !std::getline(in, token)) throw UsageError("--token-file: cannot read a line from " + o.token_file);
    while (!token.empty() && (token.back() == '\r' || token.back() == ' ')) token.pop_back();
  }
  curio::remote::ClientLimits limits;
  limits.request_timeout = std::chrono::milliseconds(std::llround(o.request_timeout_s * 1000));
  limits.max_answer_bytes = std::uint64_t{o.max_answer_mib} << 20;
  return curio::remote::RemoteApi(std::move(url), std::move(token), limits);
}

void run_remote(const std::function<void()>& command) {
  try {
    command();
  } catch (const std::exception& e) {
    std::fflush(stdout);
    std::fprintf(stderr, "curio remote: %s\n", e.what());
    throw ExitStatus{static_cast<int>(exit_code_of(e))};
  }
}

void note(const RemoteOptions& o, const std::string& line) {
  if (!o.quiet) std::fprintf(stderr, "%s\n", line.c_str());
}

}  // namespace curio::cli::remote
