#pragma once
// The match stage: START's parts chosen, and every pose matched to START,
// parts and vertices (--parts, --match-parts, --match, --symmetry, with
// auto's fallbacks from index to geometry). The choice among name, order,
// nearest, index and geometry is made here.

#include <functional>
#include <string>
#include <vector>

#include <posetween/scene/matching.hpp>

#include "common/console.hpp"
#include "match/match.hpp"

namespace posetween::scene {

/// START's scene and parts, and every pose matched to START.
struct poses {
  scene_data start;
  std::vector<part> parts;
  std::vector<matched_pose> keys;
  std::vector<std::vector<scene_node>> nodes;  // of every pose after START (glTF)
};

/// The poses to match: their names (START first; files' paths, which also
/// name a single part), the rules, and the tolerance relative to START's
/// bounding-box diagonal.
struct pose_matching {
  std::vector<std::string> names;
  matching_settings rules;
  double tolerance = 1e-4;
};

/// Every pose matched to START: `next(i)` gives pose i's scene (in order,
/// once each; read ahead where --match-parts nearest pairs several poses at
/// once). Throws io_error or usage_error.
poses match_poses(const pose_matching& m, const teller& say, const std::function<scene_data(std::size_t)>& next);

}  // namespace posetween::scene
