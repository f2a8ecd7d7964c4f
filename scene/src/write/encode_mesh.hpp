#pragma once
// The bytes of one frame as OBJ, OFF, PLY or STL (glTF: encode_gltf.hpp).

#include <string>
#include <vector>

#include "write/byte_sink.hpp"
#include "common/formats.hpp"
#include <posetween/scene/types.hpp>

namespace posetween::scene {

/// How numbers are written in text formats: 0 digits is the shortest text
/// that reads back as the same float (at least float precision); 1..17 is
/// that many significant digits.
struct number_format {
  int digits = 0;
};

/// The bytes of one frame in `format` (obj, off, ply or stl), with the
/// topology and attributes of `topology` and the given positions and
/// normals (normals may be empty), into `out` (finished). OBJ: positions,
/// one 'vt' per vertex (per corner with seams), normals, faces; OFF:
/// positions and faces; PLY: binary little-endian float positions, normals
/// and u v; STL: binary, polygons fan-triangulated.
void encode_mesh(byte_stream& out, mesh_format format, const mesh& topology, const std::vector<vec3d>& positions,
                 const std::vector<vec3d>& normals, number_format numbers);
/// The same, whole, in `out`.
inline void encode_mesh(std::string& out, mesh_format format, const mesh& topology, const std::vector<vec3d>& positions,
                        const std::vector<vec3d>& normals, number_format numbers) {
  byte_stream s(out, nullptr);
  encode_mesh(s, format, topology, positions, normals, numbers);
}

}  // namespace posetween::scene
