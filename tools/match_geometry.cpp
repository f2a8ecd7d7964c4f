#include "match_geometry.hpp"

#include <algorithm>
#include <cmath>

#include <posetween/match_rigid.hpp>

#include "console.hpp"

namespace tween {

geometry_match match_geometry(const mesh& start, const std::string& start_path, const mesh& pose,
                              const std::string& pose_path, const geometry_options& options) {
  using posetween::match_status;
  posetween::match_options<double> o;
  o.tolerance = std::max(options.tolerance, 1e-300);
  o.max_hypotheses = options.max_hypotheses;
  const auto m = posetween::match_rigid(start.positions, pose.positions, o);
  switch (m.status) {
    case match_status::ok: break;
    case match_status::symmetric:
      if (!options.smallest)
        throw io_error(pose_path + ": " + start_path + " is symmetric: " + std::to_string(m.symmetries.size()) +
                       " rigid motions map it onto this pose within the tolerance; --symmetry smallest takes the one "
                       "that turns least");
      break;
    case match_status::size_mismatch:
      throw io_error(pose_path + ": has " + std::to_string(pose.positions.size()) + " vertices, " + start_path + " has " +
                     std::to_string(start.positions.size()) + ": matching by geometry needs the same vertex set (welded or "
                     "remeshed surfaces are not handled yet)");
    case match_status::too_few_points:
    case match_status::degenerate:
      throw io_error(start_path + ": is collinear or a single point: its vertices cannot be matched by geometry");
    case match_status::non_finite:
      throw io_error(pose_path + ": matching by geometry needs finite coordinates and a positive tolerance");
    case match_status::mirror_image:
      throw io_error(pose_path + ": is a mirror image of " + start_path + ", not a rigid motion of it");
    case match_status::scaled:
      throw io_error(pose_path + ": is " + start_path + " scaled by " + fmt(m.scale) + ", not moved rigidly");
    case match_status::too_many_hypotheses:
      throw io_error("matching by geometry tried " + std::to_string(m.tried) +
                     " frames without settling; the shape is too regular for this version");
    case match_status::no_match:
      throw io_error(pose_path + ": no rigid motion maps " + start_path + "'s vertices onto its own: the best of " +
                     std::to_string(m.tried) + " frames matched " + std::to_string(m.best_matched) + " of " +
                     std::to_string(start.positions.size()) + " vertices within the tolerance " + fmt(o.tolerance, 3));
  }
  return {m.partner, m.symmetries.size(), m.transform};
}

matched_pose match_by_geometry(const scene& start, const std::string& start_path, scene&& pose,
                               const std::string& pose_path, const geometry_options& options,
                               std::vector<std::string>& warnings) {
  const geometry_match g = match_geometry(start.geometry, start_path, pose.geometry, pose_path, options);
  if (g.symmetries > 1)
    warnings.push_back(pose_path + ": the shape has " + std::to_string(g.symmetries) +
                       " symmetries that fit; using the one that turns least (" +
                       fmt(g.transform.rotation.angle() * 180 / M_PI, 5) + " deg), as --symmetry smallest asks");
  matched_pose out{pose_path, std::vector<vec3d>(g.partner.size()), {}};
  const bool normals = pose.geometry.normals.size() == pose.geometry.positions.size();
  if (normals) out.normals.resize(g.partner.size());
  for (std::size_t i = 0; i < g.partner.size(); ++i) {
    out.positions[i] = pose.geometry.positions[g.partner[i]];
    if (normals) out.normals[i] = pose.geometry.normals[g.partner[i]];
  }
  return out;
}

}  // namespace tween
