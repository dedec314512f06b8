#include "server/sessions/live_view.h"

#include <algorithm>

#include "core/eval/mutual_information.h"
#include "core/eval/topic_alignment.h"
#include "core/model/frozen_labeler.h"
#include "core/render/palette.h"

namespace curio::server {
namespace {

void put16(std::string& out, std::uint32_t v) {
  out.push_back(static_cast<char>(v & 0xFF));
  out.push_back(static_cast<char>(v >> 8));
}
void put32(std::string& out, std::uint32_t v) {
  put16(out, v & 0xFFFF);
  put16(out, v >> 16);
}

}  // namespace

LiveView make_live_view(std::int64_t session, const Exploration& run, const GroundTruth* truth) {
  LiveView view;
  const TopicModel& model = run.model();
  const CellGrid& g = model.words().grid();
  const int K = model.num_topics();
  std::vector<std::uint16_t> online(g.num_cells(), 0xFFFF);
  for (CellId c = 0; c < g.num_cells(); ++c) {
    if (!model.is_added(c) || model.words().count(c) == 0) continue;
    // The model's own n_c^k: the labels' counts without reading every label.
    std::vector<std::uint32_t> counts(K);
    for (int k = 0; k < K; ++k) counts[k] = static_cast<std::uint32_t>(model.cell_topic_count(c, k));
    online[c] = majority_topic(counts);
    view.cell_topics.emplace(c, std::move(counts));
  }

  std::string& out = view.label_grid;
  out.reserve(kLabelGridHeaderBytes + 2 * online.size());
  out = "CLG1";
  put32(out, static_cast<std::uint32_t>(session));
  put32(out, static_cast<std::uint32_t>(run.records().size()));
  put16(out, static_cast<std::uint32_t>(g.cols()));
  put16(out, static_cast<std::uint32_t>(g.rows()));
  for (std::uint16_t label : online) put16(out, label);

  std::vector<int> colour_of_topic;
  if (truth && truth->num_classes > 0 && truth->cell_class.size() == online.size()) {
    const LabelAgreement a = compare_labellings(std::span<const std::uint16_t>(online),
                                                std::span<const std::uint16_t>(truth->cell_class));
    if (a.items > 0) view.online_vs_truth = Agreement{a.mutual_information, a.nmi};
    // The matching is cubic in max(K, classes): every step can afford it for
    // terrain-sized label sets, not for a label image with thousands of values.
    constexpr int kMaxAlignedLabels = 256;
    if (std::max(K, truth->num_classes) <= kMaxAlignedLabels)
      colour_of_topic = align_topics(online, K, truth->cell_class, truth->num_classes);
  }
  for (int k = 0; k < K; ++k) view.topic_colours.push_back(hex(label_colour(aligned_colour_index(k, colour_of_topic))));
  return view;
}

}  // namespace curio::server
