#pragma once
// What a pose file becomes: a scene, the data every later stage of tween_cli
// reads (matching, the motion plan, the writers). Pure data; no I/O.

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <glm/common.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <posetween/types.hpp>

#include <posetween/scene/errors.hpp>

namespace posetween::scene {

using vec3d = posetween::vec3<double>;

/// The geometry of a pose: vertices in file order, faces as polygons in file
/// order (face_sizes[f] vertex indices each, concatenated in face_indices).
/// normals and texcoords are empty or one per vertex.
struct mesh {
  std::vector<vec3d> positions;
  std::vector<vec3d> normals;
  std::vector<glm::dvec2> texcoords;
  /// Texture coordinates per face corner (one per face_indices entry), when
  /// the file has UV seams (OBJ 'vt' indices that differ from 'v' indices);
  /// empty otherwise. OBJ output keeps them; other formats use `texcoords`.
  std::vector<glm::dvec2> corner_texcoords;
  std::vector<std::uint32_t> face_sizes;
  std::vector<std::uint32_t> face_indices;
  /// glTF's point and line primitives (modes 0 to 3): the vertices drawn
  /// as points, and polylines (line_sizes[l] vertex indices each,
  /// concatenated in line_indices; a loop repeats its first vertex at the
  /// end). OBJ frames write them as 'p' and 'l'. (An OBJ START's own 'p'
  /// and 'l' stay in its lines: see scene_data.)
  std::vector<std::uint32_t> point_indices;
  std::vector<std::uint32_t> line_sizes, line_indices;
};

/// A named piece of a scene (a glTF mesh node, an OBJ 'o' block or 'g'
/// group, a connected component, or the whole file): its vertices and its
/// faces, as indices into the scene's geometry, ascending.
struct part {
  std::string name;
  std::vector<std::uint32_t> vertices;
  std::vector<std::uint32_t> faces;
  int node = -1;  ///< glTF: the index of the node that holds it
};

/// A glTF node as read (glTF files only), with its transforms.
struct scene_node {
  std::string name;
  int parent = -1;
  int mesh = -1;
  glm::dmat4 local{1.0}, world{1.0};
};

/// One pose file, read: its geometry, the parts it is made of (in file
/// order, covering every vertex), its node hierarchy (glTF), and what the
/// reader fixed up on the way.
struct scene_data {
  mesh geometry;
  std::vector<part> parts;
  std::vector<scene_node> nodes;
  std::vector<std::string> warnings;  // for the user, without the file name
  /// OBJ 'l' (line) and 'p' (point) elements: not read as geometry; OBJ
  /// frames of an OBJ START copy them with its other lines.
  std::size_t obj_lines = 0, obj_points = 0;
};

/// The offset of each face's first corner in face_indices (and the total at
/// the end: face f's corners are [offsets[f], offsets[f + 1])).
inline std::vector<std::size_t> face_offsets(const mesh& m) {
  std::vector<std::size_t> o(m.face_sizes.size() + 1, 0);
  for (std::size_t f = 0; f < m.face_sizes.size(); ++f) o[f + 1] = o[f] + m.face_sizes[f];
  return o;
}

/// The length of the diagonal of the points' bounding box.
inline double bbox_diagonal(const std::vector<vec3d>& p) {
  vec3d lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (const auto& v : p) {
    lo = glm::min(lo, v);
    hi = glm::max(hi, v);
  }
  return posetween::detail::norm(hi - lo);
}

/// The part that holds every vertex and face of `m`.
inline part whole_part(const mesh& m, std::string name) {
  part p;
  p.name = std::move(name);
  p.vertices.resize(m.positions.size());
  for (std::size_t i = 0; i < p.vertices.size(); ++i) p.vertices[i] = std::uint32_t(i);
  p.faces.resize(m.face_sizes.size());
  for (std::size_t f = 0; f < p.faces.size(); ++f) p.faces[f] = std::uint32_t(f);
  return p;
}

/// Calls f(a, b, c) with the vertex indices of every triangle of the fan
/// triangulation of each face (a polygon v0 v1 ... vk gives v0 vj vj+1), in
/// face order; faces of fewer than 3 vertices give none.
/// The same over faces given as sizes and indices (glTF's corners).
template <class F>
void for_each_triangle(const std::vector<std::uint32_t>& face_sizes, const std::vector<std::uint32_t>& face_indices, F&& f) {
  std::size_t k = 0;
  for (const std::uint32_t size : face_sizes) {
    for (std::uint32_t j = 1; j + 1 < size; ++j) f(face_indices[k], face_indices[k + j], face_indices[k + j + 1]);
    k += size;
  }
}
template <class F> void for_each_triangle(const mesh& m, F&& f) { for_each_triangle(m.face_sizes, m.face_indices, f); }

/// How many triangles for_each_triangle gives.
inline std::size_t triangle_count(const mesh& m) {
  std::size_t n = 0;
  for (const std::uint32_t size : m.face_sizes) n += size >= 3 ? size - 2 : 0;
  return n;
}

}  // namespace posetween::scene
