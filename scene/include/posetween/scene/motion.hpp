#pragma once
// How bodies move between their key poses: the motion options that a job
// and an in-memory plan share (tween_cli's -n, --key-frames, --interp,
// --motion, --end-condition, --ease, --turns, --pivot, --tolerance).

#include <optional>
#include <string>
#include <vector>

#include <posetween/ease.hpp>
#include <posetween/interpolate.hpp>
#include <posetween/path.hpp>
#include <posetween/scene/types.hpp>

namespace posetween::scene {

/// A time warp of every segment (--ease) and the name it goes by.
struct ease_spec {
  posetween::easingd curve = posetween::easingd::linear();
  std::string name = "linear";  ///< as the user gave it; what the report says
};
/// --ease's values: linear, ease, in (or ease-in), out (ease-out), in-out
/// (ease-in-out), cubic-bezier:X1,Y1,X2,Y2 with X1, X2 in [0, 1] (CSS's
/// rule). Throws usage_error saying what is accepted.
ease_spec parse_ease(const std::string& text);

/// When each part moves (--schedule, --order, --clearance).
enum class schedule_mode {
  together,        ///< every part over the whole of every segment (the default)
  stagger,         ///< part i starts `stagger` frames after part i - 1, in `order`
  collision_free,  ///< start and end times (and lead-outs) chosen so that no two parts touch
};

struct schedule_spec {
  schedule_mode mode = schedule_mode::together;
  /// stagger: the delay between consecutive parts' starts, in frames (or in
  /// seconds at `fps` when `in_seconds`), the same in every segment.
  double stagger = 0;
  bool in_seconds = false;
  double fps = 24;
  /// collision-free:strict: parts that cannot be freed are an error.
  bool strict = false;
  /// The parts' order: distance (farthest from the scene's centre first),
  /// size (smallest first), name, or a file of part names, one a line. The
  /// order of a stagger; a collision-free schedule's tie-break.
  std::string order = "distance";
  /// Closer than this (relative to START's bounding-box diagonal) is contact.
  double clearance = 1e-3;
};

/// --schedule's values: together, stagger:D (frames; D with an s suffix:
/// seconds), collision-free, collision-free:strict. Throws usage_error.
schedule_spec parse_schedule(const std::string& text);
/// The text that parse_schedule reads back.
std::string name_of(const schedule_spec& s);

struct motion_settings {
  /// N >= 2: frame k is at t = k / (N - 1); the keys take frames of their own.
  long frames = 0;
  /// The frame of each key: 0 first, N - 1 last, strictly increasing;
  /// empty: evenly spaced (key j at round(j (N - 1) / (K - 1))).
  std::vector<long> key_frames;
  posetween::path_kind interp = posetween::path_kind::linear;
  /// linear paths only; a smooth path turns about its pivot (decoupled).
  posetween::motion motion = posetween::motion::decoupled;
  posetween::end_condition ends = posetween::end_condition::chord;
  ease_spec ease;
  /// Extra full turns per segment (-1: the long way round); empty: none.
  std::vector<long> turns;
  /// The point that moves in a straight line (or on the spline), in START's
  /// coordinates; nothing: each body's centroid of its START vertices.
  std::optional<vec3d> pivot;
  /// Largest rms of a fit, relative to START's bounding-box diagonal.
  double tolerance = 1e-4;
  /// When each part moves; together (the default) moves all over every segment.
  schedule_spec schedule;
};

}  // namespace posetween::scene
