#pragma once
// Matching, the second stage: each pose's vertices listed as START lists
// its own, so that vertex i of every pose is the same point of the body.
//
// Takes: START's scene and parts, and another pose's. Pairs each START part
// with a part of the pose (--match-parts: by name, by order, or by the
// least total travel among parts of the same shape), checks that paired
// parts are the same mesh (vertex count, and the same faces over their
// vertices), and gives the pose's positions and normals in START's vertex
// order, part by part. Refuses with an io_error naming the files (and the
// parts) that differ; a pose of one part is matched by vertex index as a
// whole.

#include <string>
#include <vector>

#include <posetween/scene/matching.hpp>
#include <posetween/scene/types.hpp>

namespace posetween::scene {

/// A pose's geometry in START's vertex order.
struct matched_pose {
  std::string path;
  std::vector<vec3d> positions;  // empty for START itself (match_start)
  std::vector<vec3d> normals;    // empty, or one per vertex
};


/// START itself as the first key: its path, with no copy of its vertices
/// (empty positions and normals stand for START's own, in the motion plan).
matched_pose match_start(const scene_data& start, const std::string& start_path);

/// `pose` matched to `start` by vertex index, as a whole.
matched_pose match_by_index(const scene_data& start, const std::string& start_path, scene_data&& pose,
                            const std::string& pose_path);

/// One side of a match: a file's scene and the parts chosen in it.
struct scene_parts {
  const scene_data& geometry;
  const std::vector<part>& parts;
  const std::string& path;
};

/// For each START part, the index of its partner among the pose's parts.
/// `tolerance` (absolute rms) decides which parts have the same shape for
/// `nearest`; `used` says which rule `automatic` chose ("name" or "order").
std::vector<std::size_t> pair_parts(const scene_parts& start, const scene_parts& pose, part_matching how,
                                    double tolerance, std::string& used);

/// A part's faces over its own vertices (0 = its first vertex): sizes, then
/// corners, so that two parts of the same mesh compare equal.
std::vector<std::uint32_t> local_faces(const mesh& m, const std::vector<std::size_t>& offsets, const part& p);

/// The pose's geometry in START's vertex order, through the pairs.
matched_pose match_parts(const scene_parts& start, const scene_parts& pose, const std::vector<std::size_t>& pairs);

}  // namespace posetween::scene
