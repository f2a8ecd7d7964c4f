#pragma once
// Where tween_cli's output goes: frame-number patterns, and a set of output
// files that appear all together or not at all. Every file is written under
// a temporary name in its target directory and renamed into place only when
// the whole run has succeeded; a failed or interrupted run removes its
// temporary files and the directories it created. Input files are never
// overwritten. A process that must end at once (interrupt.hpp) removes the
// temporary files of every live set with abandon_all.

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "write/byte_sink.hpp"
#include <posetween/scene/errors.hpp>

namespace posetween::scene {

/// A printf-style frame pattern with one integer conversion (%d, %4d,
/// %04d); "%%" is a literal percent sign.
struct frame_pattern {
  std::string prefix, suffix;
  int width = 0;
  bool zero_pad = false;
  std::string path(long number) const;
};

/// The pattern in `path`, or nothing if it has no conversion. Throws
/// std::invalid_argument for a malformed pattern (two conversions, %s, ...).
std::optional<frame_pattern> parse_pattern(const std::string& path);

class output_set {
 public:
  /// Outputs may not be (or link to) any of `inputs`.
  explicit output_set(std::vector<std::string> inputs);
  ~output_set();
  output_set(const output_set&) = delete;
  output_set& operator=(const output_set&) = delete;

  /// Registers the final paths (creating missing parent directories).
  /// Throws std::invalid_argument if a path would overwrite an input or is
  /// a directory, io_error if a directory cannot be created.
  void plan(const std::vector<std::string>& finals);
  std::size_t size() const { return entries_.size(); }
  const std::string& final_path(std::size_t i) const { return entries_[i].final_path; }

  /// Writes output i under its temporary name: `produce` calls put(bytes)
  /// for each piece in turn (so that a large file need not be held whole).
  /// Thread-safe for distinct i. Throws io_error naming the final path and
  /// the reason (disk full, ...).
  using sink = byte_sink;
  void write_with(std::size_t i, const std::function<void(const sink& put)>& produce);

  /// Renames every written file into place. Throws io_error on failure
  /// (after rolling back what it can).
  void commit();
  /// Removes every temporary file and created directory. Idempotent.
  void rollback() noexcept;

  /// True if some live set has planned files (or created directories).
  static bool any_planned();
  /// Rolls back every live set that has not committed and stops every set
  /// from touching a file again; for a process about to _exit. Waits for
  /// the file operations under way (one write of a piece of a file each).
  static void abandon_all() noexcept;

 private:
  void rollback_locked() noexcept;

  struct entry {
    std::string final_path, temp_path;
    bool written = false;
    bool existed = false;  // a file was already at final_path before this run
  };
  std::vector<std::string> inputs_;
  std::vector<entry> entries_;
  std::vector<std::string> created_dirs_;
  bool committed_ = false;
};

}  // namespace posetween::scene
