#include "match/match_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include <posetween/match_rigid.hpp>
#include <posetween/match_surface.hpp>

#include "common/console.hpp"

namespace posetween::scene {
namespace {

/// Vertices at the same place, merged: `points` one per cluster (its first
/// vertex, in file order), `cluster` of each vertex, `first` vertex of each
/// cluster. Two vertices merge when within `w` of the cluster's first one
/// (a hash grid of cells w wide).
struct welded {
  std::vector<vec3d> points;
  std::vector<std::uint32_t> cluster, first;
};

welded weld(const std::vector<vec3d>& p, double w) {
  welded out;
  out.cluster.resize(p.size());
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells;
  const auto cell = [&](double v) { return std::int64_t(std::floor(v / w)); };
  const auto key = [](std::int64_t x, std::int64_t y, std::int64_t z) {
    const auto h = [](std::int64_t v) { return std::uint64_t(v) & 0x1FFFFF; };
    return h(x) << 42 | h(y) << 21 | h(z);
  };
  for (std::uint32_t i = 0; i < p.size(); ++i) {
    const std::int64_t cx = cell(p[i].x), cy = cell(p[i].y), cz = cell(p[i].z);
    std::int64_t found = -1;
    for (std::int64_t dx = -1; dx <= 1 && found < 0; ++dx)
      for (std::int64_t dy = -1; dy <= 1 && found < 0; ++dy)
        for (std::int64_t dz = -1; dz <= 1 && found < 0; ++dz) {
          const auto it = cells.find(key(cx + dx, cy + dy, cz + dz));
          if (it == cells.end()) continue;
          for (const std::uint32_t c : it->second)
            if (posetween::detail::norm(out.points[c] - p[i]) <= w) {
              found = c;
              break;
            }
        }
    if (found < 0) {
      found = std::int64_t(out.points.size());
      out.points.push_back(p[i]);
      out.first.push_back(i);
      cells[key(cx, cy, cz)].push_back(std::uint32_t(found));
    }
    out.cluster[i] = std::uint32_t(found);
  }
  return out;
}

/// The weld tolerance: what the input's precision can blur (a copy that
/// went through float, 16 float ulps of the coordinates' size), and never
/// more than a quarter of the matching tolerance.
double weld_tolerance(const std::vector<vec3d>& a, const std::vector<vec3d>& b, double tolerance) {
  double size = 0;
  for (const auto* p : {&a, &b})
    for (const vec3d& v : *p) size = std::max({size, std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  return std::min(tolerance / 4, 16 * double(std::numeric_limits<float>::epsilon()) * std::max(size, 1e-300));
}

/// The triangles of a mesh's polygons (fans), 3 indices each.
std::vector<std::uint32_t> triangles_of(const mesh& m) {
  std::vector<std::uint32_t> t;
  std::size_t o = 0;
  for (const std::uint32_t k : m.face_sizes) {
    for (std::uint32_t i = 1; i + 1 < k; ++i)
      t.insert(t.end(), {m.face_indices[o], m.face_indices[o + i], m.face_indices[o + i + 1]});
    o += k;
  }
  return t;
}

/// Different vertex sets even after welding: the same surface triangulated
/// differently? Registered from the surfaces (posetween::match_surfaces).
geometry_match match_surface(const mesh& start, const std::string& start_path, const mesh& pose,
                             const std::string& pose_path, const geometry_options& options, const welded& a,
                             const welded& b) {
  const std::string counts = "has " + std::to_string(pose.positions.size()) + " vertices (" + std::to_string(b.points.size()) +
                             " distinct), " + start_path + " has " + std::to_string(start.positions.size()) + " (" +
                             std::to_string(a.points.size()) + " distinct)";
  const std::vector<std::uint32_t> ta = triangles_of(start), tb = triangles_of(pose);
  if (ta.empty() || tb.empty())
    throw io_error(pose_path + ": " + counts + ", and without faces on both sides their surfaces cannot be compared: "
                   "matching by geometry needs the same vertex set or the same surface");
  using posetween::match_status;
  const auto m = posetween::match_surfaces(start.positions, ta, pose.positions, tb, std::max(options.tolerance, 1e-300));
  const std::string tol = " (tolerance " + fmt(options.tolerance, 3) + ")";
  switch (m.status) {
    case match_status::ok: break;
    case match_status::symmetric:
      if (!options.smallest)
        throw io_error(pose_path + ": " + counts + "; registered by surface, " + start_path + " is symmetric: " +
                       std::to_string(m.symmetries) + " rigid motions land it on this surface within the tolerance; "
                       "--symmetry smallest takes the one that turns least");
      break;
    case match_status::scaled:
      throw io_error(pose_path + ": its surface is " + start_path + "'s scaled by " + fmt(m.scale) + " (by area), not moved rigidly");
    case match_status::degenerate:
      throw io_error(pose_path + ": " + counts + ", and the surface's principal moments are all equal (a sphere, a cube): "
                     "re-meshed copies of such shapes cannot be registered by this version");
    default:
      throw io_error(pose_path + ": " + counts + ", and no rigid motion lands " + start_path +
                     "'s vertices on its surface: the best leaves them at rms " + fmt(m.rms, 3) + ", max " +
                     fmt(m.max_error, 3) + tol);
  }
  geometry_match g;
  g.transform = m.transform;
  g.symmetries = m.symmetries;
  g.surface = {m.rms, m.max_error};
  return g;
}

}  // namespace

geometry_match match_geometry(const mesh& start, const std::string& start_path, const mesh& pose,
                              const std::string& pose_path, const geometry_options& options) {
  if (start.positions.size() != pose.positions.size()) {
    // Duplicated vertices (STL writes three per triangle; UV seams split
    // vertices): weld both sides, match the distinct points, map back. Only
    // then: a scan's distinct near-duplicates would weld differently on the
    // two sides, so vertex sets of the same size are matched as they are.
    const double w = weld_tolerance(start.positions, pose.positions, options.tolerance);
    const welded a = weld(start.positions, w), b = weld(pose.positions, w);
    if (a.points.size() != b.points.size()) return match_surface(start, start_path, pose, pose_path, options, a, b);
    mesh ma, mb;  // the welded points alone
    ma.positions = a.points;
    mb.positions = b.points;
    geometry_match g = match_geometry(ma, start_path, mb, pose_path, options);
    std::vector<std::uint32_t> partner(start.positions.size());
    for (std::size_t i = 0; i < partner.size(); ++i) partner[i] = b.first[g.partner[a.cluster[i]]];
    g.partner = std::move(partner);
    g.welded = {a.points.size(), b.points.size()};
    return g;
  }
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
    case match_status::size_mismatch:  // not reached: different sizes are welded above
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
      if (!std::isfinite(m.best_rms))
        throw io_error(pose_path + ": no rigid motion maps " + start_path + "'s vertices onto its own: no pair of its "
                       "vertices lies at the distances of " + start_path + "'s anchor vertices within the tolerance " +
                       fmt(o.tolerance, 3) + " (the shapes differ)");
      throw io_error(pose_path + ": no rigid motion maps " + start_path + "'s vertices onto its own: the closest " +
                     "leaves them at rms " + fmt(m.best_rms, 3) + " from its vertices (" + std::to_string(m.tried) +
                     " frames tried, at most " + std::to_string(m.best_matched) + " of " +
                     std::to_string(start.positions.size()) + " vertices matched one to one), over the tolerance " +
                     fmt(o.tolerance, 3));
  }
  return {m.partner, m.symmetries.size(), m.transform, {}, {}};
}

matched_pose match_by_geometry(const scene_data& start, const std::string& start_path, scene_data&& pose,
                               const std::string& pose_path, const geometry_options& options,
                               std::vector<std::string>& warnings, std::vector<std::string>& notes,
                               geometry_match* found) {
  geometry_match g = match_geometry(start.geometry, start_path, pose.geometry, pose_path, options);
  if (g.welded)
    notes.push_back(pose_path + ": vertices welded to match: " + std::to_string(pose.geometry.positions.size()) + " -> " +
                    std::to_string(g.welded->second) + " distinct (" + start_path + ": " +
                    std::to_string(start.geometry.positions.size()) + " -> " + std::to_string(g.welded->first) + ")");
  if (g.symmetries > 1)
    warnings.push_back(pose_path + ": the shape has " + std::to_string(g.symmetries) +
                       " symmetries that fit; using the one that turns least (" +
                       fmt(g.transform.rotation.angle() * 180 / M_PI, 5) + " deg), as --symmetry smallest asks");
  if (g.surface) {  // START moved rigidly onto END's surface: no vertex of END is START's
    notes.push_back(pose_path + ": its vertices differ from " + start_path + "'s (" +
                    std::to_string(pose.geometry.positions.size()) + " against " +
                    std::to_string(start.geometry.positions.size()) + "): registered by surface; " + start_path +
                    " lands on its surface within rms " + fmt(g.surface->first, 3) + ", max " + fmt(g.surface->second, 3));
    matched_pose out{pose_path, {}, {}};
    for (const vec3d& p : start.geometry.positions) out.positions.push_back(g.transform.apply(p));
    if (found) *found = std::move(g);
    return out;
  }
  matched_pose out{pose_path, std::vector<vec3d>(g.partner.size()), {}};
  const bool normals = pose.geometry.normals.size() == pose.geometry.positions.size();
  if (normals) out.normals.resize(g.partner.size());
  for (std::size_t i = 0; i < g.partner.size(); ++i) {
    out.positions[i] = pose.geometry.positions[g.partner[i]];
    if (normals) out.normals[i] = pose.geometry.normals[g.partner[i]];
  }
  if (found) *found = std::move(g);
  return out;
}

matched_pose match_parts_by_geometry(const scene_parts& start, const scene_parts& pose, const std::vector<std::size_t>& pairs,
                                     const geometry_options& options, std::vector<std::string>& warnings,
                                     std::vector<std::string>& notes) {
  const mesh& a = start.geometry.geometry;
  const mesh& b = pose.geometry.geometry;
  matched_pose out{pose.path, std::vector<vec3d>(a.positions.size()), {}};
  const bool normals = !b.normals.empty() && !a.normals.empty();
  if (normals) out.normals.resize(a.positions.size());
  auto points = [](const mesh& m, const part& p) {
    mesh own;
    for (const std::uint32_t v : p.vertices) own.positions.push_back(m.positions[v]);
    return own;
  };
  for (std::size_t p = 0; p < start.parts.size(); ++p) {
    const part& pa = start.parts[p];
    const part& pb = pose.parts[pairs[p]];
    const std::string name_a = start.path + " (part '" + pa.name + "')", name_b = pose.path + " (part '" + pb.name + "')";
    const geometry_match g = match_geometry(points(a, pa), name_a, points(b, pb), name_b, options);
    if (g.symmetries > 1)
      warnings.push_back(name_b + ": the part has " + std::to_string(g.symmetries) +
                         " symmetries that fit; using the one that turns least, as --symmetry smallest asks");
    if (g.welded)
      notes.push_back(name_b + ": vertices welded to match: " + std::to_string(pb.vertices.size()) + " -> " +
                      std::to_string(g.welded->second) + " distinct");
    if (g.surface) {  // re-meshed part: START's part moved onto it
      for (const std::uint32_t v : pa.vertices) out.positions[v] = g.transform.apply(a.positions[v]);
      notes.push_back(name_b + ": registered by surface (its vertices differ); rms " + fmt(g.surface->first, 3));
      continue;
    }
    for (std::size_t i = 0; i < pa.vertices.size(); ++i) {
      const std::uint32_t v = pb.vertices[g.partner[i]];
      out.positions[pa.vertices[i]] = b.positions[v];
      if (normals) out.normals[pa.vertices[i]] = b.normals[v];
    }
  }
  return out;
}

}  // namespace posetween::scene
