#include "core/render/run_pictures.h"

#include <cstdio>
#include <map>
#include <sstream>
#include <opencv2/imgproc.hpp>

#include "core/model/frozen_labeler.h"
#include "core/render/palette.h"

namespace curio {
namespace {

cv::Scalar bgr(Rgb c) { return cv::Scalar(c.b, c.g, c.r); }

int colour_index(int topic, const std::vector<int>& colour_of_topic) {
  return aligned_colour_index(topic, colour_of_topic);
}

cv::Point centre(const CellGrid& g, CellId c) {
  const CellCoord at = g.coord(c);
  return {std::min(at.col * g.cell_px() + g.cell_px() / 2, g.width_px() - 1),
          std::min(at.row * g.cell_px() + g.cell_px() / 2, g.height_px() - 1)};
}

}  // namespace

cv::Mat render_path(const cv::Mat& map_bgr, const Exploration& run, const std::vector<int>& colour_of_topic) {
  const CellGrid& g = run.model().words().grid();
  cv::Mat out = map_bgr * 0.55;
  const int K = run.model().num_topics();
  for (CellId c = 0; c < g.num_cells(); ++c) {
    if (!run.model().is_added(c) || run.model().words().count(c) == 0) continue;
    const int k = majority_topic(topic_counts(run.model().labels_of(c), K));
    const CellCoord at = g.coord(c);
    const cv::Rect r(at.col * g.cell_px(), at.row * g.cell_px(), std::min(g.cell_px(), g.width_px() - at.col * g.cell_px()),
                     std::min(g.cell_px(), g.height_px() - at.row * g.cell_px()));
    cv::Mat roi = out(r);
    cv::addWeighted(roi, 0.4, cv::Mat(roi.size(), roi.type(), bgr(label_colour(colour_index(k, colour_of_topic)))), 0.6,
                    0, roi);
  }
  const auto& path = run.path();
  const int thickness = std::max(1, g.cell_px() / 6);
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double t = static_cast<double>(i) / std::max<std::size_t>(1, path.size() - 1);
    cv::line(out, centre(g, path[i - 1]), centre(g, path[i]), cv::Scalar(255 * (1 - t), 0, 255 * t), thickness,
             cv::LINE_AA);
  }
  if (!path.empty()) {
    cv::circle(out, centre(g, path.front()), thickness * 2, cv::Scalar(255, 0, 0), cv::FILLED, cv::LINE_AA);
    cv::circle(out, centre(g, run.current()), thickness * 3, cv::Scalar(0, 0, 255), cv::FILLED, cv::LINE_AA);
    cv::circle(out, centre(g, run.current()), thickness * 3, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  }
  return out;
}

cv::Mat render_ground_truth(const CellGrid& grid, const GroundTruth& truth) {
  std::vector<int> identity(truth.num_classes);
  std::vector<std::string> classes;
  for (int c = 0; c < truth.num_classes; ++c) {
    identity[c] = c;
    classes.push_back("class " + std::to_string(c) + " (value " + std::to_string(truth.class_values[c]) + ")");
  }
  return render_labelling(grid, truth.cell_class, identity, "ground truth", classes);
}

cv::Mat render_labelling(const CellGrid& grid, const std::vector<TopicLabel>& cell_labels,
                         const std::vector<int>& colour_of_topic, const std::string& title,
                         const std::vector<std::string>& legend) {
  cv::Mat map(grid.height_px(), grid.width_px(), CV_8UC3);
  for (int y = 0; y < grid.height_px(); ++y) {
    auto* row = map.ptr<cv::Vec3b>(y);
    for (int x = 0; x < grid.width_px(); ++x) {
      const TopicLabel z = cell_labels[grid.cell_of_pixel(x, y)];
      const Rgb c = label_colour(z == kNoLabel ? -1 : colour_index(z, colour_of_topic));
      row[x] = cv::Vec3b(c.b, c.g, c.r);
    }
  }
  const int line = 22, cols = std::max(1, map.cols / 180);
  const int legend_rows = static_cast<int>((legend.size() + cols - 1) / cols);
  cv::Mat out(map.rows + line * (legend_rows + 1) + 8, map.cols, CV_8UC3, cv::Scalar(255, 255, 255));
  cv::putText(out, title, {6, 16}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  map.copyTo(out(cv::Rect(0, line, map.cols, map.rows)));
  for (std::size_t i = 0; i < legend.size(); ++i) {
    const int x = static_cast<int>(i % cols) * 180 + 6, y = map.rows + line + 6 + static_cast<int>(i / cols) * line;
    cv::rectangle(out, cv::Rect(x, y, 14, 14), bgr(label_colour(colour_index(static_cast<int>(i), colour_of_topic))),
                  cv::FILLED);
    cv::putText(out, legend[i], {x + 20, y + 12}, cv::FONT_HERSHEY_SIMPLEX, 0.42, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  return out;
}

std::string path_csv(const Exploration& run) {
  std::ostringstream out;
  const CellGrid& g = run.model().words().grid();
  out << "step,col,row,revisit,words,next_col,next_row,refinement_tokens,refine_ms,plan_ms,path_word_perplexity,"
         "candidates\n";
  for (const StepRecord& r : run.records()) {
    const CellCoord at = g.coord(r.cell), next = g.coord(r.next);
    out << r.step << ',' << at.col << ',' << at.row << ',' << (r.revisit ? 1 : 0) << ',' << r.words << ','
        << next.col << ',' << next.row << ',' << r.refinement_tokens << ',' << r.refine_seconds * 1e3 << ','
        << r.plan_seconds * 1e3 << ',' << r.path_word_perplexity << ",\"";
    for (std::size_t i = 0; i < r.candidates.size(); ++i) {
      const CellCoord c = g.coord(r.candidates[i].cell);
      out << (i ? ";" : "") << c.col << ' ' << c.row << " w=" << r.candidates[i].weight
          << " ppl=" << r.candidates[i].perplexity;
    }
    out << "\"\n";
  }
  return out.str();
}

}  // namespace curio
