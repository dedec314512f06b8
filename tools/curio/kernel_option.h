// The global --kernel flag: which instruction set every numerical kernel of
// this run uses (core/simd/kernel_choice.h). Results are identical whichever
// runs; the flag exists to pin, test and benchmark them.
#pragma once

#include <CLI/CLI.hpp>

namespace curio::cli {

// Adds --kernel to the app (accepted before or after the subcommand) and, once
// the command line is parsed and before any subcommand runs, makes it — or
// CURIO_KERNEL, or the fastest the CPU supports — the process's kernel. An
// unknown or unsupported choice stops the program with the valid ones.
void add_kernel_option(CLI::App& app);

}  // namespace curio::cli
