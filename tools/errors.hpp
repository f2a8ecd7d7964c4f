#pragma once
// The three ways a tween_cli run fails, by exit status.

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
/// Wrong or conflicting arguments (exit 2).
struct usage_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace tween
