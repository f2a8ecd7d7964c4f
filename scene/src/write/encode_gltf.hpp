#pragma once
// The bytes of glTF 2.0 output: one static frame, or the mesh once with one
// animated node (translation and rotation keys, and morph-target weights
// for the fit's residuals).

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <posetween/quat.hpp>

#include "write/byte_sink.hpp"
#include <posetween/scene/types.hpp>

namespace posetween::scene {

/// How a mesh maps onto glTF vertices and triangles; build it once per run,
/// not per frame. glTF holds one UV per vertex: where the mesh has UV seams
/// (corner UVs that differ at a shared vertex), each distinct (vertex, UV)
/// pair becomes a glTF vertex, `source[i]` being the mesh vertex of glTF
/// vertex i; without seams the vertices are the mesh's own. The triangles
/// are the fan triangulation of the mesh's faces, over `corners` (with
/// seams) or the mesh's own face indices, made as they are written.
struct gltf_layout {
  std::vector<std::uint32_t> source;     // empty: glTF vertex i is mesh vertex i
  std::vector<glm::dvec2> texcoords;     // one per glTF vertex, or empty
  std::vector<std::uint32_t> corners;    // with seams: the glTF vertex of each face corner

  std::size_t vertex_count(const mesh& m) const { return source.empty() ? m.positions.size() : source.size(); }
  /// The mesh vertex of glTF vertex i.
  std::uint32_t mesh_vertex(std::size_t i) const { return source.empty() ? std::uint32_t(i) : source[i]; }
};
gltf_layout make_gltf_layout(const mesh& m);

/// A static glTF of one frame of `topology` (its faces; binary: GLB, else
/// .gltf with the buffer embedded as a data URI), to `put` in pieces.
/// `path` names the file in errors.
void encode_gltf_frame(const byte_sink& put, bool binary, const std::string& path, const mesh& topology,
                       const gltf_layout& layout, const std::vector<vec3d>& positions, const std::vector<vec3d>& normals);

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
/// (POSITION offsets in the local frame, weighted by keys.weights). The
/// vertices are computed as they are written into the file's buffer, not
/// held: for a mesh of ten million vertices each array of doubles would
/// take 240 MB.
struct animated_node {
  std::string name;
  std::shared_ptr<const mesh> own;  // with several bodies, the body's own submesh (else null)
  const mesh* topology = nullptr;   // the faces and normals (START's orientation): *own, or START
  gltf_layout layout;               // over *topology
  std::function<vec3d(std::size_t)> local_position;  // of mesh vertex i, in the node's frame
  std::size_t morph_targets = 0;
  std::function<vec3d(std::size_t, std::size_t)> displacement;  // of target t at mesh vertex i
  node_keys keys;  // times: the same for every node
};

/// An animated glTF: one mesh and one node per entry, each node's
/// translation and rotation (and weights) following its keys with LINEAR
/// samplers, all sharing one time accessor; to `put` in pieces. `path`
/// names the file in errors.
void encode_gltf_animation(const byte_sink& put, bool binary, const std::string& path,
                           const std::vector<animated_node>& nodes);

}  // namespace posetween::scene
