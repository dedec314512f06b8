// `curio vocab textons|orb`: train a visual vocabulary on a set of images.
#include <cstdio>

#include "core/features/vocabulary_training.h"
#include "core/image/map_image.h"
#include "tools/curio/commands.h"
#include "tools/curio/progress_bar.h"

namespace curio::cli {
namespace {

std::vector<cv::Mat> load_images(const std::vector<std::string>& paths) {
  std::vector<cv::Mat> images;
  for (const auto& p : paths) images.push_back(load_map_image(p).bgr);
  return images;
}

std::string provenance(const std::vector<std::string>& paths, const std::string& how) {
  std::string s = how + " on";
  // Appended in place: GCC 12 at -O3 misreads `" " + std::string&&` (a false -Wrestrict, its bug 105329).
  for (const auto& p : paths) s.append(" ").append(p, p.find_last_of('/') + 1);
  return s;
}

}  // namespace

void register_vocab_command(CLI::App& app) {
  auto* vocab = app.add_subcommand("vocab", "Train visual vocabularies (texton k-means, ORB k-majority)");
  vocab->require_subcommand(1);

  auto* textons = vocab->add_subcommand("textons", "Train texton centres with k-means on Lab filter-bank responses");
  auto t = std::make_shared<features::TextonTraining>();
  auto t_images = std::make_shared<std::vector<std::string>>();
  auto t_out = std::make_shared<std::string>();
  textons->add_option("--images", *t_images, "training images (PNG/JPEG/TIFF)")->required()->check(CLI::ExistingFile);
  textons->add_option("--centres", t->centres, "number of centres")->check(CLI::Range(2, 65535))->capture_default_str();
  textons->add_option("--iterations", t->iterations, "k-means iterations")->check(CLI::Range(1, 1000))->capture_default_str();
  textons->add_option("--samples", t->max_samples, "responses sampled for training")->check(CLI::Range(1000, 10000000))->capture_default_str();
  textons->add_option("--stride", t->stride, "pixel step when sampling")->check(CLI::Range(1, 64))->capture_default_str();
  textons->add_option("--seed", t->seed, "random seed")->capture_default_str();
  textons->add_option("--out", *t_out, "output dictionary file")->required();
  textons->callback([t, t_images, t_out] {
    ProgressBar bar("training textons", 100);
    auto dict = features::train_texton_dictionary(load_images(*t_images), *t, [&](const char*, double f) {
      bar.update(static_cast<long>(100 * f));
    });
    bar.finish();
    dict.provenance = provenance(*t_images, "k-means seed " + std::to_string(t->seed) + " stride " +
                                                std::to_string(t->stride) + " samples " + std::to_string(t->max_samples));
    features::save_texton_dictionary(*t_out, dict);
    std::printf("wrote %s (%d texton centres)\n", t_out->c_str(), dict.size());
  });

  auto* orb = vocab->add_subcommand("orb", "Train binary ORB centres with k-majority (Hamming k-means)");
  auto o = std::make_shared<features::OrbTraining>();
  auto o_images = std::make_shared<std::vector<std::string>>();
  auto o_out = std::make_shared<std::string>();
  orb->add_option("--images", *o_images, "training images (PNG/JPEG/TIFF)")->required()->check(CLI::ExistingFile);
  orb->add_option("--centres", o->centres, "number of centres")->check(CLI::Range(2, 65535))->capture_default_str();
  orb->add_option("--iterations", o->iterations, "k-majority iterations")->check(CLI::Range(1, 1000))->capture_default_str();
  orb->add_option("--samples", o->max_samples, "descriptors sampled for training")->check(CLI::Range(1000, 10000000))->capture_default_str();
  orb->add_option("--keypoints", o->keypoints_per_image, "ORB keypoints per image")->check(CLI::Range(100, 1000000))->capture_default_str();
  orb->add_option("--seed", o->seed, "random seed")->capture_default_str();
  orb->add_option("--out", *o_out, "output dictionary file")->required();
  orb->callback([o, o_images, o_out] {
    ProgressBar bar("training ORB words", 100);
    auto dict = features::train_orb_dictionary(load_images(*o_images), *o, [&](const char*, double f) {
      bar.update(static_cast<long>(100 * f));
    });
    bar.finish();
    dict.provenance = provenance(*o_images, "k-majority seed " + std::to_string(o->seed) + " keypoints " +
                                                std::to_string(o->keypoints_per_image));
    features::save_orb_dictionary(*o_out, dict);
    std::printf("wrote %s (%d ORB centres)\n", o_out->c_str(), dict.size());
  });
}

}  // namespace curio::cli
