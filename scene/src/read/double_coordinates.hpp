#pragma once
// The coordinates of OFF text parsed again in double (OpenMesh rounds them
// to float), the words OpenMesh passes over in silence, and what the OBJ
// reader gathers for the parts.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <posetween/scene/types.hpp>

namespace posetween::scene {

/// An 'o' (object) or 'g' (group) line of an OBJ file: its name and the
/// number of 'v' lines before it.
struct obj_block {
  char kind = 'o';
  std::string name;
  std::uint64_t first_vertex = 0;
};

/// The 'v' lines of an OBJ file in double, the number of its faces, and its
/// 'o' and 'g' lines (read_obj.cpp fills it as it reads).
struct obj_scan {
  std::vector<vec3d> vertices;
  std::uint64_t faces = 0;
  std::vector<obj_block> blocks;
};

/// The first `count` vertices of an ASCII OFF file, in double.
std::vector<vec3d> scan_off(const std::string& path, std::uint64_t count);

/// The first word of the file that spells a non-finite number ("nan",
/// "-inf", "infinity", ...), if any.
std::optional<std::string> non_finite_word(const std::string& path);

}  // namespace posetween::scene
