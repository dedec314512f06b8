#include "server/sessions/early_evaluation.h"

#include <algorithm>

#include "core/explore/run_evaluation.h"

namespace curio::server {

EarlyEvaluation::EarlyEvaluation(std::int64_t session, const RunSettings& settings,
                                 std::shared_ptr<const CellWords> words, SessionContext& context)
    : session_(session), settings_(settings), words_(std::move(words)), context_(context),
      recorder_(settings.exploration.steps) {}

std::shared_ptr<OnceWork<std::vector<TopicLabel>>> EarlyEvaluation::batch_work() {
  if (!batch_)
    batch_ = std::make_shared<OnceWork<std::vector<TopicLabel>>>(
        [words = words_, model = settings_.exploration.model, options = settings_.batch,
         seed = settings_.exploration.seed, cache = context_.batch_cache.string()] {
          return batch_reference_labels(words, model, options, seed, cache);
        });
  return batch_;
}

void EarlyEvaluation::after_step(const Exploration& run, bool begin_now) {
  // No results to compute (a server without a results folder): nothing to begin.
  begin_now = begin_now && context_.early_evaluation && !context_.stopping && !context_.results_dir.empty();
  const bool first = run.records().size() == 1;
  if (recorder_.after_step(run)) {
    auto [steps, phi] = recorder_.take_last();
    std::filesystem::path file;
    if (!context_.scratch_dir.empty())
      file = context_.scratch_dir /
             ("session-" + std::to_string(session_) + "-checkpoint-" + std::to_string(steps) + ".labels");
    auto work = std::make_shared<OnceWork<ParkedLabels>>([phi = std::move(phi), words = words_,
                                                          labelling = settings_.labelling,
                                                          seed = settings_.exploration.seed, file = std::move(file)] {
      return ParkedLabels(label_with_frozen_model(phi, *words, labelling, seed), file);
    });
    if (begin_now) work->post(context_.workers);
    checkpoints_.emplace_back(steps, std::move(work));
  }
  if (first && begin_now) batch_work()->post(context_.workers);
}

std::vector<TopicLabel> EarlyEvaluation::batch() {
  auto work = batch_work();
  batch_.reset();  // asked for once per result: a second computation (after a failure) starts afresh
  return work->take();
}

std::vector<std::pair<std::size_t, MapLabels>> EarlyEvaluation::checkpoint_labels_before(std::size_t steps) {
  std::vector<std::pair<std::size_t, MapLabels>> out;
  const auto later = std::find_if(checkpoints_.begin(), checkpoints_.end(),
                                  [steps](const auto& checkpoint) { return checkpoint.first >= steps; });
  for (auto it = checkpoints_.begin(); it != later; ++it) out.emplace_back(it->first, it->second->take().take());
  checkpoints_.erase(checkpoints_.begin(), later);
  return out;
}

std::optional<MapLabels> EarlyEvaluation::checkpoint_labels_at(std::size_t steps) {
  const auto it = std::find_if(checkpoints_.begin(), checkpoints_.end(),
                               [steps](const auto& checkpoint) { return checkpoint.first == steps; });
  if (it == checkpoints_.end()) return std::nullopt;
  const auto work = std::move(it->second);
  checkpoints_.erase(it);
  return work->take().take();
}

void EarlyEvaluation::cancel() {
  if (batch_) batch_->cancel();
  for (auto& [steps, work] : checkpoints_) work->cancel();
}

}  // namespace curio::server
