// `curio demo`: the headless main job until the server lands — generate a
// world, learn its topics in batch, and write the learned terrain map next to
// the truth, with the model file and a summary of how well it did.
#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/eval/mutual_information.h"
#include "core/eval/topic_alignment.h"
#include "core/model/batch_learning.h"
#include "core/model/frozen_labeler.h"
#include "core/model/model_file.h"
#include "core/model/perplexity.h"
#include "core/explore/run_parameters.h"
#include "core/io/atomic_file.h"
#include "json/json_text.h"
#include "core/simd/kernel_choice.h"
#include "tools/curio/commands.h"
#include "tools/curio/parameter_flags.h"
#include "tools/curio/label_image.h"
#include "tools/curio/progress_bar.h"

namespace curio::cli {
namespace {

struct DemoOptions {
  WorldParams world;
  std::uint64_t seed = 1;
  std::unique_ptr<ParameterFlags> flags;  // the model and its batch sweeps
  double tolerance = 0.001;
  std::string out;
};

void run_demo(const DemoOptions& o) {
  const params::Values values = o.flags->resolve();
  TopicModelParams model_params = topic_model_params(values);
  if (!o.flags->given("K")) model_params.num_topics = o.world.num_topics;  // as many topics as the world has
  const int sweeps = static_cast<int>(values.integer("batch_sweeps"));
  make_output_dir(o.out);
  const auto t0 = std::chrono::steady_clock::now();
  const World world = sample_world(o.world, o.seed);
  std::fprintf(stderr, "world: %dx%d cells, %zu words, %d topics\n", o.world.cols, o.world.rows,
               world.words->num_words(), o.world.num_topics);

  TopicModel model(world.words, model_params, o.seed + 1);
  BatchOptions batch;
  batch.max_sweeps = sweeps;
  batch.tolerance = o.tolerance;
  BatchReport report;
  {
    ProgressBar bar("learning", sweeps);
    report = learn_batch(model, batch, [&](int done, int) {
      bar.update(done);
      return true;
    });
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const auto cell_labels = cell_majority_labels(*world.words, model.labels(), model_params.num_topics);
  const auto words_vs_truth =
      compare_labellings(model.labels(), std::span<const TopicLabel>(world.word_topic));
  const auto cells_vs_truth =
      compare_labellings(std::span<const TopicLabel>(cell_labels), std::span<const TopicLabel>(world.cell_topic));
  const auto colours =
      align_topics(cell_labels, model_params.num_topics, world.cell_topic, o.world.num_topics);

  write_cell_colour_png(o.out + "/truth.png", world.grid, world.cell_topic);
  write_cell_colour_png(o.out + "/learned.png", world.grid, cell_labels, colours);
  write_cell_label_png(o.out + "/learned_labels.png", world.grid, cell_labels);
  save_model_file(o.out + "/model.curio", model.topic_word_model());

  nlohmann::json summary = {
      {"world", {{"cols", o.world.cols}, {"rows", o.world.rows}, {"topics", o.world.num_topics},
                 {"alpha", o.world.alpha}, {"delta", o.world.delta}, {"beta", o.world.beta},
                 {"vocab", o.world.vocab_size}, {"words_per_cell", o.world.words_per_cell}}},
      {"model", {{"K", model_params.num_topics}, {"alpha", model_params.alpha}, {"beta", model_params.beta},
                 {"delta", model_params.delta}}},
      {"seed", o.seed},
      {"kernel", simd::active_kernel_name()},
      {"sweeps", report.sweeps},
      {"converged", report.converged},
      {"token_updates", model.token_updates()},
      {"seconds", seconds},
      {"word_perplexity", model_word_perplexity(model)},
      {"generating_word_perplexity", world.generating_word_perplexity()},
      {"oracle_word_perplexity", world.oracle_word_perplexity(model_params.alpha, model_params.delta, model_params.shape)},
      {"words_vs_truth", {{"mi_bits", words_vs_truth.mutual_information}, {"nmi", words_vs_truth.nmi}}},
      {"cells_vs_truth", {{"mi_bits", cells_vs_truth.mutual_information}, {"nmi", cells_vs_truth.nmi}}},
  };
  write_file_atomically(o.out + "/summary.json", json::json_text(summary, 2) + "\n");
  std::printf("learned %d topics in %d sweeps (%.2fs): NMI vs truth %.3f (words), %.3f (cells)\n",
              model_params.num_topics, report.sweeps, seconds, words_vs_truth.nmi, cells_vs_truth.nmi);
  std::printf("wrote %s/{truth.png, learned.png, learned_labels.png, model.curio, summary.json}\n", o.out.c_str());
}

}  // namespace

void register_demo_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("demo", "Generate a world, learn its topics in batch, write the labelled map");
  auto o = std::make_shared<DemoOptions>();
  add_world_options(*cmd, o->world, o->seed);
  // K defaults to the world's number of topics as --world-topics gives it (run_demo).
  o->flags = std::make_unique<ParameterFlags>(
      *cmd, run_parameters(), std::vector<std::string>{"K", "alpha", "beta", "delta", "neighbourhood", "initialisation", "batch_sweeps"},
      std::vector<std::string>{}, std::map<std::string, std::string>{{"batch_sweeps", "--sweeps"}});
  cmd->add_option("--tolerance", o->tolerance, "stop once perplexity changes less than this fraction over 5 sweeps (0: run all sweeps)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--out", o->out, "output directory")->required();
  cmd->callback([o] { run_demo(*o); });
}

}  // namespace curio::cli
