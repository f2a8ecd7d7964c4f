#pragma once
// Not for the other stages: the format families behind read_scene, and
// what they share.

#include <cstdint>
#include <string>

#include "common/formats.hpp"
#include <posetween/scene/types.hpp>

namespace posetween::scene::readers {

/// Throws io_error("PATH: WHY").
[[noreturn]] void fail(const std::string& path, const std::string& why);

/// The size of a regular file that exists and can be opened for reading;
/// refuses anything else (missing, a directory, a FIFO, a device, a
/// socket) without opening it, so that nothing blocks.
std::uint64_t regular_file_size(const std::string& path);
/// The first `size` bytes of the file, read once; refuses a file that has
/// shrunk below `size` meanwhile (one that has grown is read to `size`).
std::string read_bytes(const std::string& path, std::uint64_t size);

/// OFF and STL through OpenMesh; `size` is the file's size in bytes.
scene_data read_openmesh(const std::string& path, mesh_format format, std::uint64_t size);
/// OBJ by the project's own reader (read_obj.cpp); safe to call for several
/// files at once.
scene_data read_obj(const std::string& path, std::uint64_t size);
/// PLY, ASCII or binary, by the project's own reader (read_ply.cpp); safe
/// to call for several files at once.
scene_data read_ply(const std::string& path, std::uint64_t size);
/// glTF and GLB through tinygltf: every triangle primitive of the default
/// scene, node world transforms applied, nodes depth first.
scene_data read_gltf(const std::string& path, std::uint64_t size);

}  // namespace posetween::scene::readers
