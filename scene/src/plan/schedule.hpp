#pragma once
// --schedule: when each body of a motion plan moves within each segment.
//
// together: every body over the whole segment (no timing at all). stagger:
// body i of the segment's moving bodies (in --order) starts D frames after
// body i - 1, each over the same window. collision-free: each body's
// window, and a straight lead-out and its mirrored lead-in where needed,
// chosen so that no two bodies come closer than the clearance at any time.
//
// Planning, per segment: the blocking graph (body a's own motion, alone,
// meets body b in b's first key pose: b goes first; meets b in its next
// key pose: a goes first), its topological order (ties and cycles broken by
// --order), then each body at the earliest start at which its motion is
// certified free against every body planned so far (and against the rest,
// still in their first key poses); failing that, with a lead-out (and its
// mirror) along a free direction; failing that, once more after the
// others; failing that, it is not freed and stays in its first key pose.
// Bodies not freed are tried once more at the end, and every planned body
// is moved to its earliest start among all the others (last to end first).
// Pairs are checked only where their sweeps (chains of capsules along the
// pivots' paths) come within the clearance, and each check is kept: after
// 4 placements per body in all, planning again takes only the bodies
// concerned.
//
// Certified, not sampled: over a time interval a body moves no point
// farther than its offset's travel plus its pivot's arc length plus r
// times the angle it turns (r: its largest vertex distance from the
// pivot; arc length and angle bounded from 256 chords a segment, with 1%
// to spare). Two bodies farther apart at an interval's middle than their
// two bounds plus the clearance cannot come closer than the clearance in
// it; otherwise the interval is halved. A pair closer than the clearance
// in a key pose is exempt while either body is in that pose.

#include <functional>
#include <string>
#include <vector>

#include <posetween/scene/motion.hpp>
#include <posetween/scene/report.hpp>

#include "plan/timing.hpp"

namespace posetween::scene {

class motion_plan;

struct schedule_outcome {
  std::vector<std::vector<body_timing>> timings;  ///< [segment][body]
  schedule_record record;
  std::vector<std::string> warnings;
};

/// Throws usage_error (a bad order file, a stagger that does not fit, a
/// scene of one part) or run_error (collision-free:strict and a body that
/// cannot be freed), naming the option or the file.
schedule_outcome make_schedule(const motion_plan& plan, const schedule_spec& spec,
                               const std::function<bool()>& cancelled);

}  // namespace posetween::scene
