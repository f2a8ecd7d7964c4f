#pragma once
// Matching by geometry (--match geometry): the vertex correspondence of two
// poses of the same vertex set listed in different orders, found from the
// shapes alone, exactly and deterministically, with the symmetric case
// reported instead of guessed.
//
// Method: posetween::match_rigid (include/posetween/match_rigid.hpp), a
// congruence test through a kd-tree (nanoflann); this stage turns its
// statuses into messages.
// Different vertex counts (STL's three vertices per triangle, UV seams):
// both sides are welded (vertices within what the input's precision can
// blur), the distinct points matched, and each START vertex given the first
// END vertex of its partner's cluster.
// Vertex sets that differ even after welding (quads against triangles, a
// re-meshed export): the motion from the surfaces (posetween::
// match_surfaces: area-weighted moments, then point-to-plane ICP against
// END's triangles); START's vertices are moved rigidly and land on END's
// surface within the reported rms and max distance.
// Refuses (io_error naming the files): surfaces that do not fit, a scaled copy ("scaled by s"), a
// mirror image, a collinear or one-point shape, no fit (the best share of
// vertices matched), and a symmetric shape unless `smallest` is asked for.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <posetween/rigid.hpp>

#include "match/match.hpp"
#include <posetween/scene/types.hpp>

namespace posetween::scene {

struct geometry_options {
  double tolerance = 0;   ///< absolute: how far a moved START vertex may be from its END vertex
  bool smallest = false;  ///< of several symmetries, take the one that turns least (else: an error)
  std::size_t max_hypotheses = 200000;
};

struct geometry_match {
  std::vector<std::uint32_t> partner;  ///< END vertex of each START vertex
  std::size_t symmetries = 0;          ///< proper rigid motions that fit
  posetween::rigidd transform;         ///< START -> END, refitted over all pairs
  /// When the vertex counts differed: the distinct points (START, END) that
  /// welding left.
  std::optional<std::pair<std::size_t, std::size_t>> welded;
  /// When even the welded vertex sets differ (a re-meshed surface): no
  /// partners; `transform` registered from the surfaces, and how far
  /// START's vertices land from END's surface (rms, max).
  std::optional<std::pair<double, double>> surface;
};

geometry_match match_geometry(const mesh& start, const std::string& start_path, const mesh& pose,
                              const std::string& pose_path, const geometry_options& options);

/// `pose` in START's vertex order, through match_geometry; warnings (a
/// symmetry resolved by `smallest`) go to `warnings`, what was done (a
/// weld) to `notes`.
matched_pose match_by_geometry(const scene_data& start, const std::string& start_path, scene_data&& pose,
                               const std::string& pose_path, const geometry_options& options,
                               std::vector<std::string>& warnings, std::vector<std::string>& notes,
                               geometry_match* found = nullptr);

/// A scene of parts in START's vertex order, each pair of parts (paired by
/// name or order, pair_parts) matched by geometry on its own.
matched_pose match_parts_by_geometry(const scene_parts& start, const scene_parts& pose, const std::vector<std::size_t>& pairs,
                                     const geometry_options& options, std::vector<std::string>& warnings,
                                     std::vector<std::string>& notes);

}  // namespace posetween::scene
