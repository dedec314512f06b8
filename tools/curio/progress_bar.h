// A progress indicator for long command-line work: a redrawn bar on a
// terminal, an occasional plain line when stderr is a log file.
#pragma once

#include <chrono>
#include <string>

namespace curio::cli {

class ProgressBar {
 public:
  ProgressBar(std::string label, long total);
  ~ProgressBar();
  void update(long done);
  void finish();

 private:
  std::string label_;
  long total_;
  bool tty_;
  bool finished_ = false;
  int last_percent_ = -1;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace curio::cli
