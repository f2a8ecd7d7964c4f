#pragma once
// The ways a job fails: one family of exceptions (posetween::scene::error),
// each saying which exit status tween_cli gives it. The message names the
// file and the reason ("start.obj: no vertices"); it is the text tween_cli
// prints after "tween_cli: error: " (or "tween_cli: usage: ").

#include <stdexcept>
#include <string>

namespace posetween::scene {

/// The base of every failure of a job (exit status 1 unless a subclass says
/// otherwise).
struct error : std::runtime_error {
  using std::runtime_error::runtime_error;
  /// What tween_cli exits with for this failure.
  virtual int exit_status() const noexcept { return 1; }
};

/// A file that cannot be read, or whose content is wrong or does not match
/// another pose's (exit 1).
struct io_error : error {
  using error::error;
};
/// A failure to write an output file (exit 1): the disk is full, a folder
/// cannot be made, a file cannot be moved into place. Nothing is left
/// behind.
struct output_error : io_error {
  using io_error::io_error;
};
/// A failure that is not about one file alone (exit 1): poses that are not
/// one rigid motion, a path that cannot be built.
struct run_error : error {
  using error::error;
};
/// A run stopped by its cancel check or by SIGINT/SIGTERM, its outputs
/// rolled back (exit 128 + the signal: 130 for SIGINT, 143 for SIGTERM).
struct interrupted_error : run_error {
  explicit interrupted_error(const std::string& what, int signal = 2) : run_error(what), signal(signal) {}
  int exit_status() const noexcept override { return 128 + signal; }
  int signal;
};
/// Wrong or conflicting arguments (exit 2).
struct usage_error : error {
  using error::error;
  int exit_status() const noexcept override { return 2; }
};

}  // namespace posetween::scene
