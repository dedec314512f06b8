// `curio remote`: curio-server's API from the shell, for people who do not
// write Python. The groups live beside this file; this one assembles them,
// shares their options and documents the exit statuses.
#include "tools/curio/commands.h"
#include "tools/curio/remote/exit_codes.h"
#include "tools/curio/remote/record_text.h"
#include "tools/curio/remote/remote_commands.h"
#include "tools/curio/remote/remote_output.h"

namespace curio::cli {

namespace remote {

void register_health_command(CLI::App& remote, Options o) {
  auto* health = remote.add_subcommand("health", "Is the server up: its version, the API's version, its kernel, its maps");
  health->callback([o] {
    run_remote([&] {
      const auto answer = connect(*o).get("/api/health");
      print_record(*o, answer, health_text(answer.value));
    });
  });
}

}  // namespace remote

void register_remote_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("remote", "Use a curio-server from the shell: maps, sessions, experiments");
  cmd->require_subcommand(1);
  cmd->fallthrough();  // the shared flags may follow the subcommands
  auto options = std::make_shared<remote::RemoteOptions>();
  remote::add_remote_options(*cmd, *options);
  cmd->footer("\n" + remote::exit_codes_help());  // what every subcommand's --help ends with (inherited)
  remote::register_health_command(*cmd, options);
  remote::register_maps_commands(*cmd, options);
  remote::register_sessions_commands(*cmd, options);
  remote::register_experiments_commands(*cmd, options);
  // `curio remote --help` itself tells the whole story.
  cmd->footer(
      "\nThe paper's experiment on your own map, in three commands:\n"
      "  id=$(curio remote maps upload map.png --labels labels.png --wait)\n"
      "  exp=$(curio remote experiments run --map \"$id\" --wait)\n"
      "  curio remote experiments table \"$exp\"            # --csv for a spreadsheet\n"
      "\nEach command's --help lists its flags; the shared ones above may come anywhere after `remote`.\n"
      "Commands that make something print its id alone on stdout (notes and progress go to stderr);\n"
      "--json prints the server's JSON as it sent it.\n\n" +
      remote::exit_codes_help());
}

}  // namespace curio::cli
