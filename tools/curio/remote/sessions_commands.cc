// `curio remote sessions ...`: one exploration on a server map, created with
// the same run flags as `curio explore`, driven, followed and its results
// fetched.
#include <filesystem>

#include "core/explore/run_parameters.h"
#include "json/parameters_json.h"
#include "tools/curio/parameter_flags.h"
#include "tools/curio/remote/exit_codes.h"
#include "tools/curio/remote/follow.h"
#include "tools/curio/remote/json_fields.h"
#include "tools/curio/remote/record_text.h"
#include "tools/curio/remote/remote_commands.h"
#include "tools/curio/remote/remote_output.h"
#include "tools/curio/remote/result_tables.h"
#include "tools/curio/remote/run_commands.h"

namespace curio::cli::remote {
namespace {

using nlohmann::json;

// A session that ended badly fails the command (exit 7) once its record is printed.
void judge_session(const json& session) {
  const std::string name = "session " + std::to_string(integer_of(member(session, "id")));
  if (string_of(member(session, "state")) == "failed")
    throw RunFailed(name + " failed: " + string_of(member(session, "error")));
  if (member(session, "results_error").is_string())
    throw RunFailed(name + "'s results could not be made: " + string_of(member(session, "results_error")));
}

const RunKind kSession = {"session", "/api/sessions", watch_session, wait_for_session, session_line, session_text, judge_session};

struct Create {
  std::int64_t map_id = 0;
  bool no_start = false;
  FollowChoice follow;
  std::unique_ptr<ParameterFlags> flags;
};

void create(const RemoteOptions& o, const Create& c) {
  json body = curio::json::raw_json(c.flags->raw());
  body["map_id"] = c.map_id;
  if (c.no_start) body["autostart"] = false;
  const auto api = connect(o);
  finish_created(api, o, kSession, api.send("POST", kSession.collection, body), c.follow);
}

void results(const RemoteOptions& o, std::int64_t id, const std::string& out_dir, const std::string& zip) {
  const auto api = connect(o);
  const std::string path = kSession.path(id);
  if (!zip.empty()) {
    api.download(path + "/results.zip", zip);
    note(o, "wrote " + zip);
    return;
  }
  if (!out_dir.empty()) {
    const auto session = api.get(path);
    std::filesystem::create_directories(out_dir);
    std::vector<std::string> files = {"summary.json", "path.csv", "labelling.png", "path.png", "model.curio"};
    if (member(session.value, "has_truth") == true) files.push_back("truth.png");
    for (const auto& f : files) api.download(path + "/results/" + f, std::filesystem::path(out_dir) / f);
    note(o, "wrote " + std::to_string(files.size()) + " files into " + out_dir);
    return;
  }
  const auto summary = api.get(path + "/results/summary.json");
  print_record(o, summary, summary_text(summary.value));
}

struct Listing {
  std::optional<std::int64_t> map_id, limit;
  std::string state, planner;
  bool all = false;
  TableChoice table;
};

void list(const RemoteOptions& o, const Listing& l) {
  const TableFormat format = table_format(o, l.table);
  std::string query;
  const auto add = [&query](const std::string& name, const std::string& value) {
    query += (query.empty() ? "?" : "&") + name + "=" + curio::remote::query_escape(value);
  };
  if (l.map_id) add("map_id", std::to_string(*l.map_id));
  if (!l.state.empty()) add("state", l.state);
  if (!l.planner.empty()) add("planner", l.planner);
  if (l.limit) add("limit", std::to_string(*l.limit));
  const auto api = connect(o);
  auto answer = api.get("/api/sessions" + query);
  if (l.all) {
    // Every page, as one listing of the same shape.
    json sessions = member(answer.value, "sessions");
    for (std::string next = string_of(member(answer.value, "next")); !next.empty();) {
      const auto page = api.get(next);
      for (const auto& s : member(page.value, "sessions")) sessions.push_back(s);
      next = string_of(member(page.value, "next"));
    }
    answer.value = {{"sessions", sessions}, {"next_cursor", nullptr}, {"next", nullptr}};
    answer.text = answer.value.dump();
  } else if (!string_of(member(answer.value, "next")).empty()) {
    note(o, "(more sessions: --all lists every page)");
  }
  print_table(format, sessions_table(member(answer.value, "sessions")), answer);
}

}  // namespace

void register_sessions_commands(CLI::App& remote, Options o) {
  auto* sessions = remote.add_subcommand("sessions", "Exploration sessions: create, drive, follow, fetch results");
  sessions->require_subcommand(1);

  auto c = std::make_shared<Create>();
  auto* create_cmd = sessions->add_subcommand(
      "create", "Create a session on a ready map, with `curio explore`'s run flags; prints its id on stdout");
  create_cmd->add_option("--map", c->map_id, "the map's id")->required()->check(CLI::PositiveNumber);
  create_cmd->add_flag("--no-start", c->no_start, "leave it created; `sessions start` starts it");
  add_follow_flags(*create_cmd, c->follow);
  c->flags = std::make_unique<ParameterFlags>(*create_cmd, run_parameters());
  create_cmd->callback([o, c] { run_remote([&] { create(*o, *c); }); });

  add_action_commands(*sessions, o, kSession,
                      {{"start", "Start a created session"},
                       {"pause", "Pause a running session"},
                       {"resume", "Resume a paused or interrupted session"},
                       {"step", "Take one step (a created, paused or interrupted session)"},
                       {"stop", "Stop a session (one that took steps gets the results of its path so far)"}});
  add_delete_command(*sessions, o, kSession, "Stop and delete a session and its results");
  add_show_command(*sessions, o, kSession, "One session: state, progress, parameters");
  add_follow_commands(*sessions, o, kSession,
                      "Follow a session's stream with a progress bar until it has ended (--json: its frames, one per line)",
                      "Wait until a session has ended and its results are ready (failed: exit 7)");

  auto r_id = std::make_shared<std::int64_t>();
  auto out_dir = std::make_shared<std::string>();
  auto zip = std::make_shared<std::string>();
  auto* res = sessions->add_subcommand("results", "A finished session's results: MI/NMI (summary.json), or its files");
  add_id(*res, *r_id, "the session's id");
  auto* out_opt = res->add_option("--out", *out_dir, "download every result file into this folder");
  res->add_option("--zip", *zip, "download them as one ZIP archive to this file")->excludes(out_opt);
  res->callback([o, r_id, out_dir, zip] { run_remote([&] { results(*o, *r_id, *out_dir, *zip); }); });

  auto l = std::make_shared<Listing>();
  auto* list_cmd = sessions->add_subcommand("list", "Sessions in id order, filtered by map, state or planner");
  list_cmd->add_option("--map", l->map_id, "only this map's")->check(CLI::PositiveNumber);
  list_cmd->add_option("--state", l->state, "only those in this state (created, running, paused, finished, failed, interrupted)");
  list_cmd->add_option("--planner", l->planner, "only this planner's");
  list_cmd->add_option("--limit", l->limit, "at most this many per page (the server's default: 100)")->check(CLI::Range(1, 1000));
  list_cmd->add_flag("--all", l->all, "every page, not only the first");
  add_table_options(*list_cmd, l->table);
  list_cmd->callback([o, l] { run_remote([&] { list(*o, *l); }); });
}

}  // namespace curio::cli::remote
