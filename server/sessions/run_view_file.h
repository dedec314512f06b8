// An ended session's RunView on disk ("view.curio" in its results folder, in
// core/io/checked_file's container: a readable header, a little-endian payload,
// a checksum). A restart reads it instead of replaying the run step by step,
// which cost about as long as the run itself. Written atomically once the
// results are; anything wrong with it (missing, corrupt, of another session,
// grid or length) is DataFileError, and the caller replays as before.
#pragma once

#include <filesystem>

#include "server/sessions/run_view.h"

namespace curio::server {

// Where an ended session's view is kept, in its results folder (not a result: never served).
std::filesystem::path run_view_file(const std::filesystem::path& results_dir);

void save_run_view(const std::filesystem::path& file, std::int64_t session, const CellGrid& grid, const RunView& view);
// The view of `session` after `steps` steps on `grid`, or DataFileError naming the file and what is wrong.
RunView load_run_view(const std::filesystem::path& file, std::int64_t session, const CellGrid& grid, std::size_t steps);

}  // namespace curio::server
