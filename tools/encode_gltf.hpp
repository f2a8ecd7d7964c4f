#pragma once
// The bytes of glTF 2.0 output: one static frame, or the mesh once with one
// animated node (translation and rotation keys, and morph-target weights
// for the fit's residuals).

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <posetween/quat.hpp>

#include "scene.hpp"

namespace tween {

/// How a mesh maps onto glTF vertices and triangles; build it once per run,
/// not per frame. glTF holds one UV per vertex: where the mesh has UV seams
/// (corner UVs that differ at a shared vertex), each distinct (vertex, UV)
/// pair becomes a glTF vertex, `source[i]` being the mesh vertex of glTF
/// vertex i; without seams the vertices are the mesh's own.
struct gltf_layout {
  std::vector<std::uint32_t> source;     // empty: glTF vertex i is mesh vertex i
  std::vector<glm::dvec2> texcoords;     // one per glTF vertex, or empty
  std::vector<std::uint32_t> triangles;  // 3 glTF vertex indices each (fan triangulation)

  /// Per-vertex data of the mesh, per glTF vertex: `values` itself without
  /// seams, else gathered into `buffer`.
  template <class V>
  const std::vector<V>& take(const std::vector<V>& values, std::vector<V>& buffer) const {
    if (source.empty() || values.empty()) return values;
    buffer.clear();
    buffer.reserve(source.size());
    for (const std::uint32_t i : source) buffer.push_back(values[i]);
    return buffer;
  }
};
gltf_layout make_gltf_layout(const mesh& m);

/// A static glTF of one frame (binary: GLB; else .gltf with the buffer
/// embedded as a data URI).
void encode_gltf_frame(std::string& out, bool binary, const gltf_layout& layout,
                       const std::vector<vec3d>& positions, const std::vector<vec3d>& normals);

/// The keys of an animated node: one per frame.
struct node_keys {
  std::vector<double> times;                      // seconds, increasing
  std::vector<vec3d> translations;                // node translation per key
  std::vector<posetween::quat<double>> rotations;  // node rotation per key (unit)
  /// Morph target weights: one per target per key, key after key (empty
  /// without targets).
  std::vector<double> weights;
};

/// One animated node of an animated glTF: its mesh stored once in the
/// node's local frame, its keys (one per frame), and its morph targets
/// (POSITION offsets in the local frame, one per entry of `displacements`,
/// weighted by keys.weights).
struct animated_node {
  std::string name;
  gltf_layout layout;
  std::vector<vec3d> local_positions, local_normals;
  std::vector<std::vector<vec3d>> displacements;
  node_keys keys;  // times: the same for every node
};

/// An animated glTF: one mesh and one node per entry, each node's
/// translation and rotation (and weights) following its keys with LINEAR
/// samplers, all sharing one time accessor. Consumes the nodes' arrays as
/// it goes (their keys stay).
void encode_gltf_animation(std::string& out, bool binary, std::vector<animated_node>&& nodes);

}  // namespace tween
