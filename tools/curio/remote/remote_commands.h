// The groups of `curio remote`, each registering its subcommands on the
// `remote` command and sharing its options (remote_options.h).
#pragma once

#include <CLI/CLI.hpp>
#include <memory>

#include "tools/curio/remote/remote_options.h"

namespace curio::cli::remote {

using Options = std::shared_ptr<const RemoteOptions>;

void register_health_command(CLI::App& remote, Options options);
void register_maps_commands(CLI::App& remote, Options options);
void register_sessions_commands(CLI::App& remote, Options options);
void register_experiments_commands(CLI::App& remote, Options options);

}  // namespace curio::cli::remote
