#pragma once
// The certified check under --schedule (schedule.hpp): each body's own
// motion over a segment with a bound on how far it travels, a body with
// its timing, and one segment's pair checks and key-pose contacts.

#include <cstdint>
#include <functional>
#include <limits>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include <posetween/rigid.hpp>

#include "plan/contact.hpp"
#include "plan/timing.hpp"

namespace posetween::scene {

class motion_plan;
using rigidd = posetween::rigidd;

/// One body's own motion over one segment: its pose at fraction u and a
/// bound on how far any of its points travels between two fractions (the
/// pivot's arc length plus r times the angle turned, from 256 chords, with
/// 1% to spare).
struct track {
  const motion_plan* plan = nullptr;
  std::size_t b = 0;
  double f0 = 0, df = 1;  // the segment's frames
  bool moves = false;
  std::vector<double> reach;  // reach[i]: the bound from u = 0 to u = i / chords

  rigidd at(double u) const;
  double arc(double u0, double u1) const;
};

track make_track(const motion_plan& plan, std::size_t b, std::size_t segment, double radius);

/// A body with its timing, on the segment's timeline in units of one
/// body's window (the timing's start and length are in those units).
struct mover {
  const track* tr = nullptr;
  body_timing t;

  rigidd pose(double f) const;
  bool at_first(double f) const { return !t.freed || !tr->moves || f <= t.start; }
  bool at_next(double f) const { return t.freed && tr->moves && f >= t.start + t.length; }
  /// How far any point moves between f0 and f1 (f0 <= f1).
  double travel(double f0, double f1) const;
  double end() const { return t.start + t.length; }
};

struct box {
  vec3d lo{std::numeric_limits<double>::max()}, hi{-std::numeric_limits<double>::max()};
  void add(const vec3d& c, double r) {
    lo = glm::min(lo, c - vec3d(r));
    hi = glm::max(hi, c + vec3d(r));
  }
  void add(const box& o) {
    lo = glm::min(lo, o.lo);
    hi = glm::max(hi, o.hi);
  }
  bool meets(const box& o) const {
    return lo.x <= o.hi.x && o.lo.x <= hi.x && lo.y <= o.hi.y && o.lo.y <= hi.y && lo.z <= o.hi.z && o.lo.z <= hi.z;
  }
};

/// Pairs (i < j) of boxes that overlap (sorted by their low x, swept).
std::vector<std::pair<std::size_t, std::size_t>> overlapping(const std::vector<box>& boxes);

/// Where a body can be over its window, as a chain of capsules along its
/// pivot's path: a chord between each two of 17 samples, its radius the
/// body's radius plus half what any point travels between them (a point
/// that travels T between two places stays within T / 2 of the chord
/// between them). Much tighter than a box around a long diagonal flight.
struct sweep_chain {
  std::vector<vec3d> at;       // the pivot's samples (one for a body at rest)
  std::vector<double> radius;  // per chord (one for a body at rest)
  vec3d lo{0}, hi{0};          // the box around every capsule
};

/// A chain of one sphere.
sweep_chain point_chain(const vec3d& centre, double radius);
/// Whether some point of the two chains' capsules comes within `gap`.
bool chains_meet(const sweep_chain& a, const sweep_chain& b, double gap);
/// Whether the chains meet within `gap` at the same time, for bodies whose
/// windows start at sa and sb (units of the segment's timeline) and last la
/// and lb: capsule k of a chain of n holds its body from start + k l / n to
/// start + (k + 1) l / n, the first also before and the last also after (in
/// its key poses; a chain of one sphere always). False: the bodies stay
/// more than `gap` apart at every time.
bool chains_meet_in_time(const sweep_chain& a, double sa, double la, const sweep_chain& b, double sb, double lb,
                         double gap);

/// Chains filed by the cells of a uniform grid that their capsules' boxes
/// cover (cells outside the grid's box are its border cells), to find the
/// chains that may meet one without asking every other.
class chain_grid {
 public:
  /// A grid over `world` with cells about `cell` wide (at most 64 a side),
  /// for chains numbered 0 to count - 1.
  chain_grid(const box& world, double cell, std::size_t count);
  /// Files chain `id` (in place of what was filed for it).
  void file(std::size_t id, const sweep_chain& c);
  /// Every id (ascending) whose chain may come within `gap` of c: each
  /// one for which chains_meet can hold, and others.
  const std::vector<std::size_t>& near(const sweep_chain& c, double gap);

 private:
  template <class F>
  void cells(const sweep_chain& c, double gap, const F& f) const;
  vec3d origin_;
  double cell_;
  int side_[3];
  std::vector<std::vector<std::size_t>> cells_;   // the ids filed in each cell
  std::vector<std::vector<std::size_t>> filed_;   // the cells each id is filed in
  std::vector<std::size_t> seen_;                 // the last query that listed each id
  std::size_t query_ = 0;
  std::vector<std::size_t> out_;
};

/// The outcome of a certified check of one pair over an interval.
struct verdict {
  bool contact = false;
  double at = 0;  // where the contact was found
};

/// One segment's checks: tracks, shapes, the exempt pairs.
class segment_planner {
 public:
  segment_planner(const motion_plan& plan, const body_shapes& shapes, std::size_t segment, double clearance,
                  const std::function<bool()>& cancelled);

  std::size_t size() const { return tracks_.size(); }
  bool moves(std::size_t b) const { return tracks_[b].moves; }
  const track& track_of(std::size_t b) const { return tracks_[b]; }
  /// The body's pose in the segment's first (or next) key pose.
  const rigidd& key_pose(std::size_t b, bool next) const { return (next ? next_poses_ : first_poses_)[b]; }
  /// The bounding sphere's box in the first (or the next) key pose.
  box still_box(std::size_t b, bool next) const;
  /// The capsules around the body over its window (the same for every
  /// start), or its sphere in its first (or next) key pose.
  sweep_chain chain(const mover& m) const;
  sweep_chain still_chain(std::size_t b, bool next) const;
  /// Certified over [f0, f1]: does the pair come closer than the clearance
  /// (outside its exemptions)?
  verdict certify(std::size_t a, const mover& ma, std::size_t b, const mover& mb, double f0, double f1);
  bool apart(std::size_t a, const rigidd& xa, std::size_t b, const rigidd& xb, double gap) const {
    return shapes_.apart(a, xa, b, xb, gap);
  }
  double distance(std::size_t a, const rigidd& xa, std::size_t b, const rigidd& xb) const {
    return shapes_.distance(a, xa, b, xb);
  }
  bool exempt_first(std::size_t a, std::size_t b) const { return first_.count(key_of(a, b)) > 0; }
  bool exempt_next(std::size_t a, std::size_t b) const { return next_.count(key_of(a, b)) > 0; }
  /// Whether both bodies are in the same key pose at time f (there they
  /// are apart, or, exempt, exactly as deep as there: nothing to check).
  bool resting(const mover& ma, const mover& mb, double f) const {
    return (ma.at_first(f) && mb.at_first(f)) || (ma.at_next(f) && mb.at_next(f));
  }
  /// The exemptions that hold for pair (a, b) at time f: bit 0, the first
  /// key pose's (the pair is within the clearance there and a or b is still
  /// in it), bit 1, the next key pose's. Constant between the movers'
  /// window boundaries.
  int exemptions(std::size_t a, const mover& ma, std::size_t b, const mover& mb, double f) const {
    return ((ma.at_first(f) || mb.at_first(f)) && exempt_first(a, b) ? 1 : 0) |
           ((ma.at_next(f) || mb.at_next(f)) && exempt_next(a, b) ? 2 : 0);
  }
  /// Of an exempt pair in the poses xa and xb: 0 if it is no deeper than in
  /// a key pose of `exemptions` (that pose's escape slide, along one of the
  /// 26 directions, separates it by `loose`), 2 if it is deeper (every such
  /// slide leaves it closer than half the clearance), else 1 (unclear along
  /// the direction tried first: for the halves to decide).
  int deeper(std::size_t a, const rigidd& xa, std::size_t b, const rigidd& xb, int exemptions, double loose);
  const std::vector<std::pair<std::size_t, std::size_t>>& contacts(bool next) const {
    return next ? next_list_ : first_list_;
  }
  /// Body b kept in its first key pose.
  mover at_rest(std::size_t b) const {
    mover m{&tracks_[b], body_timing{}};
    m.t.freed = false;
    return m;
  }
  double clearance() const { return clearance_; }
  double radius(std::size_t b) const { return shapes_.radius(b); }

  /// The certified intervals, counted while `record` is set.
  bool record = false;
  std::size_t intervals = 0;

 private:
  static std::uint64_t key_of(std::size_t a, std::size_t b) {
    return (std::uint64_t(std::min(a, b)) << 32) | std::uint64_t(std::max(a, b));
  }
  void find_key_contacts(bool next);
  /// An exempt pair's escape in a key pose: `slide`, the least slide of the
  /// lower-numbered body along any of the 26 directions that takes it the
  /// clearance away from the other (to half the clearance), plus the
  /// clearance (how much deeper the pair may get); found on first need.
  /// `last`: the direction that last showed the pair no deeper.
  struct escape {
    double slide = -1;
    std::size_t last = 0;
  };
  escape& escape_of(std::size_t a, std::size_t b, bool next);
  verdict halve(std::size_t a, const mover& ma, std::size_t b, const mover& mb, double f0, double f1, int exempt);

  const motion_plan& plan_;
  const body_shapes& shapes_;
  double clearance_;
  const std::function<bool()>& cancelled_;
  std::vector<track> tracks_;
  std::vector<rigidd> first_poses_, next_poses_;  // each body's, at fractions 0 and 1
  std::unordered_set<std::uint64_t> first_, next_;
  std::unordered_map<std::uint64_t, escape> escapes_[2];
  std::vector<std::pair<std::size_t, std::size_t>> first_list_, next_list_;
};

}  // namespace posetween::scene
