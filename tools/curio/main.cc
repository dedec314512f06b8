// `curio`: the command line for generating worlds, learning terrain models,
// exploring maps and running sweeps here, or on a curio-server (`curio remote`).
#include <cstdio>
#include <exception>

#include "core/util/allocator_tuning.h"
#include "tools/curio/commands.h"
#include "tools/curio/exit_status.h"
#include "tools/curio/kernel_option.h"
#include "tools/curio/remote/exit_codes.h"

int main(int argc, char** argv) {
  curio::keep_large_allocations_in_heap();
  CLI::App app{"Curio: curiosity-driven exploration and terrain topic models"};
  app.require_subcommand(1);
  curio::cli::add_kernel_option(app);
  curio::cli::register_world_command(app);
  curio::cli::register_demo_command(app);
  curio::cli::register_vocab_command(app);
  curio::cli::register_mosaic_command(app);
  curio::cli::register_words_command(app);
  curio::cli::register_explore_command(app);
  curio::cli::register_sweep_command(app);
  curio::cli::register_probe_command(app);
  curio::cli::register_remote_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    // `curio remote` promises one status for every usage error (curio remote --help).
    return code != 0 && app.get_subcommand("remote")->parsed() ? static_cast<int>(curio::cli::remote::ExitCode::kUsage) : code;
  } catch (const curio::cli::ExitStatus& e) {
    return e.code;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "curio: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
