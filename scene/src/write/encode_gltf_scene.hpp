#pragma once
// The animated glTF of a glTF scene: START's own document (meshes,
// materials, textures and images byte for byte, samplers, cameras, node
// names, hierarchy, extras and extensions) plus one animation with a
// translation and a rotation channel per node that moves, in its parent's
// frame, one key per frame, all channels sharing one time accessor.

#include <string>
#include <vector>

#include <posetween/rigid.hpp>

#include "write/byte_sink.hpp"
#include <posetween/scene/types.hpp>

namespace posetween::scene {

/// The world motion of each node of START at each written frame: motions[n]
/// is empty for a node that is not a moving part (it keeps its local
/// transform and follows its parent), else one rigid motion per frame
/// (applied after the node's START world transform).
struct scene_motion {
  std::vector<double> times;                             // seconds, one per frame
  std::vector<std::vector<posetween::rigidd>> motions;  // [node][frame]
  unsigned workers = 1;                                  // threads for the tracks
};

/// The bytes of START's document (read again from `start_path`) with the
/// animation added, to `put`, to be written at `output_path` (relative URIs are
/// rewritten to resolve from there). `self_contained` (a GLB only, for the
/// viewer's page): the buffers and images START names as files beside it
/// are put in the BIN chunk instead, so that the GLB needs no other file.
/// Throws io_error naming the file; a node whose motion has no
/// translation-rotation form in its parent's frame (a parent with
/// non-uniform scale) is an error naming it.
void encode_gltf_scene(const byte_sink& put, bool binary, const std::string& start_path, const std::vector<scene_node>& nodes,
                       const scene_motion& motion, const std::string& output_path, bool self_contained = false);

}  // namespace posetween::scene
