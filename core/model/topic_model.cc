#include "core/model/topic_model.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "core/model/gibbs_kernel.h"

namespace curio {

TopicModel::TopicModel(std::shared_ptr<const CellWords> words, const TopicModelParams& params, std::uint64_t seed)
    : words_(std::move(words)), params_(params), rng_(seed) {
  if (!words_) throw std::invalid_argument("TopicModel needs the map's words");
  params_.validate();
  neighbourhood_ = Neighbourhood(words_->grid(), params_.delta, params_.shape);
  stride_ = gibbs::padded_topics(params_.num_topics);
  alpha_f_ = static_cast<float>(params_.alpha);
  beta_f_ = static_cast<float>(params_.beta);
  vocab_beta_f_ = static_cast<float>(static_cast<double>(words_->vocab_size()) * params_.beta);
  topic_word_.assign(words_->vocab_size() * stride_, 0);
  topic_.assign(stride_, 0);
  cell_topic_.assign(words_->num_cells() * stride_, 0);
  labels_.assign(words_->num_words(), 0);
  added_.assign(words_->num_cells(), 0);
}

bool TopicModel::add_cell(CellId c) {
  if (c >= words_->num_cells())
    throw std::out_of_range("cell " + std::to_string(c) + " is outside the map's " +
                            std::to_string(words_->num_cells()) + " cells");
  if (added_[c]) return false;
  added_[c] = 1;
  ++num_added_cells_;
  num_added_words_ += words_->count(c);
  if (params_.initialisation == Initialisation::kUniform)
    label_uniformly(c);
  else
    resample(c, /*initial=*/true);
  return true;
}

void TopicModel::label_uniformly(CellId c) {
  const std::uint32_t n = words_->count(c);
  const auto vocab = words_->vocab_of(c);
  TopicLabel* labels = labels_.data() + words_->begin(c);
  std::int32_t* cell = cell_topic_.data() + static_cast<std::size_t>(c) * stride_;
  for (std::uint32_t i = 0; i < n; ++i) {
    const auto k = static_cast<TopicLabel>(rng_.below(static_cast<std::uint64_t>(params_.num_topics)));
    labels[i] = k;
    ++topic_word_[static_cast<std::size_t>(vocab[i]) * stride_ + k];
    ++topic_[k];
    ++cell[k];
  }
  token_updates_ += n;
}

void TopicModel::refine_cell(CellId c) {
  if (c >= words_->num_cells() || !added_[c])
    throw std::logic_error("refine_cell(" + std::to_string(c) + "): the cell has not been added");
  resample(c, /*initial=*/false);
}

template <typename Job>
Job TopicModel::kernel_job(CellId c) const {
  Job job;
  job.num_topics = params_.num_topics;
  job.stride = stride_;
  job.alpha = alpha_f_;
  job.beta = beta_f_;
  job.vocab_beta = vocab_beta_f_;
  job.vocab = words_->vocab().data() + words_->begin(c);
  job.num_words = words_->count(c);
  return job;
}

void TopicModel::resample(CellId c, bool initial) {
  const std::uint32_t n = words_->count(c);
  if (n == 0) return;
  // n_{G(c)} is constant while we sweep c except for c's own changes, which the
  // kernel tracks; other cells do not move meanwhile.
  alignas(64) std::int32_t neighbourhood[TopicModelParams::kMaxTopics + gibbs::kLanes];
  sum_neighbourhood(c, neighbourhood);
  auto job = kernel_job<gibbs::CellJob>(c);
  job.labels = labels_.data() + words_->begin(c);
  job.cell_counts = cell_topic_.data() + static_cast<std::size_t>(c) * stride_;
  job.neighbourhood = neighbourhood;
  gibbs::resample_learning(job, {topic_word_.data(), topic_.data()}, initial, rng_);
  token_updates_ += n;
}

void TopicModel::sum_neighbourhood(CellId c, std::int32_t* out) const {
  std::fill(out, out + stride_, 0);
  for (CellId g : neighbourhood_.of(c)) {
    const std::int32_t* row = cell_topic_.data() + static_cast<std::size_t>(g) * stride_;
    for (int k = 0; k < stride_; ++k) out[k] += row[k];
  }
}

void TopicModel::draw_temporary_labels(CellId g, Rng& rng, std::span<TopicLabel> drawn) const {
  const std::uint32_t n = words_->count(g);
  if (drawn.size() != n)
    throw std::invalid_argument("draw_temporary_labels: cell " + std::to_string(g) + " has " + std::to_string(n) +
                                " words, not " + std::to_string(drawn.size()));
  if (n == 0) return;
  alignas(64) std::int32_t neighbourhood[TopicModelParams::kMaxTopics + gibbs::kLanes];
  sum_neighbourhood(g, neighbourhood);
  auto job = kernel_job<gibbs::DrawJob>(g);
  job.own_labels = added_[g] ? labels_.data() + words_->begin(g) : nullptr;
  job.neighbourhood = neighbourhood;
  job.topic_word = topic_word_.data();
  job.topic = topic_.data();
  gibbs::draw_labels(job, drawn.data(), rng);
}

std::span<const TopicLabel> TopicModel::labels_of(CellId c) const {
  return {labels_.data() + words_->begin(c), words_->count(c)};
}

std::vector<std::int32_t> TopicModel::neighbourhood_topic_counts(CellId c) const {
  std::vector<std::int32_t> out(params_.num_topics, 0);
  for (CellId g : neighbourhood_.of(c))
    for (int k = 0; k < params_.num_topics; ++k) out[k] += cell_topic_count(g, k);
  return out;
}

TopicWordModel TopicModel::topic_word_model() const {
  TopicWordModel m;
  m.num_topics = params_.num_topics;
  m.vocab_size = vocab_size();
  m.alpha = params_.alpha;
  m.beta = params_.beta;
  m.counts.resize(static_cast<std::size_t>(m.num_topics) * m.vocab_size);
  for (int k = 0; k < m.num_topics; ++k)
    for (std::size_t v = 0; v < m.vocab_size; ++v)
      m.counts[k * m.vocab_size + v] = topic_word_count(k, static_cast<VocabId>(v));
  return m;
}

void TopicModel::check_invariants() const {
  const int K = params_.num_topics;
  std::vector<std::int32_t> topic_word(topic_word_.size(), 0), topic(stride_, 0), cell_topic(cell_topic_.size(), 0);
  std::size_t cells = 0, words = 0;
  for (CellId c = 0; c < words_->num_cells(); ++c) {
    if (!added_[c]) continue;
    ++cells;
    const auto vocab = words_->vocab_of(c);
    const auto labels = labels_of(c);
    words += vocab.size();
    for (std::size_t i = 0; i < vocab.size(); ++i) {
      const int k = labels[i];
      if (k >= K)
        throw std::logic_error("word " + std::to_string(words_->begin(c) + i) + " has label " + std::to_string(k) +
                               " >= K");
      ++topic_word[static_cast<std::size_t>(vocab[i]) * stride_ + k];
      ++topic[k];
      ++cell_topic[static_cast<std::size_t>(c) * stride_ + k];
    }
  }
  if (cells != num_added_cells_ || words != num_added_words_)
    throw std::logic_error("added cell/word totals disagree with the added flags");
  if (topic_word != topic_word_) throw std::logic_error("n_k^v disagrees with the labels");
  if (topic != topic_) throw std::logic_error("n_k disagrees with the labels");
  if (cell_topic != cell_topic_) throw std::logic_error("n_c^k disagrees with the labels");
}

std::size_t TopicModel::memory_bytes() const {
  return labels_.size() * sizeof(TopicLabel) + (topic_word_.size() + topic_.size() + cell_topic_.size()) * 4 +
         added_.size();
}

}  // namespace curio
