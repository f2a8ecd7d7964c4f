#pragma once
// Matching, the second stage: each pose's vertices listed as START lists
// its own, so that vertex i of every pose is the same point of the body.
//
// Takes: START's scene and another pose's. Gives: that pose's positions and
// normals in START's vertex order. Today by index: the two must be the
// same mesh (the same vertex count and the same faces in the same order);
// anything else is an io_error naming the pose's file and the first
// difference.

#include <string>
#include <vector>

#include "scene.hpp"

namespace tween {

/// A pose's geometry in START's vertex order.
struct matched_pose {
  std::string path;
  std::vector<vec3d> positions;
  std::vector<vec3d> normals;  // empty, or one per vertex
};

/// START itself as the first key.
matched_pose match_start(const scene& start, const std::string& start_path);

/// `pose` matched to `start` by vertex index.
matched_pose match_by_index(const scene& start, const std::string& start_path, scene&& pose,
                            const std::string& pose_path);

}  // namespace tween
