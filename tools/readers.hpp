#pragma once
// Not for the other stages: the format families behind read_scene, and
// what they share.

#include <cstdint>
#include <string>

#include "formats.hpp"
#include "scene.hpp"

namespace tween::readers {

/// Throws io_error("PATH: WHY").
[[noreturn]] void fail(const std::string& path, const std::string& why);

/// OFF and STL through OpenMesh; `size` is the file's size in bytes.
scene read_openmesh(const std::string& path, mesh_format format, std::uint64_t size);
/// OBJ by the project's own reader (read_obj.cpp); safe to call for several
/// files at once.
scene read_obj(const std::string& path, std::uint64_t size);
/// PLY, ASCII or binary, by the project's own reader (read_ply.cpp); safe
/// to call for several files at once.
scene read_ply(const std::string& path, std::uint64_t size);
/// glTF and GLB through tinygltf: every triangle primitive of the default
/// scene, node world transforms applied, nodes depth first.
scene read_gltf(const std::string& path);

}  // namespace tween::readers
