#include "common/formats.hpp"

#include <cctype>
#include <filesystem>

#include "common/files.hpp"

namespace posetween::scene {

namespace {
std::string extension_of(const std::string& path) {
  std::string ext = files::text_of(files::path_of(path).extension());
  for (auto& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}
}  // namespace

bool is_page(const std::string& path) {
  const std::string ext = extension_of(path);
  return ext == ".html" || ext == ".htm";
}

std::optional<mesh_format> format_of(const std::string& path) {
  const std::string ext = extension_of(path);
  if (ext == ".obj") return mesh_format::obj;
  if (ext == ".off") return mesh_format::off;
  if (ext == ".ply") return mesh_format::ply;
  if (ext == ".stl") return mesh_format::stl;
  if (ext == ".glb") return mesh_format::glb;
  if (ext == ".gltf") return mesh_format::gltf;
  return std::nullopt;
}

const char* name_of(mesh_format f) {
  switch (f) {
    case mesh_format::obj: return "OBJ";
    case mesh_format::off: return "OFF";
    case mesh_format::ply: return "PLY";
    case mesh_format::stl: return "STL";
    case mesh_format::glb: return "GLB";
    case mesh_format::gltf: return "glTF";
  }
  return "?";
}

}  // namespace posetween::scene
