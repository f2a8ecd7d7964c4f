#pragma once
// What tween_cli says while it runs: messages on stderr (warnings also kept
// for the JSON report) and a progress bar on a terminal.

#include <chrono>
#include <string>
#include <vector>

namespace tween {

/// `v` with `digits` significant digits ("0.00048").
std::string fmt(double v, int digits = 6);

/// Human messages on stderr; warnings are also kept for the JSON report.
struct messages {
  bool quiet = false;
  std::vector<std::string> warnings;
  void info(const std::string& s) const;
  void warn(const std::string& s);
};

/// A one-line progress bar on stderr, shown only on a terminal and only
/// once a job has run for half a second.
class progress {
 public:
  progress(bool on, long total);
  progress(const progress&) = delete;
  progress& operator=(const progress&) = delete;
  void update(long done);
  ~progress();

 private:
  using clock = std::chrono::steady_clock;
  bool on_;
  long total_;
  clock::time_point begin_, last_;
  bool shown_ = false;
};

}  // namespace tween
