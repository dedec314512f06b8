#include "core/report/run_files.h"

#include <cstdio>
#include <opencv2/imgcodecs.hpp>

#include "core/io/atomic_file.h"
#include "core/model/model_file.h"
#include "core/render/run_pictures.h"

namespace curio {
namespace {

void write_png(const std::filesystem::path& path, const cv::Mat& image) {
  std::vector<unsigned char> bytes;
  if (!cv::imencode(".png", image, bytes)) throw std::runtime_error("cannot encode " + path.string());
  write_file_atomically(path, std::string(bytes.begin(), bytes.end()));
}

}  // namespace

void write_walk_files(const std::filesystem::path& dir, const Exploration& run, const GroundTruth* truth) {
  std::filesystem::create_directories(dir);
  if (truth) write_png(dir / "truth.png", render_ground_truth(run.model().words().grid(), *truth));
  write_file_atomically(dir / "path.csv", path_csv(run));
  save_model_file((dir / "model.curio").string(), run.model().topic_word_model());
}

void write_labelling_pictures(const std::filesystem::path& dir, const RunReport& report, const Exploration& run,
                              const cv::Mat& map_bgr) {
  std::filesystem::create_directories(dir);
  const CellGrid& grid = run.model().words().grid();
  char title[200];
  const auto& mi = report.agreement.truth_words;
  std::snprintf(title, sizeof title, "Z_p after %zu steps of %s%s", run.records().size(),
                report.parameters.text("planner").c_str(),
                mi ? (", MI " + std::to_string(mi->mi_bits).substr(0, 5) + " bits").c_str() : "");
  write_png(dir / "labelling.png",
            render_labelling(grid, report.labelling.cell_labels, report.colour_of_topic, title, report.legend));
  write_png(dir / "path.png", render_path(map_bgr, run, report.colour_of_topic));
}

void write_run_files(const std::filesystem::path& dir, const RunReport& report, const Exploration& run,
                     const cv::Mat& map_bgr, const GroundTruth* truth) {
  write_walk_files(dir, run, truth);
  write_labelling_pictures(dir, report, run, map_bgr);
}

}  // namespace curio
