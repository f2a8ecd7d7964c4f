#pragma once
// The ways a tween_cli run fails, by exit status.

#include <stdexcept>

namespace tween {

/// A failure to read or write a file (exit 1); the message names the file
/// and the reason ("start.obj: no vertices").
struct io_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};
/// A failure that is not about one file alone (exit 1): poses that are not
/// one rigid motion, an interrupted run.
struct run_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};
/// A run stopped by SIGINT or SIGTERM (exit 128 + the signal), its outputs
/// rolled back.
struct interrupted_error : run_error {
  using run_error::run_error;
};
/// Wrong or conflicting arguments (exit 2).
struct usage_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace tween
