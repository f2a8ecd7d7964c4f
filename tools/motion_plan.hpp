#pragma once
// The motion plan, the third stage: what moves how, frame by frame.
//
// Takes: START's mesh, the key poses matched to it (key 0 is START itself),
// the frame of each key and how to move between them. Fits every key
// against START (Horn's least squares, posetween::fit_rigid), builds the
// path through the fitted poses (posetween::make_path), and gives, for any
// frame: the body's pose, every vertex position and normal. The fit's
// residual rides with the body: with d_j = X_j^-1(key j) - START at each
// vertex (key j pulled back into START's frame), a frame between keys i and
// i+1 at eased fraction e is X(t)(p + (1 - e) d_i + e d_{i+1}); a key frame
// is that key's own vertices, exactly. An animated glTF reproduces this
// with one morph target d_j per key after the first.
// Refuses (run_error, naming the files): a key that cannot be fitted, a
// path that cannot be built; and, in check_rigidity, a key whose rms
// exceeds the tolerance (not a rigid motion of START).

#include <optional>
#include <string>
#include <vector>

#include <posetween/fit.hpp>
#include <posetween/path.hpp>

#include "match.hpp"
#include "scene.hpp"

namespace tween {

using rigidd = posetween::rigidd;

/// How the plan moves the body between its keys.
struct plan_settings {
  long frames = 2;                   ///< N: frame k is at time k
  std::vector<long> key_frames;      ///< the frame of each key: 0, ..., N - 1
  posetween::path_kind interp = posetween::path_kind::linear;
  posetween::motion motion = posetween::motion::decoupled;
  posetween::end_condition ends = posetween::end_condition::chord;
  posetween::easingd ease = posetween::easingd::linear();
  std::vector<int> turns;            ///< per segment, or empty
  std::optional<vec3d> pivot;        ///< nothing: the centroid of START's vertices
  double tolerance = 1e-4;           ///< largest rms, relative to START's bounding-box diagonal
};

/// One key pose, fitted against START.
struct plan_key {
  std::string path;
  long frame = 0;
  posetween::fit_result<double> fit;  // START -> this key
  std::vector<vec3d> positions, normals;
  std::vector<vec3d> residual;        // d = X^-1(key) - START, in START's frame
  double largest_residual = 0;
};

class motion_plan {
 public:
  /// Builds the plan; warnings about barely determined fits go to `warnings`.
  motion_plan(const mesh& start, std::vector<matched_pose> keys, const plan_settings& settings,
              std::vector<std::string>& warnings);

  const std::vector<plan_key>& keys() const { return keys_; }
  /// Throws run_error for the first key whose rms exceeds the tolerance.
  void check_rigidity() const;
  const vec3d& pivot() const { return pivot_; }
  double diagonal() const { return diagonal_; }
  /// The absolute rms tolerance (settings.tolerance times the diagonal).
  double tolerance() const { return tolerance_; }

  /// The body's pose at frame k (START's coordinates to the world).
  rigidd pose(long k) const { return path_.at(double(k)); }
  /// Positions and normals of every vertex at frame k.
  void frame(long k, std::vector<vec3d>& positions, std::vector<vec3d>& normals) const;

  /// For glTF: START's vertices relative to the pivot (the mesh of the
  /// animated node), the morph targets (one residual per key after the
  /// first; none when every residual is below float resolution) and their
  /// weights at frame k.
  const std::vector<vec3d>& local() const { return local_; }
  std::vector<std::vector<vec3d>> morph_targets() const;
  void morph_weights(long k, std::vector<double>& weights) const;

 private:
  /// The segment of frame k and its eased fraction; `key` is set when k is a key frame.
  struct place {
    std::size_t segment = 0;
    double e = 0;
    std::optional<std::size_t> key;
  };
  place locate(long k) const;
  void fit_keys(std::vector<std::string>& warnings);
  void build_path(const plan_settings& settings);

  const mesh& start_;
  std::vector<plan_key> keys_;
  posetween::easingd ease_;
  vec3d pivot_{0};
  double diagonal_ = 0, tolerance_ = 0, relative_tolerance_ = 0;
  std::vector<vec3d> local_;  // p - pivot
  posetween::pose_path<double> path_;
};

}  // namespace tween
