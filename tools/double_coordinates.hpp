#pragma once
// The coordinates of text formats parsed again in double: OpenMesh rounds
// OBJ and OFF coordinates to float. Also the counts and words OpenMesh
// passes over in silence.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "scene.hpp"

namespace tween {

/// The 'v' lines of an OBJ file in double (NaN for an unreadable
/// coordinate), and the number of its 'f' lines.
struct obj_scan {
  std::vector<vec3d> vertices;
  std::uint64_t faces = 0;
};
obj_scan scan_obj(const std::string& path);

/// The first `count` vertices of an ASCII OFF file, in double.
std::vector<vec3d> scan_off(const std::string& path, std::uint64_t count);

/// The first word of the file that spells a non-finite number ("nan",
/// "-inf", "infinity", ...), if any.
std::optional<std::string> non_finite_word(const std::string& path);

}  // namespace tween
