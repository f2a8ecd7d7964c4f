#pragma once
// The motion plan, the third stage: what moves how, frame by frame.
//
// Takes: START's mesh and parts, the key poses matched to it (key 0 is
// START itself), the frame of each key and how to move between them. Fits
// every part against START at every key (Horn's least squares,
// posetween::fit_rigid), gathers parts whose motions agree within the
// tolerance into rigid bodies (so that a sub-assembly never drifts apart),
// builds one path per body (posetween::make_path) about its own pivot, and
// gives, for any frame, each body's pose and every vertex position and
// normal. A body whose keys all equal START stays still, to the last bit.
// The fit's residual rides with the body: with d_j = X_j^-1(key j) - START
// at each vertex (key j pulled back into START's frame), a frame between
// keys i and i+1 at eased fraction e is X(t)(p + (1 - e) d_i + e d_{i+1});
// a key frame is that key's own vertices, exactly.
// Refuses (run_error, naming the files and parts): a key that cannot be
// fitted, a path that cannot be built; and, in check_rigidity, a part whose
// rms exceeds the tolerance (not a rigid motion of START).

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <posetween/fit.hpp>
#include <posetween/path.hpp>

#include "match/match.hpp"
#include "plan/node_motion.hpp"
#include "plan/timing.hpp"
#include <posetween/scene/motion.hpp>
#include <posetween/scene/report.hpp>
#include <posetween/scene/types.hpp>

namespace posetween::scene {

using rigidd = posetween::rigidd;

/// How the plan moves the bodies between their keys.
struct plan_settings {
  long frames = 2;                   ///< N: frame k is at time k
  std::vector<long> key_frames;      ///< the frame of each key: 0, ..., N - 1
  posetween::path_kind interp = posetween::path_kind::linear;
  posetween::motion motion = posetween::motion::decoupled;
  posetween::end_condition ends = posetween::end_condition::chord;
  posetween::easingd ease = posetween::easingd::linear();
  std::vector<int> turns;            ///< per segment, or empty
  std::optional<vec3d> pivot;        ///< nothing: the centroid of each body's START vertices
  double tolerance = 1e-4;           ///< largest rms, relative to START's bounding-box diagonal
  /// Every key's glTF nodes in START's order, when they share START's
  /// hierarchy (node_motion.hpp): then nodes move in their parents' frames.
  std::optional<std::vector<std::vector<scene_node>>> hierarchy;
  /// When each body moves (schedule.hpp); together: all over every segment.
  schedule_spec schedule;
};

/// One key pose of the whole scene.
struct plan_key {
  std::string path;
  long frame = 0;
  std::vector<vec3d> positions, normals;  // in START's vertex order; key 0's may be empty: START's own
};

/// A fit of one part or body at one key, and the residual it leaves: at
/// vertex v, d = X^-1(key) - START = rt (key[v] - xc) - (START[v] - pivot),
/// computed where it is needed rather than stored (it would be one more
/// copy of the mesh per key).
struct key_fit {
  posetween::fit_result<double> fit;  // START -> this key
  posetween::mat3<double> rt{1.0};    // the fit's rotation, transposed
  vec3d xc{0};                        // the fit's image of the body's pivot
  double largest_residual = 0;
};

/// Parts that move as one rigid body.
struct body {
  std::string name;
  std::vector<std::size_t> parts;          // indices into the plan's parts
  std::vector<std::uint32_t> vertices;     // into START's geometry, ascending
  vec3d pivot{0};
  std::vector<key_fit> keys;               // one per key; key 0 is the identity
  bool still = false;                      // every key equals START
  posetween::pose_path<double> path;
};

class motion_plan {
 public:
  /// Builds the plan; warnings about barely determined fits go to `warnings`.
  motion_plan(const mesh& start, std::vector<part> parts, std::vector<matched_pose> keys,
              const plan_settings& settings, std::vector<std::string>& warnings);

  const std::vector<plan_key>& keys() const { return keys_; }
  const mesh& start() const { return start_; }
  const std::vector<part>& parts() const { return parts_; }
  const std::vector<body>& bodies() const { return bodies_; }
  /// The fit of part p at key j (its own, before grouping).
  const posetween::fit_result<double>& part_fit(std::size_t p, std::size_t j) const { return part_fits_[p][j]; }
  /// The body that part p moves with.
  std::size_t body_of(std::size_t p) const { return body_of_[p]; }
  /// The body of each vertex of START.
  const std::vector<std::uint32_t>& vertex_bodies() const { return vertex_body_; }
  /// Throws run_error for the first part whose rms exceeds the tolerance.
  void check_rigidity() const;
  double diagonal() const { return diagonal_; }
  /// The absolute rms tolerance (settings.tolerance times the diagonal).
  double tolerance() const { return tolerance_; }

  /// Times each body's motion under settings.schedule (schedule.hpp;
  /// nothing for together), once the fits are checked. Warnings (parts not
  /// freed) go to `warnings`; throws usage_error or run_error.
  void schedule(const plan_settings& settings, const std::function<bool()>& cancelled,
                std::vector<std::string>& warnings);
  /// What the schedule did; nothing for together.
  const std::optional<schedule_record>& schedule_report() const { return schedule_; }

  /// Body b's pose at frame time k (START's coordinates to the world);
  /// k need not be whole.
  rigidd pose(std::size_t b, double k) const;
  /// True when nodes move in their parents' frames (node_motion.hpp).
  bool by_hierarchy() const { return tracks_.has_value(); }
  /// In hierarchy mode, the world motion of glTF node n at frame k.
  rigidd node_pose(std::size_t n, double k) const { return tracks_->world_motion(n, k); }
  /// Positions and normals of every vertex at frame time k (whole or
  /// not; at a key's frame, that key's own vertices).
  void frame(double k, std::vector<vec3d>& positions, std::vector<vec3d>& normals) const;

  /// Body b's vertex i (START vertex bodies()[b].vertices[i]) about its
  /// pivot.
  vec3d local_position(std::size_t b, std::size_t i) const {
    return start_.positions[bodies_[b].vertices[i]] - bodies_[b].pivot;
  }

  /// For glTF: body b's morph targets (one per key after the first; none
  /// when every residual of the body is below float resolution), target
  /// t's offset at the body's vertex i (key t + 1's residual), and the
  /// targets' weights at frame k. Computed where they are written, not
  /// held.
  std::size_t morph_target_count(std::size_t b) const;
  vec3d morph_target(std::size_t b, std::size_t t, std::size_t i) const {
    const body& bd = bodies_[b];
    return residual(bd.keys[t + 1], key_positions(t + 1), bd.vertices[i], local_position(b, i));
  }
  void morph_weights(std::size_t b, double k, std::vector<double>& weights) const;
  /// Without a schedule every body's weights are the same: body 0's.
  void morph_weights(double k, std::vector<double>& weights) const { morph_weights(0, k, weights); }

 private:
  /// The segment of frame k and its eased fraction; `key` is set when k is a key frame.
  struct place {
    std::size_t segment = 0;
    double e = 0;
    std::optional<std::size_t> key;
  };
  place locate(double k) const;
  /// Body b's own frame time at frame k under the schedule, and the
  /// offset of its lead-out or lead-in.
  struct timed {
    double k = 0;
    vec3d offset{0};
  };
  timed timed_at(std::size_t b, double k) const;
  void scheduled_frame(double k, std::vector<vec3d>& pos, std::vector<vec3d>& nrm) const;
  void fit_parts(std::vector<std::string>& warnings);
  void group_parts();
  void make_body(body& b, const plan_settings& settings);
  posetween::path_options<double> path_options(const plan_settings& settings) const;
  bool follow_hierarchy(const plan_settings& settings);
  void residuals(body& b, const std::vector<vec3d>& from);
  /// Key j's vertices (key 0 may come without its own copy: START's).
  const std::vector<vec3d>& key_positions(std::size_t j) const;
  /// The residual of a key (j > 0; `key` its vertices, key_positions(j))
  /// at vertex v of a body, whose START vertex about the pivot is `local`.
  static vec3d residual(const key_fit& k, const std::vector<vec3d>& key, std::uint32_t v, const vec3d& local) {
    return k.rt * (key[v] - k.xc) - local;
  }
  void body_frame(const body& b, const place& p, double k, std::vector<vec3d>& pos, std::vector<vec3d>& nrm) const;

  const mesh& start_;
  std::vector<part> parts_;
  std::vector<plan_key> keys_;
  posetween::easingd ease_;
  double diagonal_ = 0, tolerance_ = 0, relative_tolerance_ = 0;
  std::vector<std::vector<posetween::fit_result<double>>> part_fits_;  // [part][key]
  std::vector<std::size_t> body_of_;
  std::vector<std::uint32_t> vertex_body_;
  std::vector<body> bodies_;
  std::optional<node_tracks> tracks_;
  std::vector<std::vector<body_timing>> timings_;  // [segment][body]; empty: together
  std::optional<schedule_record> schedule_;
};

}  // namespace posetween::scene
