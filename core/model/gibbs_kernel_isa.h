// Each instruction set's Gibbs kernels, declared once for the files that
// define them and the dispatcher that chooses among them (gibbs_kernel.cc).
// The vector versions return false, having done nothing, for K they do not
// handle (more than 64 topics); the portable ones handle every K.
#pragma once

#include "core/model/gibbs_kernel.h"

namespace curio::gibbs {

void resample_learning_portable(const CellJob& job, const LearningCounts& counts, bool initial, Rng& rng);
void resample_frozen_portable(const CellJob& job, const FrozenModel& model, bool initial, Rng& rng);
void draw_labels_portable(const DrawJob& job, std::uint16_t* drawn, Rng& rng);

bool resample_learning_avx2(const CellJob& job, const LearningCounts& counts, bool initial, Rng& rng);
bool resample_frozen_avx2(const CellJob& job, const FrozenModel& model, bool initial, Rng& rng);
bool draw_labels_avx2(const DrawJob& job, std::uint16_t* drawn, Rng& rng);

bool resample_learning_avx512(const CellJob& job, const LearningCounts& counts, bool initial, Rng& rng);
bool resample_frozen_avx512(const CellJob& job, const FrozenModel& model, bool initial, Rng& rng);
bool draw_labels_avx512(const DrawJob& job, std::uint16_t* drawn, Rng& rng);

}  // namespace curio::gibbs
