#pragma once
// Checks of a file's header against the file's size, made before OpenMesh
// sees the file: OpenMesh reserves memory on the header's word and reads
// garbage as an empty mesh. Each throws io_error naming the file.

#include <cstdint>
#include <optional>
#include <string>

namespace posetween::scene {

/// The element counts a header promises.
struct declared_counts {
  std::optional<std::uint64_t> vertices, faces;
};

/// PLY: the magic, 'end_header', every element count parsed, and the bytes
/// the declared elements need at the least (binary sizes, or two characters
/// a property in ASCII) against the file's size.
declared_counts check_ply_header(const std::string& path, std::uint64_t size);
/// ASCII OFF: the magic and the counts, against the bytes they need.
declared_counts check_off_header(const std::string& path, std::uint64_t size);
/// STL: binary files must be exactly 84 + 50 n bytes for their n triangles.
void check_stl(const std::string& path, std::uint64_t size);

/// The first `max` bytes of a file (fewer if it is shorter).
std::string head_of(const std::string& path, std::size_t max);

}  // namespace posetween::scene
