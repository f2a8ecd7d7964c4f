// read_scene: the file checks every format shares, the dispatch to a format
// family, and the validation of what it read.

#include "read_scene.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "readers.hpp"

namespace tween {
namespace readers {

void fail(const std::string& path, const std::string& why) { throw io_error(path + ": " + why); }

}  // namespace readers

namespace {

namespace fs = std::filesystem;
using readers::fail;

/// The file's format and size, or a refusal: missing, a directory,
/// unsupported, unreadable or empty.
std::pair<mesh_format, std::uint64_t> check_file(const std::string& path) {
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (ec || !fs::exists(status)) fail(path, "no such file");
  if (fs::is_directory(status)) fail(path, "is a directory, not a mesh file");
  const auto format = format_of(path);
  if (!format)
    fail(path, "unsupported format '" + fs::path(path).extension().string() +
                   "' (supported: .obj .off .ply .stl .gltf .glb)");
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) fail(path, std::string("cannot open: ") + std::strerror(errno));
  }
  const std::uint64_t size = fs::file_size(path, ec);
  if (ec) fail(path, "cannot read its size: " + ec.message());
  if (size == 0) fail(path, "empty file");
  return {*format, size};
}

/// What every reader's result must satisfy.
void validate(const std::string& path, mesh_format format, scene& s) {
  mesh& m = s.geometry;
  if (m.positions.empty()) fail(path, std::string("no vertices (empty, or not a valid ") + name_of(format) + " file)");
  for (std::size_t i = 0; i < m.positions.size(); ++i)
    if (!posetween::detail::finite(m.positions[i]))
      fail(path, "vertex " + std::to_string(i) + " has a non-finite coordinate");
  for (const std::uint32_t i : m.face_indices)
    if (i >= m.positions.size()) fail(path, "a face refers to vertex " + std::to_string(i) + ", past the last vertex");
  // Normals that are not finite would poison every frame: drop them.
  for (const auto& n : m.normals)
    if (!posetween::detail::finite(n)) {
      m.normals.clear();
      s.warnings.push_back("non-finite normals were dropped");
      break;
    }
}

}  // namespace

scene read_scene(const std::string& path) {
  const auto [format, size] = check_file(path);
  scene s = is_gltf(format)               ? readers::read_gltf(path)
            : format == mesh_format::ply ? readers::read_ply(path, size)
            : format == mesh_format::obj ? readers::read_obj(path, size)
                                         : readers::read_openmesh(path, format, size);
  validate(path, format, s);
  return s;
}

}  // namespace tween
