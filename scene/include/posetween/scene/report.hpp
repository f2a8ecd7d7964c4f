#pragma once
// What a job reports: the figures tween_cli's --json prints, as values.

#include <optional>
#include <string>
#include <vector>

#include <posetween/rigid.hpp>
#include <posetween/scene/types.hpp>

namespace posetween::scene {

/// A fit's pose and rms at one key.
struct key_record {
  posetween::rigidd transform;  ///< START -> this key
  double rms = 0;
  std::string file;  ///< the key's file (empty in a part's keys)
  long frame = 0;    ///< the key's frame (0 in a part's keys)
};

/// One part: its size, its own fit at every key, and its rigid body.
struct part_record {
  std::string name;
  std::size_t vertices = 0;
  posetween::rigidd transform;  ///< START -> the last key
  double rms = 0, max_error = 0;  ///< the worst over the keys
  std::size_t body = 0;
  std::vector<key_record> keys;
};

/// The worst fit over every part and key (known once the poses are fitted).
struct fit_figures {
  double rms = 0, max_error = 0;
  int rank = 3;
  double uniqueness = 0;
  double tolerance = 0;      ///< absolute: the relative tolerance times the diagonal
  double bbox_diagonal = 0;  ///< of START's vertices
};

/// One part's timing under --schedule (every part of a body shares it).
struct schedule_part {
  std::string name;
  std::size_t body = 0;
  std::vector<double> start, end;  ///< per segment, in frames (fractional); both the segment's first if it stays
  bool lead_out = false;           ///< took a lead-out (and its lead-in) in some segment
  bool freed = true;               ///< false: stayed in its start pose in some segment
  std::vector<std::string> blockers;  ///< the parts that kept it from moving
};

/// A pair of parts and where (in frames) something happened to it.
struct schedule_pair {
  std::string a, b;
  double frame = 0;
  double distance = 0;
};

/// What --schedule did, and the certified check of the result.
struct schedule_record {
  std::string mode, order;
  double clearance = 0;                ///< absolute
  std::vector<schedule_part> parts;
  std::vector<double> shot_ratios;     ///< per segment: its length over one part's motion
  std::size_t frames_checked = 0;      ///< output frames tested for contact (before and after)
  std::size_t intervals_checked = 0;   ///< certified time intervals (the final check)
  std::size_t distance_queries = 0;    ///< FCL distance calls, planning included
  std::size_t contact_frames = 0, contact_frames_together = 0;  ///< frames with a non-exempt contact
  std::vector<schedule_pair> contacts;           ///< certified check of the result: pairs that touch
  std::size_t contact_pairs_together = 0;        ///< the same check if every part moved together
  double least_clearance = 0;   ///< the smallest distance of non-exempt pairs at the output frames
  schedule_pair least;          ///< where it was met
  /// Certified: non-exempt pairs are never closer than this (half the
  /// clearance when no pair touches; 0 otherwise).
  double least_bound = 0;
  std::vector<schedule_pair> exempt_start, exempt_end;  ///< closer than the clearance in a key pose
  std::vector<std::string> not_freed;
  double seconds = 0;
};

/// What a complete run adds.
struct run_figures {
  std::string status;  ///< "ok", or "degenerate" when some rotation was undetermined
  posetween::rigidd transform;  ///< the first body's motion to the last key
  long frames = 0;
  long first = 0, last = 0;  ///< the frame range written
  std::string motion, interp, ease;
  vec3d pivot{0};  ///< the first body's pivot
  std::vector<std::string> outputs;
  std::vector<key_record> keys;  ///< the first body's pose at each key, the worst part rms there
  std::vector<part_record> parts;
  std::size_t bodies = 0;
  double seconds_read = 0, seconds_plan = 0, seconds_write = 0;
  std::optional<schedule_record> schedule;  ///< with --schedule other than together
};

/// The schedule's record as JSON (what --json prints under "schedule").
std::string schedule_json(const schedule_record& r, int indent = 2);

struct report {
  std::optional<fit_figures> fit;   ///< set once the poses are fitted
  std::optional<run_figures> done;  ///< set once the outputs are in place
  std::vector<std::string> warnings;
  std::optional<std::string> error;  ///< a caller's record of a failure (to_json: "status": "error")
  /// The JSON document tween_cli --json prints (keys sorted, `indent`
  /// spaces; -1 for one line).
  std::string to_json(int indent = 2) const;
};

}  // namespace posetween::scene
