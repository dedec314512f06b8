// The files of a run's results, the same for every front end: labelling.png
// (Z_p with its legend), truth.png (the ground truth in matching colours, when
// there is one), path.png (the path over the map with its online labels),
// path.csv (every step) and model.curio (the learned Φ). Each is written
// atomically; the summary (json/run_report_json.h) is written last, so its
// presence says the set is complete.
#pragma once

#include <filesystem>
#include <opencv2/core.hpp>

#include "core/report/run_report.h"

namespace curio {

inline constexpr const char* kRunFiles[] = {"summary.json", "path.csv", "labelling.png", "truth.png", "path.png",
                                            "model.curio"};

void write_run_files(const std::filesystem::path& dir, const RunReport& report, const Exploration& run,
                     const cv::Mat& map_bgr, const GroundTruth* truth);

// The two halves of write_run_files, for a caller that writes the first while
// the final model's labelling is still being computed:
// what the walk alone decides (path.csv, model.curio, truth.png) ...
void write_walk_files(const std::filesystem::path& dir, const Exploration& run, const GroundTruth* truth);
// ... and what needs the report's labelling and colours (labelling.png, path.png).
void write_labelling_pictures(const std::filesystem::path& dir, const RunReport& report, const Exploration& run,
                              const cv::Mat& map_bgr);

}  // namespace curio
