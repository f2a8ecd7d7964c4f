#pragma once
// Which parts of a scene move on their own (--parts).
//
// Takes: a scene and the mode. Gives: its parts, each a set of vertices and
// faces: `whole`, one part (the body as a whole, as with two poses of one
// mesh); `auto`, the file's own parts (glTF mesh nodes, OBJ objects or
// groups) when it has more than one, else the whole; `components`, the
// connected components of the faces, through shared vertices and vertices
// at the same position (a vertex no face uses is a component of its own),
// in the order of their first vertex.

#include <string>
#include <vector>

#include <posetween/scene/matching.hpp>
#include <posetween/scene/types.hpp>

namespace posetween::scene {


std::vector<part> parts_of(const scene_data& s, parts_mode mode, const std::string& name);

}  // namespace posetween::scene

namespace posetween::scene {

/// The mesh of the given vertices and faces of `m` alone, re-indexed (the
/// faces must use only those vertices); attributes and corner UVs kept.
mesh submesh(const mesh& m, const std::vector<std::uint32_t>& vertices, const std::vector<std::uint32_t>& faces);

}  // namespace posetween::scene
