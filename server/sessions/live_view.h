// What viewers see of a run after each step. Computed by the worker that took
// the step, the only thread that may read the model then, and kept by the
// session so I/O threads answer hellos and hover queries without touching it:
// the online label of every visited cell (the majority topic of its words),
// each visited cell's topic counts, how well those labels agree with the
// ground truth over the visited cells, and topic colours aligned to the truth's
// classes (the same palette the result pictures use).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/explore/exploration.h"
#include "core/explore/run_evaluation.h"

namespace curio::server {

// The label grid frame's header: "CLG1", u32 session, u32 steps done, u16 cols, u16 rows.
constexpr std::size_t kLabelGridHeaderBytes = 16;

struct LiveView {
  // "CLG1", u32 session, u32 steps done, u16 cols, u16 rows, then cols·rows
  // u16 labels (row-major, little endian; 65535 = not visited).
  std::string label_grid;
  std::unordered_map<CellId, std::vector<std::uint32_t>> cell_topics;  // visited cells only
  std::optional<Agreement> online_vs_truth;  // cells, visited only; needs labels
  std::vector<std::string> topic_colours;    // K "#rrggbb"
};

LiveView make_live_view(std::int64_t session, const Exploration& run, const GroundTruth* truth);

}  // namespace curio::server
