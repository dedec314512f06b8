// The bounds every request of this client keeps, so a stuck or hostile server
// costs a script a known wait and a known amount of memory, never more.
#pragma once

#include <chrono>
#include <cstdint>

namespace curio::remote {

struct ClientLimits {
  // Connecting, sending a request and reading its whole answer (an upload's too).
  std::chrono::milliseconds request_timeout{60'000};
  // The largest answer held in memory (JSON, CSV) and the largest stream frame.
  std::uint64_t max_answer_bytes = 64ull << 20;
  // The largest file a download writes (results, plots, model files, archives).
  std::uint64_t max_download_bytes = 4ull << 30;
  // A stream that says nothing for this long (not even a pong) is dead.
  std::chrono::seconds stream_idle_timeout{60};
};

}  // namespace curio::remote
