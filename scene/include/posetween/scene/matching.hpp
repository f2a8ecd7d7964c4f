#pragma once
// How the poses' parts and vertices are paired (tween_cli's --parts,
// --match-parts, --match, --symmetry).

namespace posetween::scene {

/// What moves on its own (--parts).
enum class parts_mode {
  automatic,  ///< the file's parts (glTF mesh nodes, OBJ objects or groups), else the whole
  whole,      ///< one body
  components  ///< the connected components of the faces
};
/// How parts pair across poses (--match-parts).
enum class part_matching {
  automatic,  ///< by name if the names agree, else by order
  name,
  order,
  nearest  ///< least total travel among parts of the same shape
};
/// How vertices correspond (--match).
enum class vertex_matching {
  automatic,  ///< by index if that fits, else by geometry
  index,      ///< the same order in every pose
  geometry    ///< found from the shapes
};
/// A symmetric shape under geometry matching (--symmetry).
enum class symmetry_rule {
  error,    ///< refuse, saying how many symmetries fit
  smallest  ///< the symmetry that turns least, with a warning
};

/// How a job pairs the poses' parts and vertices.
struct matching_settings {
  parts_mode parts = parts_mode::automatic;
  part_matching match_parts = part_matching::automatic;
  vertex_matching match = vertex_matching::automatic;
  symmetry_rule symmetry = symmetry_rule::error;
};

}  // namespace posetween::scene
