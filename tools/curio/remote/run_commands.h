// The subcommands sessions and experiments share - act on one, show it,
// delete it, watch it, wait for it, follow one just created - written once
// over a description of the kind of run.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <utility>
#include <vector>

#include "tools/curio/remote/follow.h"
#include "tools/curio/remote/remote_commands.h"

namespace curio::cli::remote {

struct RunKind {
  std::string noun;         // "session"
  std::string collection;   // "/api/sessions"
  curio::remote::JsonAnswer (*watch)(const curio::remote::RemoteApi&, std::int64_t, const Deadline&, const RemoteOptions&);
  curio::remote::JsonAnswer (*wait)(const curio::remote::RemoteApi&, std::int64_t, const Deadline&, const RemoteOptions&);
  std::string (*line)(const nlohmann::json&);  // the record in one line
  std::string (*text)(const nlohmann::json&);  // the record in detail
  // Throws RunFailed for a run that ended badly (failed, cancelled, no results).
  void (*judge)(const nlohmann::json&);

  std::string path(std::int64_t id) const { return collection + "/" + std::to_string(id); }
};

// One subcommand per action (POST .../{id}/{action}), printing the record it answers with.
void add_action_commands(CLI::App& group, Options options, const RunKind& kind,
                         const std::vector<std::pair<std::string, std::string>>& actions_and_help);
void add_show_command(CLI::App& group, Options options, const RunKind& kind, const std::string& help);
void add_delete_command(CLI::App& group, Options options, const RunKind& kind, const std::string& help);
// `watch` (the stream, --json: its frames) and `wait` (polling), both with --timeout; the run judged at the end.
void add_follow_commands(CLI::App& group, Options options, const RunKind& kind, const std::string& watch_help,
                         const std::string& wait_help);

// How a command that creates a run follows it: --wait, --watch, --timeout.
struct FollowChoice {
  bool wait = false, watch = false;
  std::optional<double> timeout_s;
};
void add_follow_flags(CLI::App& command, FollowChoice& choice);

// After a create: follows the new run as asked, prints its id alone on stdout
// (--json: its last record, or with --watch its frames), and judges it if followed.
void finish_created(const curio::remote::RemoteApi& api, const RemoteOptions& options, const RunKind& kind,
                    curio::remote::JsonAnswer created, const FollowChoice& follow);

}  // namespace curio::cli::remote
