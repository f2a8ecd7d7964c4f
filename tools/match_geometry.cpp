#include "match_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <posetween/fit.hpp>
#include <posetween/slerp.hpp>

#include "console.hpp"

namespace tween {
namespace {

using posetween::detail::cross;
using posetween::detail::dot;
using posetween::detail::norm;

vec3d centroid(const std::vector<vec3d>& p) {
  vec3d s(0);
  for (const auto& v : p) s += v;
  return s / double(p.size());
}

/// END's vertices in a grid of cells as wide as the tolerance, for "which
/// unused vertex is nearest, within the tolerance".
class vertex_grid {
 public:
  vertex_grid(const std::vector<vec3d>& points, double cell) : points_(points), cell_(cell) {
    for (std::uint32_t i = 0; i < points.size(); ++i) cells_[key(points[i])].push_back(i);
  }
  /// The nearest vertex within `reach` of p not yet `used`, or -1.
  std::int64_t nearest(const vec3d& p, double reach, const std::vector<bool>& used) const {
    const std::int64_t cx = coord(p.x), cy = coord(p.y), cz = coord(p.z);
    std::int64_t best = -1;
    double best_d = reach * reach;
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find(pack(cx + dx, cy + dy, cz + dz));
          if (it == cells_.end()) continue;
          for (const std::uint32_t j : it->second) {
            const vec3d d = points_[j] - p;
            const double d2 = dot(d, d);
            if (!used[j] && d2 <= best_d) best_d = d2, best = j;
          }
        }
    return best;
  }

 private:
  std::int64_t coord(double v) const { return std::int64_t(std::floor(v / cell_)); }
  static std::uint64_t pack(std::int64_t x, std::int64_t y, std::int64_t z) {
    const auto h = [](std::int64_t v) { return std::uint64_t(v) & 0x1FFFFF; };
    return h(x) << 42 | h(y) << 21 | h(z);
  }
  std::uint64_t key(const vec3d& p) const { return pack(coord(p.x), coord(p.y), coord(p.z)); }
  const std::vector<vec3d>& points_;
  double cell_;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> cells_;
};

/// The orthonormal frame (columns) of two independent directions.
posetween::mat3<double> frame(const vec3d& u, const vec3d& v) {
  const vec3d e1 = u / norm(u);
  const vec3d w = v - e1 * dot(v, e1);
  const vec3d e2 = w / norm(w);
  return posetween::mat3<double>(e1, e2, cross(e1, e2));
}

/// How many of `sorted` lie within tol of x.
std::size_t count_near(const std::vector<double>& sorted, double x, double tol) {
  return std::size_t(std::upper_bound(sorted.begin(), sorted.end(), x + tol) -
                     std::lower_bound(sorted.begin(), sorted.end(), x - tol));
}

struct search {
  const std::vector<vec3d>& a;
  const std::vector<vec3d>& b;
  vec3d ca, cb;
  double tol;
  std::size_t p = 0, q = 0;  // START's anchors
  std::vector<std::vector<std::uint32_t>> found;
  std::vector<posetween::rigidd> motions;
  std::size_t tried = 0, best_matched = 0;
};

/// START's anchors: the vertex whose distance to the centroid is rarest
/// (away from the centroid), then the rarest of those far from its line.
bool choose_anchors(search& s, const std::vector<double>& da) {
  std::vector<double> sorted = da;
  std::sort(sorted.begin(), sorted.end());
  const double floor = 4 * s.tol;
  std::size_t best = SIZE_MAX;
  bool have_p = false;
  for (std::size_t i = 0; i < s.a.size(); ++i) {
    if (da[i] <= floor) continue;
    const std::size_t c = count_near(sorted, da[i], s.tol);
    if (c < best) best = c, s.p = i, have_p = true;
  }
  if (!have_p) return false;
  const vec3d u = s.a[s.p] - s.ca;
  best = SIZE_MAX;
  double spread = 0;
  bool have_q = false;
  for (std::size_t i = 0; i < s.a.size(); ++i) {
    const double side = norm(cross(u, s.a[i] - s.ca)) / norm(u);  // distance from the anchor's line
    if (side <= floor) continue;
    const std::size_t c = count_near(sorted, da[i], s.tol);
    if (c < best || (c == best && side > spread)) best = c, spread = side, s.q = i, have_q = true;
  }
  return have_q;
}

/// Tries the frame that sends anchors p, q to END's bp, bq; keeps it when
/// every START vertex finds its own END vertex.
void try_frame(search& s, const vertex_grid& grid, std::uint32_t bp, std::uint32_t bq) {
  ++s.tried;
  const posetween::mat3<double> fa = frame(s.a[s.p] - s.ca, s.a[s.q] - s.ca);
  const posetween::mat3<double> fb = frame(s.b[bp] - s.cb, s.b[bq] - s.cb);
  const posetween::mat3<double> r = fb * glm::transpose(fa);
  std::vector<bool> used(s.b.size(), false);
  std::vector<std::uint32_t> partner(s.a.size());
  // Slack for the frame's own error: anchors matched within tol turn the
  // frame by up to about tol / distance, which far vertices magnify.
  for (std::size_t i = 0; i < s.a.size(); ++i) {
    const vec3d moved = r * (s.a[i] - s.ca) + s.cb;
    const std::int64_t j = grid.nearest(moved, 3 * s.tol, used);
    if (j < 0) {
      s.best_matched = std::max(s.best_matched, i);
      return;
    }
    used[std::size_t(j)] = true;
    partner[i] = std::uint32_t(j);
  }
  std::vector<vec3d> to(s.a.size());
  for (std::size_t i = 0; i < s.a.size(); ++i) to[i] = s.b[partner[i]];
  const auto fit = posetween::fit_rigid(s.a, to);
  if (!(fit.rms <= s.tol)) return;
  s.best_matched = s.a.size();
  for (const auto& m : s.motions)  // the same symmetry, found from other anchors
    if (posetween::angle_between(m.rotation, fit.transform.rotation) < 1e-6 &&
        norm(m.translation - fit.transform.translation) <= s.tol)
      return;
  s.motions.push_back(fit.transform);
  s.found.push_back(std::move(partner));
}

/// Every hypothesis from END vertices at START's anchor distances.
void run(search& s, std::size_t max_hypotheses) {
  std::vector<double> db(s.b.size());
  std::vector<std::uint32_t> order(s.b.size());
  for (std::uint32_t j = 0; j < s.b.size(); ++j) db[j] = norm(s.b[j] - s.cb), order[j] = j;
  std::sort(order.begin(), order.end(), [&](std::uint32_t x, std::uint32_t y) { return db[x] < db[y] || (db[x] == db[y] && x < y); });
  std::vector<double> sorted(s.b.size());
  for (std::size_t k = 0; k < order.size(); ++k) sorted[k] = db[order[k]];
  auto near = [&](double d) {
    const auto lo = std::lower_bound(sorted.begin(), sorted.end(), d - s.tol) - sorted.begin();
    const auto hi = std::upper_bound(sorted.begin(), sorted.end(), d + s.tol) - sorted.begin();
    return std::vector<std::uint32_t>(order.begin() + lo, order.begin() + hi);
  };
  const vertex_grid grid(s.b, 3 * s.tol);
  const double dp = norm(s.a[s.p] - s.ca), dq = norm(s.a[s.q] - s.ca), pq = norm(s.a[s.q] - s.a[s.p]);
  const std::vector<std::uint32_t> qs = near(dq);
  for (const std::uint32_t bp : near(dp))
    for (const std::uint32_t bq : qs) {
      if (std::abs(norm(s.b[bq] - s.b[bp]) - pq) > 2 * s.tol) continue;
      if (norm(cross(s.b[bp] - s.cb, s.b[bq] - s.cb)) <= 1e-12 * dp * dq) continue;
      if (s.tried >= max_hypotheses)
        throw io_error("matching by geometry tried " + std::to_string(s.tried) +
                       " frames without settling; the shape is too regular for this version");
      try_frame(s, grid, bp, bq);
    }
}

}  // namespace

geometry_match match_geometry(const mesh& start, const std::string& start_path, const mesh& pose,
                              const std::string& pose_path, const geometry_options& options) {
  const std::vector<vec3d>& a = start.positions;
  const std::vector<vec3d>& b = pose.positions;
  if (a.size() != b.size())
    throw io_error(pose_path + ": has " + std::to_string(b.size()) + " vertices, " + start_path + " has " +
                   std::to_string(a.size()) + ": matching by geometry needs the same vertex set (welded or "
                   "remeshed surfaces are not handled yet)");
  search s{a, b, centroid(a), centroid(b), std::max(options.tolerance, 1e-300), 0, 0, {}, {}, 0, 0};
  std::vector<double> da(a.size());
  double ra = 0, rb = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    da[i] = norm(a[i] - s.ca);
    ra += da[i] * da[i];
    rb += dot(b[i] - s.cb, b[i] - s.cb);
  }
  ra = std::sqrt(ra / double(a.size())), rb = std::sqrt(rb / double(b.size()));
  if (!choose_anchors(s, da))
    throw io_error(start_path + ": is collinear or a single point: its vertices cannot be matched by geometry");
  run(s, options.max_hypotheses);
  if (s.motions.empty()) {
    // Say what it is, if it is a mirror image or a scaled copy.
    auto fits = [&](std::vector<vec3d> other) {
      search m{a, other, s.ca, centroid(other), s.tol, s.p, s.q, {}, {}, 0, 0};
      run(m, options.max_hypotheses);
      return !m.motions.empty();
    };
    std::vector<vec3d> mirrored = b;
    for (auto& v : mirrored) v.x = -v.x;
    if (fits(mirrored))
      throw io_error(pose_path + ": is a mirror image of " + start_path + ", not a rigid motion of it");
    if (std::abs(rb - ra) > s.tol && rb > 0) {
      std::vector<vec3d> unscaled = b;
      for (auto& v : unscaled) v = s.cb + (v - s.cb) * (ra / rb);
      if (fits(unscaled))
        throw io_error(pose_path + ": is " + start_path + " scaled by " + fmt(rb / ra) + ", not moved rigidly");
    }
    throw io_error(pose_path + ": no rigid motion maps " + start_path + "'s vertices onto its own: the best of " +
                   std::to_string(s.tried) + " frames matched " + std::to_string(s.best_matched) + " of " +
                   std::to_string(a.size()) + " vertices within the tolerance " + fmt(s.tol, 3));
  }
  std::size_t pick = 0;
  if (s.motions.size() > 1) {
    if (!options.smallest)
      throw io_error(pose_path + ": " + start_path + " is symmetric: " + std::to_string(s.motions.size()) +
                     " rigid motions map it onto this pose within the tolerance; --symmetry smallest takes the one "
                     "that turns least");
    for (std::size_t k = 1; k < s.motions.size(); ++k)
      if (s.motions[k].rotation.angle() < s.motions[pick].rotation.angle()) pick = k;
  }
  return {std::move(s.found[pick]), s.motions.size(), s.motions[pick]};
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
