#pragma once
// Matching by geometry for meshes in memory: the vertex correspondence of
// two poses listed in different orders, found from the shapes alone, as
// tween_cli --match geometry finds it (the same welding of different vertex
// counts, the same surface registration of re-meshed poses, the same
// errors and warnings).

#include <cstdint>
#include <string>
#include <vector>

#include <posetween/rigid.hpp>
#include <posetween/scene/matching.hpp>
#include <posetween/scene/types.hpp>

namespace posetween::scene {

struct vertex_match {
  /// The pose's vertex of each START vertex; empty when the vertex sets
  /// differ even after welding (registered by surface: see positions).
  std::vector<std::uint32_t> partner;
  /// The pose's vertices in START's order (by surface: START moved onto
  /// the pose's surface).
  std::vector<vec3d> positions;
  /// Proper rigid motions that fit (1 for a unique match).
  std::size_t symmetries = 1;
  posetween::rigidd transform;  ///< START -> the pose, over every pair
  double rms = 0, max_error = 0;  ///< of transform over the pairs
  std::vector<std::string> warnings, notes;
};

/// Matches `pose` to `start`. `tolerance` is relative to START's
/// bounding-box diagonal (tween_cli's --tolerance); `rule` says what a
/// symmetric shape gives. The names are what messages call the two.
/// Throws io_error naming them: no rigid motion fits (with the best rms
/// found), a mirror image, a scaled copy, a collinear or one-point shape, a
/// symmetric shape under symmetry_rule::error (with the count).
vertex_match match_vertices(const mesh& start, const mesh& pose, double tolerance, symmetry_rule rule,
                            const std::string& start_name = "START", const std::string& pose_name = "pose");

}  // namespace posetween::scene
