#pragma once
// Reading, the first stage: a pose file becomes a scene.
//
// Takes: a path. Gives: its scene (geometry in file order, parts, reader
// warnings). Refuses, with an io_error that names the file and the reason:
// a missing, unreadable, empty or non-regular file, an unsupported
// extension, a header whose counts the file cannot hold, a truncated or
// corrupt body, a file with no vertices, a non-finite coordinate, a face
// that points past the last vertex. OBJ and PLY are read by the project's
// own readers (read_obj.cpp, read_ply.cpp, the PLY header checked first by
// header_checks.cpp), OFF and STL through OpenMesh (read_openmesh.cpp, with
// header_checks.cpp in front of it and double_coordinates.cpp after it),
// glTF and GLB through tinygltf (read_gltf.cpp).

#include <string>

#include <posetween/scene/types.hpp>

namespace posetween::scene {

scene_data read_scene(const std::string& path);

}  // namespace posetween::scene
