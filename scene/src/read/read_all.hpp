#pragma once
// The read stage for a job: every pose file read into a scene.

#include <future>
#include <string>
#include <vector>

#include <posetween/scene/types.hpp>

namespace posetween::scene {

/// Every path's scene, read at the same time when their readers allow it
/// (OBJ, PLY and glTF up to 256 MB in all; OpenMesh's readers share state,
/// so OFF and STL are read one after the other). get() throws the reader's
/// error; ask in order for the errors to come out in input order.
std::vector<std::future<scene_data>> read_scenes(const std::vector<std::string>& paths);

}  // namespace posetween::scene
