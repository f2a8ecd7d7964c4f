#pragma once
// tween_cli's option values as text, for every front end that takes them
// as text (the command line, Python keywords, Blender enum properties, the
// C ABI): each parse_* gives the typed value or throws usage_error naming
// the option and what it accepts; each name_of gives the text back.

#include <optional>
#include <string>
#include <vector>

#include <posetween/interpolate.hpp>
#include <posetween/path.hpp>
#include <posetween/scene/matching.hpp>
#include <posetween/scene/types.hpp>

namespace posetween::scene {

posetween::motion parse_motion(const std::string& text);              ///< decoupled, screw
posetween::path_kind parse_interp(const std::string& text);           ///< linear, smooth
posetween::end_condition parse_end_condition(const std::string& text);  ///< chord, natural
parts_mode parse_parts(const std::string& text);                      ///< auto, whole, components
part_matching parse_match_parts(const std::string& text);             ///< auto, name, order, nearest
vertex_matching parse_match(const std::string& text);                 ///< auto, index, geometry
symmetry_rule parse_symmetry(const std::string& text);                ///< error, smallest
/// --pivot: centroid (nothing: each body's own), origin, or X,Y,Z.
std::optional<vec3d> parse_pivot(const std::string& text);
/// "a,b,c" as integers (--key-frames, --turns); empty text gives none.
std::vector<long> parse_integers(const std::string& text, const std::string& option);
/// --frame-range A:B; empty text gives nothing.
std::optional<std::pair<long, long>> parse_frame_range(const std::string& text);

const char* name_of(posetween::motion m);
const char* name_of(posetween::path_kind k);
const char* name_of(posetween::end_condition e);
const char* name_of(parts_mode m);
const char* name_of(part_matching m);
const char* name_of(vertex_matching m);
const char* name_of(symmetry_rule r);

}  // namespace posetween::scene
