#include "tools/curio/map_words.h"

#include <chrono>

#include "tools/curio/data_paths.h"
#include "tools/curio/progress_bar.h"

namespace curio::cli {

void add_map_words_options(CLI::App& cmd, MapWordsOptions& o) {
  o.textons = default_texton_dictionary_path();
  o.orb = default_orb_dictionary_path();
  cmd.add_option("--textons", o.textons, "texton dictionary")->capture_default_str();
  cmd.add_option("--orb", o.orb, "ORB dictionary")->capture_default_str();
  cmd.add_flag("--no-orb", o.no_orb, "disable ORB words");
  cmd.add_flag("--no-textons", o.no_textons, "disable texton words");
  cmd.add_flag("--hue", o.config.hue, "add hue words");
  cmd.add_flag("--intensity", o.config.intensity, "add intensity words");
  cmd.add_option("--texton-stride", o.config.texton_stride, "texton pixel step (0: 1 up to 4 MP, else 2)")
      ->check(CLI::Range(0, 64))
      ->capture_default_str();
  cmd.add_option("--orb-density", o.config.orb_keypoints_per_megapixel, "ORB keypoints per megapixel")
      ->check(CLI::Range(1.0, 1e6))
      ->capture_default_str();
  cmd.add_option("--orb-dense-step", o.config.orb_dense_step,
                 "dense ORB words every N px in x and y, besides FAST keypoints (0: none)")
      ->check(CLI::Range(0, 256))
      ->capture_default_str();
  cmd.add_option("--orb-dense-scales", o.config.orb_dense_scales, "dense ORB scales (each halves the map)")
      ->check(CLI::Range(1, 4))
      ->capture_default_str();
}

MapWords load_map_words(const std::string& map_path, const MapWordsOptions& options, int cell_px, bool show_progress) {
  const auto t0 = std::chrono::steady_clock::now();
  features::WordExtractorConfig config = options.config;
  config.orb = !options.no_orb;
  config.textons = !options.no_textons;
  MapWords out;
  out.image = load_map_image(map_path);
  features::TextonDictionary textons;
  features::OrbDictionary orb;
  features::Dictionaries dicts;
  if (config.textons) dicts.textons = &(textons = features::load_texton_dictionary(options.textons));
  if (config.orb) dicts.orb = &(orb = features::load_orb_dictionary(options.orb));
  if (show_progress) {
    ProgressBar bar("extracting words", 100);
    out.extracted = features::extract_words(out.image.bgr, dicts, config,
                                            [&](double f) { bar.update(static_cast<long>(100 * f)); });
  } else {
    out.extracted = features::extract_words(out.image.bgr, dicts, config);
  }
  const CellGrid grid(out.image.bgr.cols, out.image.bgr.rows, cell_px);
  out.words = std::make_shared<CellWords>(grid, out.extracted.words, out.extracted.layout.size());
  out.extracted.words = {};
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

GroundTruth load_ground_truth(const std::string& labels_path, const CellWords& words,
                              std::optional<std::int32_t> ignore) {
  return ground_truth_from_labels(words, load_label_image(labels_path), ignore);
}

}  // namespace curio::cli
