// Wall-clock times as Curio writes them everywhere (summaries, the store, the
// API): UTC, to the second, ISO 8601.
#pragma once

#include <string>

namespace curio {

// "2026-12-16T02:30:00Z".
std::string utc_now();

}  // namespace curio
