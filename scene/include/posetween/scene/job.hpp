#pragma once
// The whole job as one call: read the pose files, pair their parts and
// vertices, fit and plan every part's motion, write the frames or the
// animated glTF, and report. Every front end (tween_cli, the Python
// package, the Blender add-on, the C ABI) runs the same job through run().
//
//   posetween::scene::job j;
//   j.inputs = {"start.obj", "end.obj"};
//   j.output = "frames/frame_%04d.obj";
//   j.frames = 30;
//   const posetween::scene::report r = posetween::scene::run(j);
//
// Failures are exceptions of one family (errors.hpp); their messages are
// tween_cli's, which name the options by their command-line spelling.

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <posetween/scene/matching.hpp>
#include <posetween/scene/motion.hpp>
#include <posetween/scene/report.hpp>

namespace posetween::scene {

/// One run of tween_cli, as typed values: every option it has. The motion
/// options (frames, key frames, interpolation, easing, turns, pivot,
/// tolerance) come from motion_settings; --parts, --match-parts, --match
/// and --symmetry from matching_settings.
struct job : motion_settings, matching_settings {
  std::vector<std::string> inputs;  ///< P0 P1 [P2 ...]: START first
  std::string output;               ///< -o: a frame pattern (frames/f_%04d.obj), anim.glb / anim.gltf, or anim.html (the GLB in the viewer's page)
  double fps = 24;                  ///< --fps: frame k of an animated glTF is at k / fps seconds
  long start_number = 0;            ///< --start-number: the file number of frame 0
  std::optional<std::pair<long, long>> frame_range;  ///< --frame-range A:B (both included); nothing: every frame
  int precision = 0;                ///< --precision: digits in text formats; 0: shortest exact in float
  unsigned threads = 0;             ///< --threads: frame writers; 0: one per core
};

/// What a running job tells its caller; every member is optional.
struct events {
  /// What was done ("wrote 30 frames: ..."), one line each, no newline.
  std::function<void(const std::string&)> info;
  /// Something the user should know (also kept in report::warnings).
  std::function<void(const std::string&)> warning;
  /// Frames written so far, from the thread that called run(), about every
  /// 20 ms while a frame sequence is written (an animated glTF is one file:
  /// no progress).
  std::function<void(long done, long total)> progress;
  /// Polled between stages and between frames, possibly from the writer
  /// threads; true stops the run with interrupted_error and no output.
  std::function<bool()> cancelled;
};

/// Runs the job. Throws usage_error for options that cannot work together,
/// io_error / output_error / run_error naming the file and the reason, and
/// interrupted_error when `cancelled` said so; a failed run leaves no
/// output behind and never overwrites an input.
report run(const job& j, const events& e = {});
/// The same, filling `out` as the stages complete, so that a caller who
/// catches the error still has the figures gathered before it (tween_cli's
/// --json report of a failed run).
void run(const job& j, const events& e, report& out);

/// The final paths that `j` writes, in frame order (one path for an
/// animated glTF); throws usage_error for an output it cannot write.
std::vector<std::string> output_paths(const job& j);

}  // namespace posetween::scene
