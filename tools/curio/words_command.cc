// `curio words`: extract a map's visual words, report them, and optionally
// learn its terrain topics in batch and compare with a label image.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "core/eval/mutual_information.h"
#include "core/eval/topic_alignment.h"
#include "core/features/word_extractor.h"
#include "core/image/map_image.h"
#include "core/model/batch_learning.h"
#include "core/model/frozen_labeler.h"
#include "core/io/atomic_file.h"
#include "json/json_text.h"
#include "core/simd/kernel_choice.h"
#include "tools/curio/commands.h"
#include "tools/curio/explore_options.h"
#include "tools/curio/label_image.h"
#include "core/explore/run_parameters.h"
#include "tools/curio/map_words.h"
#include "tools/curio/parameter_flags.h"
#include "tools/curio/progress_bar.h"

namespace curio::cli {
namespace {

struct WordsOptions {
  std::string map, labels, out;
  MapWordsOptions words;
  int learn = 0;
  std::unique_ptr<ParameterFlags> flags;  // cell size, model, batch sweeps, seed
};

void run_words(const WordsOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const params::Values values = o.flags->resolve();
  const int cell_px = requested_cell_px(values);
  const std::uint64_t seed = static_cast<std::uint64_t>(values.integer("seed"));
  const MapWords loaded = load_map_words(o.map, o.words, cell_px);
  const MapImage& map = loaded.image;
  const features::ExtractedWords& extracted = loaded.extracted;
  const std::shared_ptr<const CellWords>& words = loaded.words;
  const CellGrid& grid = words->grid();
  make_output_dir(o.out);

  nlohmann::json summary;
  summary["map"] = {{"path", o.map}, {"width", map.bgr.cols}, {"height", map.bgr.rows},
                    {"format", to_string(map.format)}, {"channels", map.source_channels},
                    {"depth_bits", map.source_depth_bits}};
  summary["kernel"] = simd::active_kernel_name();
  summary["cell_px"] = cell_px;
  summary["cells"] = grid.num_cells();
  summary["words"] = words->num_words();
  summary["vocabulary"] = extracted.layout.size();
  const double megapixels = static_cast<double>(map.bgr.cols) * map.bgr.rows / 1e6;
  for (const auto& r : extracted.reports)
    summary["extractors"][r.name] = {{"words", r.words}, {"seconds", r.seconds},
                                     {"seconds_per_megapixel", r.seconds / megapixels}};
  for (const auto& b : extracted.layout.blocks) summary["layout"][b.name] = {{"first_id", b.begin}, {"size", b.size}};

  if (o.learn > 0) {
    TopicModelParams params = topic_model_params(values);
    params.num_topics = o.learn;
    TopicModel model(words, params, seed);
    BatchOptions batch;
    batch.max_sweeps = static_cast<int>(values.integer("batch_sweeps"));
    batch.tolerance = 0;
    {
      ProgressBar bar("learning", batch.max_sweeps);
      learn_batch(model, batch, [&](int done, int) {
        bar.update(done);
        return true;
      });
    }
    const auto cells = cell_majority_labels(*words, model.labels(), o.learn);
    std::vector<int> colours;
    if (!o.labels.empty()) {
      const GroundTruth truth = load_ground_truth(o.labels, *words, std::nullopt);
      const std::vector<std::uint16_t>& word_truth = truth.word_class;
      const auto agreement = compare_labellings(model.labels(), std::span<const std::uint16_t>(word_truth));
      summary["words_vs_labels"] = {{"mi_bits", agreement.mutual_information}, {"nmi", agreement.nmi}};
      colours = align_topics(model.labels(), o.learn, word_truth, std::max(1, truth.num_classes));
      std::printf("NMI of the learned word labels against %s: %.3f (MI %.3f bits)\n", o.labels.c_str(), agreement.nmi,
                  agreement.mutual_information);
    }
    write_cell_colour_png(o.out + "/learned.png", grid, cells, colours);
    summary["learned_topics"] = o.learn;
  }
  summary["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_file_atomically(o.out + "/words.json", json::json_text(summary, 2) + "\n");
  std::printf("%zu words in %zu cells (vocabulary %u); wrote %s/words.json\n", words->num_words(), grid.num_cells(),
              extracted.layout.size(), o.out.c_str());
}

}  // namespace

void register_words_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("words", "Extract a map's visual words; optionally learn its terrain topics");
  auto o = std::make_shared<WordsOptions>();
  cmd->add_option("--map", o->map, "map image (PNG, JPEG or TIFF)")->required()->check(CLI::ExistingFile);
  cmd->add_option("--labels", o->labels, "ground-truth label image of the same size")->check(CLI::ExistingFile);
  add_map_words_options(*cmd, o->words);
  cmd->add_option("--learn", o->learn, "learn this many topics in batch (0: skip)")->check(CLI::Range(0, 1024))->capture_default_str();
  o->flags = std::make_unique<ParameterFlags>(
      *cmd, run_parameters(), std::vector<std::string>{"cell_px", "alpha", "beta", "delta", "neighbourhood", "initialisation", "batch_sweeps", "seed"},
      std::vector<std::string>{}, std::map<std::string, std::string>{{"batch_sweeps", "--sweeps"}});
  cmd->add_option("--out", o->out, "output directory")->required();
  cmd->callback([o] { run_words(*o); });
}

}  // namespace curio::cli
