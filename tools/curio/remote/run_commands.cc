#include "tools/curio/remote/run_commands.h"

#include "tools/curio/remote/json_fields.h"
#include "tools/curio/remote/remote_output.h"

namespace curio::cli::remote {

void add_action_commands(CLI::App& group, Options o, const RunKind& kind,
                         const std::vector<std::pair<std::string, std::string>>& actions_and_help) {
  for (const auto& [action, help] : actions_and_help) {
    auto id = std::make_shared<std::int64_t>();
    auto* cmd = group.add_subcommand(action, help);
    add_id(*cmd, *id, "the " + kind.noun + "'s id");
    cmd->callback([o, id, kind, action = action] {
      run_remote([&] {
        const auto answer = connect(*o).send("POST", kind.path(*id) + "/" + action);
        print_record(*o, answer, kind.line(answer.value));
      });
    });
  }
}

void add_show_command(CLI::App& group, Options o, const RunKind& kind, const std::string& help) {
  auto id = std::make_shared<std::int64_t>();
  auto* cmd = group.add_subcommand("show", help);
  add_id(*cmd, *id, "the " + kind.noun + "'s id");
  cmd->callback([o, id, kind] {
    run_remote([&] {
      const auto answer = connect(*o).get(kind.path(*id));
      print_record(*o, answer, kind.text(answer.value));
    });
  });
}

void add_delete_command(CLI::App& group, Options o, const RunKind& kind, const std::string& help) {
  auto id = std::make_shared<std::int64_t>();
  auto* cmd = group.add_subcommand("delete", help);
  add_id(*cmd, *id, "the " + kind.noun + "'s id");
  cmd->callback([o, id, kind] {
    run_remote([&] {
      connect(*o).send("DELETE", kind.path(*id));
      if (!o->json) print_out("deleted " + kind.noun + " " + std::to_string(*id));
    });
  });
}

void add_follow_commands(CLI::App& group, Options o, const RunKind& kind, const std::string& watch_help,
                         const std::string& wait_help) {
  for (const bool watching : {true, false}) {
    auto id = std::make_shared<std::int64_t>();
    auto timeout = std::make_shared<std::optional<double>>();
    auto* cmd = group.add_subcommand(watching ? "watch" : "wait", watching ? watch_help : wait_help);
    add_id(*cmd, *id, "the " + kind.noun + "'s id");
    cmd->add_option("--timeout", *timeout, "give up after this many seconds (exit 6)")->check(CLI::PositiveNumber);
    cmd->callback([o, id, timeout, kind, watching] {
      run_remote([&] {
        const auto api = connect(*o);
        const Deadline deadline(*timeout);
        const auto answer = (watching ? kind.watch : kind.wait)(api, *id, deadline, *o);
        if (!(watching && o->json)) print_record(*o, answer, kind.line(answer.value));
        kind.judge(answer.value);
      });
    });
  }
}

void add_follow_flags(CLI::App& cmd, FollowChoice& f) {
  auto* wait = cmd.add_flag("--wait", f.wait, "then wait until it has ended and its results are ready");
  cmd.add_flag("--watch", f.watch, "then follow its stream with a progress bar until it has ended")->excludes(wait);
  cmd.add_option("--timeout", f.timeout_s, "with --wait or --watch: give up after this many seconds (exit 6)")
      ->check(CLI::PositiveNumber);
}

void finish_created(const curio::remote::RemoteApi& api, const RemoteOptions& o, const RunKind& kind,
                    curio::remote::JsonAnswer answer, const FollowChoice& follow) {
  const std::int64_t id = integer_of(member(answer.value, "id"));
  const Deadline deadline(follow.timeout_s);
  if (follow.watch) answer = kind.watch(api, id, deadline, o);
  if (follow.wait) answer = kind.wait(api, id, deadline, o);
  if (o.json) {
    if (!follow.watch) print_out(answer.text);
  } else {
    note(o, kind.line(answer.value));
    print_out(std::to_string(id));  // alone on stdout, for ID=$(curio remote ... create/run ...)
  }
  if (follow.watch || follow.wait) kind.judge(answer.value);
}

}  // namespace curio::cli::remote
