#pragma once
// tween_cli's one-line progress bar on stderr: shown only on a terminal and
// only once a job has run for half a second.

#include <chrono>

namespace tween_cli {

class progress_bar {
 public:
  explicit progress_bar(bool on);
  progress_bar(const progress_bar&) = delete;
  progress_bar& operator=(const progress_bar&) = delete;
  void update(long done, long total);
  /// Ends the bar's line (if shown), so that a message starts a line of
  /// its own.
  void finish();
  ~progress_bar();

 private:
  using clock = std::chrono::steady_clock;
  bool on_;
  clock::time_point begin_, last_;
  bool shown_ = false;
};

}  // namespace tween_cli
