// The `curio` subcommands. Each registers its flags on the app and runs when chosen.
#pragma once

#include <CLI/CLI.hpp>

#include "core/world/generative_world.h"

namespace curio::cli {

void register_world_command(CLI::App& app);
void register_demo_command(CLI::App& app);
void register_vocab_command(CLI::App& app);
void register_mosaic_command(CLI::App& app);
void register_words_command(CLI::App& app);
void register_explore_command(CLI::App& app);
void register_sweep_command(CLI::App& app);
void register_probe_command(CLI::App& app);
// `curio remote`: a client of curio-server (tools/curio/remote/, on tools/remote/).
void register_remote_command(CLI::App& app);

// Flags describing a generated world, shared by the commands that make one.
void add_world_options(CLI::App& command, WorldParams& params, std::uint64_t& seed);

// Creates the directory (and parents); throws std::runtime_error with the reason.
void make_output_dir(const std::string& dir);

}  // namespace curio::cli
