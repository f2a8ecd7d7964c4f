#pragma once
// What a pose file becomes: a scene, the data every later stage of tween_cli
// reads (matching, the motion plan, the writers). Pure data; no I/O.

#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <posetween/types.hpp>

#include "errors.hpp"

namespace tween {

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
};

/// A named piece of a scene: a contiguous range of its vertices and faces
/// (a glTF mesh node; the whole file for single-mesh formats).
struct part {
  std::string name;
  std::uint32_t first_vertex = 0, vertex_count = 0;
  std::uint32_t first_face = 0, face_count = 0;
};

/// One pose file, read: its geometry, the parts it is made of (in file
/// order, covering every vertex), and what the reader fixed up on the way.
struct scene {
  mesh geometry;
  std::vector<part> parts;
  std::vector<std::string> warnings;  // for the user, without the file name
};

/// Calls f(a, b, c) with the vertex indices of every triangle of the fan
/// triangulation of each face (a polygon v0 v1 ... vk gives v0 vj vj+1), in
/// face order; faces of fewer than 3 vertices give none.
template <class F> void for_each_triangle(const mesh& m, F&& f) {
  std::size_t k = 0;
  for (const std::uint32_t size : m.face_sizes) {
    for (std::uint32_t j = 1; j + 1 < size; ++j)
      f(m.face_indices[k], m.face_indices[k + j], m.face_indices[k + j + 1]);
    k += size;
  }
}

}  // namespace tween
