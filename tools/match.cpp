#include "match.hpp"

#include <algorithm>

namespace tween {
namespace {

/// The first face where two meshes differ (in size or vertices).
std::size_t first_different_face(const mesh& a, const mesh& b) {
  std::size_t f = 0, k = 0;
  for (; f < std::min(a.face_sizes.size(), b.face_sizes.size()); ++f) {
    if (a.face_sizes[f] != b.face_sizes[f] ||
        !std::equal(a.face_indices.begin() + long(k), a.face_indices.begin() + long(k + a.face_sizes[f]),
                    b.face_indices.begin() + long(k)))
      break;
    k += a.face_sizes[f];
  }
  return f;
}

}  // namespace

matched_pose match_start(const scene& start, const std::string& start_path) {
  return {start_path, start.geometry.positions, start.geometry.normals};
}

matched_pose match_by_index(const scene& start, const std::string& start_path, scene&& pose,
                            const std::string& pose_path) {
  const mesh& a = start.geometry;
  mesh& b = pose.geometry;
  if (a.positions.size() != b.positions.size())
    throw io_error(pose_path + ": has " + std::to_string(b.positions.size()) + " vertices, " + start_path +
                   " has " + std::to_string(a.positions.size()) + ": the poses must be the same mesh");
  if (a.face_sizes != b.face_sizes || a.face_indices != b.face_indices)
    throw io_error(pose_path + ": its faces differ from " + start_path + "'s (" +
                   std::to_string(b.face_sizes.size()) + " vs " + std::to_string(a.face_sizes.size()) +
                   " faces, first difference at face " + std::to_string(first_different_face(a, b)) +
                   "): the poses must be the same mesh");
  return {pose_path, std::move(b.positions), std::move(b.normals)};
}

}  // namespace tween
