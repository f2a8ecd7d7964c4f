#pragma once
// Reading and writing the meshes of tween_cli: OBJ, OFF, PLY and STL through
// OpenMesh; glTF/GLB through tinygltf (gltf_io.hpp). No maths beyond
// format conversion lives here.

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/vec2.hpp>
#include <posetween/types.hpp>

namespace tween {

using vec3d = posetween::vec3<double>;

/// A failure to read or write a file; the message names the file and the
/// reason ("start.obj: no vertices").
struct io_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// One pose of a mesh, as read: vertices in file order, faces as polygons
/// in file order (face_sizes[f] vertex indices each, concatenated in
/// face_indices). normals and texcoords are empty or one per vertex.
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
  std::vector<std::string> warnings;  // things the reader fixed up, for the user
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

enum class mesh_format { obj, off, ply, stl, glb, gltf };

/// The format of a path by its extension (case-insensitive), if supported.
std::optional<mesh_format> format_of(const std::string& path);
const char* name_of(mesh_format f);

/// Reads a pose mesh; throws io_error naming the file on any failure:
/// missing or unreadable file, unsupported format, a file that OpenMesh
/// reads as empty or only partly (truncated), counts in a header that the
/// file's size cannot hold, non-finite coordinates.
mesh read_mesh(const std::string& path);

/// How numbers are written in text formats: 0 digits is the shortest text
/// that reads back as the same float (at least float precision); 1..17 is
/// that many significant digits.
struct number_format {
  int digits = 0;
};

/// The bytes of one frame in `format` (obj, off, ply or stl), with the
/// topology and attributes of `topology` and the given positions and
/// normals (normals may be empty).
void encode_mesh(std::string& out, mesh_format format, const mesh& topology,
                 const std::vector<vec3d>& positions, const std::vector<vec3d>& normals,
                 number_format numbers);

}  // namespace tween
