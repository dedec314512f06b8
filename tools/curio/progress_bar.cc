#include "tools/curio/progress_bar.h"

#include <unistd.h>

#include <cstdio>

namespace curio::cli {

ProgressBar::ProgressBar(std::string label, long total)
    : label_(std::move(label)), total_(total > 0 ? total : 1), tty_(isatty(STDERR_FILENO) != 0),
      start_(std::chrono::steady_clock::now()) {}

ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::update(long done) {
  const int percent = static_cast<int>(100 * done / total_);
  if (percent == last_percent_) return;
  if (!tty_ && percent / 10 == last_percent_ / 10 && percent != 100) return;  // a line per 10% in logs
  last_percent_ = percent;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  constexpr int kWidth = 30;
  const int filled = kWidth * percent / 100;
  std::fprintf(stderr, "%s%s [%.*s%*s] %3d%% %ld/%ld  %.1fs%s", tty_ ? "\r" : "", label_.c_str(), filled,
               "##############################", kWidth - filled, "", percent, done, total_, seconds,
               tty_ ? "" : "\n");
  std::fflush(stderr);
}

void ProgressBar::finish() {
  if (finished_) return;
  finished_ = true;
  if (tty_ && last_percent_ >= 0) std::fputc('\n', stderr);
}

}  // namespace curio::cli
