#pragma once
// The job's first two stages together: every pose file read (several at
// once where the readers allow it), START's parts chosen, and every pose
// matched to START, parts and vertices (--parts, --match-parts, --match,
// --symmetry, with auto's fallbacks from index to geometry).

#include <functional>
#include <string>
#include <vector>

#include <posetween/scene/job.hpp>

#include "match/match.hpp"

namespace posetween::scene {

/// Where a stage's messages go: info lines, and warnings (kept too).
struct teller {
  std::function<void(const std::string&)> info, warn;
};

/// START's scene and parts, and every pose matched to START.
struct poses {
  scene_data start;
  std::vector<part> parts;
  std::vector<matched_pose> keys;
  std::vector<std::vector<scene_node>> nodes;  // of every pose after START (glTF)
};

/// Every pose file of the job read and matched.
poses read_poses(const job& j, const teller& say);
/// The same over scenes already read: `next(i)` gives pose i's scene (in
/// order, once each); j.inputs name them.
poses match_poses(const job& j, const teller& say, const std::function<scene_data(std::size_t)>& next);

}  // namespace posetween::scene
