#include "match/match_poses.hpp"

#include <future>
#include <optional>

#include <posetween/fit.hpp>
#include <posetween/scene/options.hpp>

#include "common/files.hpp"
#include "match/match_geometry.hpp"
#include "match/parts.hpp"

namespace posetween::scene {
namespace {

/// --match geometry's options: the tolerance in START's units, --symmetry.
geometry_options geometry_options_of(const pose_matching& j, const scene_data& start) {
  geometry_options g;
  g.tolerance = j.tolerance * bbox_diagonal(start.geometry.positions);
  g.smallest = j.rules.symmetry == symmetry_rule::smallest;
  return g;
}

/// Matches by geometry through `match` (given the warnings and notes to
/// fill), then says them.
template <class F> matched_pose told(const teller& say, F&& match) {
  std::vector<std::string> warnings, notes;
  matched_pose m = match(warnings, notes);
  for (const auto& w : warnings) say.warn(w);
  for (const auto& n : notes) say.info(n);
  return m;
}

/// One pose of a single-body scene in START's vertex order (--match).
/// auto: by index when the poses list the same faces and the index fit is
/// rigid, else by geometry, and if that fails too, by index (whose error
/// then explains).
matched_pose match_pose(const pose_matching& j, const scene_data& start, scene_data&& pose, const std::string& path,
                        const teller& say) {
  const geometry_options g = geometry_options_of(j, start);
  auto by_geometry = [&] {
    return told(say, [&](auto& warnings, auto& notes) {
      return match_by_geometry(start, j.names[0], std::move(pose), path, g, warnings, notes);
    });
  };
  if (j.rules.match == vertex_matching::geometry) return by_geometry();
  const mesh& a = start.geometry;
  const mesh& b = pose.geometry;
  if (j.rules.match == vertex_matching::automatic) {
    const bool same_faces = a.positions.size() == b.positions.size() && a.face_sizes == b.face_sizes &&
                            a.face_indices == b.face_indices;
    if (!same_faces || !(posetween::fit_rigid(a.positions, b.positions).rms <= g.tolerance)) {
      try {
        matched_pose m = by_geometry();
        say.info(path + ": vertices matched by geometry (its vertices, their order or its faces differ from " +
                 j.names[0] + "'s)");
        return m;
      } catch (const io_error&) {
        // fall through: the index match says what is wrong
      }
    }
  }
  return match_by_index(start, j.names[0], std::move(pose), path);
}

/// One pose of a scene of parts in START's vertex order: each part by
/// index, or by geometry (--match geometry; auto when the index match fails).
matched_pose match_scene_pose(const pose_matching& j, vertex_matching match, const scene_parts& a, const scene_parts& b,
                              const std::vector<std::size_t>& pairs, const teller& say) {
  auto by_geometry = [&] {
    return told(say, [&](auto& warnings, auto& notes) {
      return match_parts_by_geometry(a, b, pairs, geometry_options_of(j, a.geometry), warnings, notes);
    });
  };
  if (match == vertex_matching::geometry) return by_geometry();
  if (match == vertex_matching::index) return match_parts(a, b, pairs);
  try {
    return match_parts(a, b, pairs);
  } catch (const io_error& index_error) {
    try {
      matched_pose m = by_geometry();
      say.info(b.path + ": the parts' vertices matched by geometry (their vertices, order or faces differ from " +
               a.path + "'s)");
      return m;
    } catch (const io_error&) {
      throw index_error;
    }
  }
}

/// Pose i (> 0) of a scene of parts: its parts, and each one's partner
/// among START's.
struct paired_pose {
  std::vector<part> parts;
  std::vector<std::size_t> pairs;
  std::string used;
};

paired_pose pair_pose(const pose_matching& j, const poses& out, const scene_data& pose, std::size_t i) {
  paired_pose p;
  p.parts = parts_of(pose, j.rules.parts, files::text_of(files::path_of(j.names[i]).stem()));
  const double tolerance = j.tolerance * bbox_diagonal(out.start.geometry.positions);
  const scene_parts a{out.start, out.parts, j.names[0]}, b{pose, p.parts, j.names[i]};
  if (j.rules.match == vertex_matching::geometry && j.rules.match_parts == part_matching::nearest)
    throw usage_error("--match-parts nearest pairs parts by their vertices in order; with --match geometry, "
                      "pair them by name or order");
  p.pairs = pair_parts(a, b, j.rules.match_parts, tolerance, p.used);
  return p;
}

/// Pose i (> 0) of a scene of parts, its parts paired with START's.
matched_pose match_parts_of(const pose_matching& j, poses& out, scene_data&& pose, std::size_t i, const teller& say,
                            paired_pose&& paired) {
  const scene_parts a{out.start, out.parts, j.names[0]}, b{pose, paired.parts, j.names[i]};
  // nearest has paired the parts by their vertices in order: by index.
  const bool nearest = j.rules.match_parts == part_matching::nearest;
  return match_scene_pose(j, nearest ? vertex_matching::index : j.rules.match, a, b, paired.pairs, say);
}

}  // namespace

poses match_poses(const pose_matching& j, const teller& say, const std::function<scene_data(std::size_t)>& next) {
  poses out;
  std::string used;
  // --match-parts nearest: each pose's pairing is an assignment problem of
  // its own (seconds at thousands of parts), so with two poses or more after
  // START they are solved at once, a thread each, and used in order.
  std::vector<scene_data> ahead;
  std::vector<std::future<paired_pose>> pairing;
  for (std::size_t i = 0; i < j.names.size(); ++i) {
    scene_data pose = i > 0 && i <= ahead.size() ? scene_data{} : next(i);
    std::optional<paired_pose> paired;
    if (i > 0 && i <= ahead.size()) {
      paired = pairing[i - 1].get();  // before the pose moves: its thread reads it
      pose = std::move(ahead[i - 1]);
    }
    for (const auto& w : pose.warnings) say.warn(j.names[i] + ": " + w);
    if (i > 0) out.nodes.push_back(pose.nodes);
    if (i == 0) {
      out.start = std::move(pose);
      out.parts = parts_of(out.start, j.rules.parts, files::text_of(files::path_of(j.names[0]).stem()));
      // From here the parts are out.parts; START's own go (a whole part is
      // two index lists as long as the mesh: 120 MB at 10M vertices).
      std::vector<part>().swap(out.start.parts);
      out.keys.push_back(match_start(out.start, j.names[0]));
      const bool parts = out.parts.size() > 1 || j.rules.parts == parts_mode::components;
      if (parts && j.rules.match_parts == part_matching::nearest && j.names.size() > 2) {
        for (std::size_t k = 1; k < j.names.size(); ++k) ahead.push_back(next(k));
        for (std::size_t k = 1; k < j.names.size(); ++k)
          pairing.push_back(std::async(std::launch::async, [&j, &out, &ahead, k] { return pair_pose(j, out, ahead[k - 1], k); }));
      }
    } else if (out.parts.size() == 1 && j.rules.parts != parts_mode::components) {
      out.keys.push_back(match_pose(j, out.start, std::move(pose), j.names[i], say));
    } else {
      if (!paired) paired = pair_pose(j, out, pose, i);
      if (!paired->used.empty()) used = paired->used;
      out.keys.push_back(match_parts_of(j, out, std::move(pose), i, say, std::move(*paired)));
    }
  }
  if (out.parts.size() > 1)
    say.info(std::to_string(out.parts.size()) + " parts" +
             (j.names.size() > 1 && !used.empty() ? ", matched by " + used
              : j.rules.match_parts == part_matching::automatic ? ""
                                                          : std::string(", matched by ") + name_of(j.rules.match_parts)));
  return out;
}

}  // namespace posetween::scene
