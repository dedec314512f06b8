// The resident memory of a process, as the kernel reports it
// (/proc/<pid>/status, VmRSS).
#pragma once

#include <sys/types.h>

#include <optional>

namespace curio::load {

// VmRSS in KiB, or nullopt if the process is gone or the line is missing.
std::optional<long> resident_kib(pid_t pid);

}  // namespace curio::load
