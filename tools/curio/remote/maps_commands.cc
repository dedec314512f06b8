// `curio remote maps upload|list|show|delete`: a map on the server, from an
// image file (and its ground-truth labels) to words ready for sessions.
#include <cstdio>
#include <filesystem>

#include "tools/curio/remote/exit_codes.h"
#include "tools/curio/remote/follow.h"
#include "tools/curio/remote/json_fields.h"
#include "tools/curio/remote/record_text.h"
#include "tools/curio/remote/remote_commands.h"
#include "tools/curio/remote/remote_output.h"

namespace curio::cli::remote {
namespace {

using curio::remote::query_escape;

struct Upload {
  std::string file, name, labels;
  bool wait = false;
  std::optional<double> timeout_s;
};

void upload(const RemoteOptions& o, const Upload& u) {
  const auto api = connect(o);
  const std::string name = u.name.empty() ? std::filesystem::path(u.file).filename().string() : u.name;
  auto answer = api.upload("POST", "/api/maps?name=" + query_escape(name), u.file);
  const std::int64_t id = integer_of(member(answer.value, "id"));
  note(o, "uploaded " + u.file + " as map " + std::to_string(id));
  if (!u.labels.empty()) {
    answer = api.upload("PUT", "/api/maps/" + std::to_string(id) + "/labels", u.labels);
    note(o, "uploaded " + u.labels + " as its labels");
  }
  if (u.wait) answer = wait_for_map(api, id, Deadline(u.timeout_s), o);
  if (o.json) {
    print_out(answer.text);
  } else {
    note(o, map_line(answer.value));
    print_out(std::to_string(id));  // alone on stdout, for ID=$(curio remote maps upload ...)
  }
  if (string_of(member(answer.value, "status")) == "failed")
    throw RunFailed("map " + std::to_string(id) + "'s words could not be extracted: " +
                    string_of(member(answer.value, "error")));
}

}  // namespace

void register_maps_commands(CLI::App& remote, Options o) {
  auto* maps = remote.add_subcommand("maps", "Maps on the server: upload an image (and its labels), list, show, delete");
  maps->require_subcommand(1);

  auto u = std::make_shared<Upload>();
  auto* up = maps->add_subcommand("upload", "Upload a map image (PNG, JPEG, TIFF); prints its id on stdout");
  up->add_option("file", u->file, "the map image")->required()->check(CLI::ExistingFile);
  up->add_option("--name", u->name, "the map's name on the server (default: the file's name)");
  up->add_option("--labels", u->labels, "its ground-truth label image (same size; each grey or RGB value a class)")
      ->check(CLI::ExistingFile);
  up->add_flag("--wait", u->wait, "wait until its words are extracted (exit 7 if that fails)");
  up->add_option("--timeout", u->timeout_s, "with --wait: give up after this many seconds (exit 6)")->check(CLI::PositiveNumber);
  up->callback([o, u] { run_remote([&] { upload(*o, *u); }); });

  auto listing = std::make_shared<TableChoice>();
  auto* list = maps->add_subcommand("list", "Every map the server holds");
  add_table_options(*list, *listing);
  list->callback([o, listing] {
    run_remote([&] {
      const TableFormat format = table_format(*o, *listing);
      const auto answer = connect(*o).get("/api/maps");
      print_table(format, maps_table(member(answer.value, "maps")), answer);
    });
  });

  auto id = std::make_shared<std::int64_t>();
  auto* show = maps->add_subcommand("show", "One map: size, status, words, labels");
  add_id(*show, *id, "the map's id");
  show->callback([o, id] {
    run_remote([&] {
      const auto answer = connect(*o).get("/api/maps/" + std::to_string(*id));
      print_record(*o, answer, map_text(answer.value));
    });
  });

  auto del_id = std::make_shared<std::int64_t>();
  auto with_sessions = std::make_shared<bool>(false);
  auto* del = maps->add_subcommand("delete", "Delete a map and its files (a map with sessions needs --with-sessions)");
  add_id(*del, *del_id, "the map's id");
  del->add_flag("--with-sessions", *with_sessions, "delete its sessions too (fetch their results first)");
  del->callback([o, del_id, with_sessions] {
    run_remote([&] {
      connect(*o).send("DELETE", "/api/maps/" + std::to_string(*del_id) + (*with_sessions ? "?with_sessions=true" : ""));
      if (!o->json) print_out("deleted map " + std::to_string(*del_id));
    });
  });
}

}  // namespace curio::cli::remote
