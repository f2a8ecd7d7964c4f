#pragma once
// The file formats tween_cli reads and writes, told apart by extension.

#include <optional>
#include <string>

namespace posetween::scene {

enum class mesh_format { obj, off, ply, stl, glb, gltf };

/// The format of a path by its extension (case-insensitive), if supported.
std::optional<mesh_format> format_of(const std::string& path);
/// True for .html and .htm (case-insensitive): the viewer's page, an output only.
bool is_page(const std::string& path);
/// "OBJ", "PLY", ... for messages.
const char* name_of(mesh_format f);
/// True for .glb and .gltf.
inline bool is_gltf(mesh_format f) { return f == mesh_format::glb || f == mesh_format::gltf; }

}  // namespace posetween::scene
