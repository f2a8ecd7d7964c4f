#pragma once
// The motion plan's hierarchy mode: when every key has START's node
// hierarchy (glTF files whose nodes match by name or order, with the same
// parents and meshes), each node whose local transform changes is moved in
// its parent's frame, from START's local transform A to key j's B_j by the
// motions M_j = B_j A^-1 (a path through them, as for a body), about the
// centroid of the geometry it carries (its own mesh and its descendants'
// at START, in its parent's frame). World = parent's world x local at
// every frame, so children stay attached to their parents. A node whose
// scale changes is refused (not a rigid motion).

#include <optional>
#include <string>
#include <vector>

#include <posetween/path.hpp>

#include <posetween/scene/types.hpp>

namespace posetween::scene {

/// The keys' nodes in START's node order, if every key shares START's
/// hierarchy and START's nodes carry no uneven scale (so that every world
/// motion is rigid); nothing otherwise.
std::optional<std::vector<std::vector<scene_node>>> shared_hierarchy(
    const std::vector<scene_node>& start, const std::vector<std::vector<scene_node>>& keys);

class node_tracks {
 public:
  /// `nodes[j]` is key j's nodes (key 0: START's), `times[j]` its frame;
  /// `geometry` START's vertices and parts (for the pivots); `base` the
  /// path options (kind, ease, turns, ...). Throws run_error naming the
  /// node and the file for a scale change or a path that cannot be built.
  node_tracks(const std::vector<std::vector<scene_node>>& nodes, const std::vector<std::string>& paths,
              const std::vector<double>& times, const std::vector<part>& parts, const std::vector<vec3d>& geometry,
              const posetween::path_options<double>& base);

  /// The world motion of node n at time t: W_n(t) W_n(0)^-1.
  posetween::rigidd world_motion(std::size_t n, double t) const;
  /// The world motion of node n at key j, from the files themselves.
  posetween::rigidd key_motion(std::size_t n, std::size_t j) const;

 private:
  struct track {
    int parent = -1;
    glm::dmat4 local0{1.0}, world0{1.0};
    bool still = true;
    posetween::pose_path<double> path;  // M(t), in the parent's frame
    std::vector<posetween::rigidd> keys;  // M_j
  };
  glm::dmat4 world(std::size_t n, double t) const;
  std::vector<track> tracks_;
};

}  // namespace posetween::scene
