#pragma once
/// \file match_surface.hpp
/// match_surfaces: the rigid motion between two triangulations of the same
/// surface (quads against triangles, a re-meshed export), whose vertices
/// differ, found from the surfaces themselves.
///
/// Opt-in, like match_rigid.hpp: it needs nanoflann (Debian's
/// libnanoflann-dev) and is not included by posetween.hpp.
///
/// Method: the area-weighted moments of both surfaces (exact over each
/// triangle) give their centroids and principal axes; each proper pairing
/// of the axes (4, or 4 x 12 turns about the distinct axis when two
/// principal moments agree within 5%) starts point-to-plane ICP of
/// `from`'s vertices against `to`'s triangles (the closest point on the
/// nearest triangles, through a kd-tree of triangle centres), refined to
/// convergence. The best refined motion is the answer; the others that
/// land within the tolerance are counted as symmetries. Deterministic,
/// bounded (48 starts, each refined 30 times on a sample of 500 vertices,
/// those that come close at most 10 times more on all).

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <posetween/detail/sym_eigen.hpp>
#include <posetween/match_rigid.hpp>

namespace posetween {

/// The result of match_surfaces.
template <class T> struct surface_match {
  /// ok; symmetric (several motions land within the tolerance; `transform`
  /// is the one that turns least); scaled (the areas differ: `scale`);
  /// degenerate (a surface of no area, or principal moments all equal, so
  /// that the axes say nothing); no_match (the best motion leaves `from`
  /// farther than the tolerance from `to`); non_finite; too_few_points.
  match_status status = match_status::no_match;
  rigid<T> transform = rigid<T>::identity();
  /// How far `from`'s vertices (those its triangles use), moved, are from
  /// `to`'s surface; for no_match, the best start's, on a sample.
  T rms = std::numeric_limits<T>::quiet_NaN();
  T max_error = std::numeric_limits<T>::quiet_NaN();
  std::size_t symmetries = 0;
  T scale = T(1);
  explicit operator bool() const { return status == match_status::ok; }
};

namespace detail {

/// A triangulated surface in double: vertices and 3 indices per triangle.
struct surface {
  std::vector<vec3<double>> v;
  std::vector<std::uint32_t> tri;
  std::size_t triangles() const { return tri.size() / 3; }
  vec3<double> corner(std::size_t t, int k) const { return v[tri[3 * t + std::size_t(k)]]; }
};

/// Area, centroid and covariance (about the centroid) of a surface.
struct surface_moments {
  double area = 0;
  vec3<double> centroid{0};
  std::array<std::array<double, 3>, 3> covariance{};
};

inline surface_moments moments_of(const surface& s) {
  surface_moments m;
  const vec3<double> o = s.v.empty() ? vec3<double>(0) : s.v[0];  // about a vertex: keeps the digits
  vec3<double> first(0);
  double second[3][3] = {};
  for (std::size_t t = 0; t < s.triangles(); ++t) {
    const vec3<double> a = s.corner(t, 0) - o, b = s.corner(t, 1) - o, c = s.corner(t, 2) - o;
    const double area = norm(cross(b - a, c - a)) / 2;
    const vec3<double> sum = a + b + c;
    m.area += area;
    first += sum * (area / 3);
    // The exact second moment of a triangle: A/12 (aa' + bb' + cc' + ss').
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        second[i][j] += area / 12 * (a[i] * a[j] + b[i] * b[j] + c[i] * c[j] + sum[i] * sum[j]);
  }
  if (!(m.area > 0)) return m;
  const vec3<double> mu = first / m.area;
  m.centroid = mu + o;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m.covariance[std::size_t(i)][std::size_t(j)] = second[i][j] / m.area - mu[i] * mu[j];
  return m;
}

/// The closest point to p on triangle abc (Ericson, Real-Time Collision
/// Detection, 5.1.5).
inline vec3<double> closest_on_triangle(const vec3<double>& p, const vec3<double>& a, const vec3<double>& b,
                                        const vec3<double>& c) {
  const vec3<double> ab = b - a, ac = c - a, ap = p - a;
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const vec3<double> bp = p - b;
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const vec3<double> cp = p - c;
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double den = 1 / (va + vb + vc);
  return a + ab * (vb * den) + ac * (vc * den);
}

/// Closest points on a surface: the nearest of the triangles whose centres
/// are nearest (a kd-tree of centres; k grows until the k-th centre is
/// farther than the best distance plus the largest triangle's radius).
class surface_locator {
 public:
  explicit surface_locator(const surface& s) : s_(s), cloud_{centres_}, tree_(3, cloud_, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {
    for (std::size_t t = 0; t < s.triangles(); ++t) {
      const vec3<double> c = (s.corner(t, 0) + s.corner(t, 1) + s.corner(t, 2)) / 3.0;
      centres_.push_back(c);
      for (int k = 0; k < 3; ++k) radius_ = std::max(radius_, norm(s.corner(t, k) - c));
    }
    tree_.buildIndex();
  }

  /// The closest point and the normal of its triangle.
  void closest(const vec3<double>& p, vec3<double>& point, vec3<double>& normal) const {
    const double q[3] = {p.x, p.y, p.z};
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = 8;; k *= 4) {
      k = std::min(k, centres_.size());
      idx_.resize(k);
      d2_.resize(k);
      const std::size_t found = tree_.knnSearch(q, k, idx_.data(), d2_.data());
      for (std::size_t i = 0; i < found; ++i) {
        const std::size_t t = idx_[i];
        const vec3<double> x = closest_on_triangle(p, s_.corner(t, 0), s_.corner(t, 1), s_.corner(t, 2));
        const double d = dot(x - p, x - p);
        if (d < best) {
          best = d;
          point = x;
          const vec3<double> n = cross(s_.corner(t, 1) - s_.corner(t, 0), s_.corner(t, 2) - s_.corner(t, 0));
          const double len = norm(n);
          normal = len > 0 ? n / len : vec3<double>(0);
        }
      }
      // Every triangle is within radius of its centre: no unseen triangle
      // can be closer than (k-th centre distance - radius).
      const double reach = std::sqrt(d2_[found - 1]) - radius_;
      if (found < k || k == centres_.size() || (reach > 0 && reach * reach >= best)) return;
    }
  }

 private:
  const surface& s_;
  std::vector<vec3<double>> centres_;
  double radius_ = 0;
  match_cloud cloud_;
  match_tree tree_;
  mutable std::vector<std::uint32_t> idx_;
  mutable std::vector<double> d2_;
};

/// Point-to-plane ICP of `from` onto the located surface, from x; returns
/// the refined motion.
inline rigid<double> refine_on_surface(const std::vector<vec3<double>>& from, const surface_locator& to, rigid<double> x,
                                       double tolerance, int iterations) {
  for (int iteration = 0; iteration < iterations; ++iteration) {
    // Linearised: for a small turn w and shift d, (R p + t) moves by
    // w x q + d, q = R p + t; minimise sum ((q + w x q + d - c) . n)^2, with
    // a small point-to-point term so that flat parts cannot slide.
    double a[6][6] = {}, b[6] = {};
    const vec3<double> centre = x.apply(from[from.size() / 2]);
    for (const vec3<double>& p : from) {
      const vec3<double> q = x.apply(p);
      vec3<double> c, n;
      to.closest(q, c, n);
      const vec3<double> r = q - centre;  // about a nearby point: a well-conditioned system
      const double j[6] = {cross(r, n).x, cross(r, n).y, cross(r, n).z, n.x, n.y, n.z};
      const double e = dot(q - c, n);
      for (int i = 0; i < 6; ++i) {
        b[i] -= j[i] * e;
        for (int k = 0; k < 6; ++k) a[i][k] += j[i] * j[k];
      }
      const double lambda = 1e-3;
      for (int axis = 0; axis < 3; ++axis) {  // point to point, weighted lambda
        vec3<double> u(0);
        u[axis] = 1;
        const double jp[6] = {cross(r, u).x, cross(r, u).y, cross(r, u).z, u.x, u.y, u.z};  // (w x r + d) . u = w . (r x u) + d . u
        const double ep = (q - c)[axis];
        for (int i = 0; i < 6; ++i) {
          b[i] -= lambda * jp[i] * ep;
          for (int k = 0; k < 6; ++k) a[i][k] += lambda * jp[i] * jp[k];
        }
      }
    }
    // Solve the 6 x 6 system by Gaussian elimination with partial pivoting.
    int perm[6] = {0, 1, 2, 3, 4, 5};
    for (int col = 0; col < 6; ++col) {
      int piv = col;
      for (int r = col + 1; r < 6; ++r)
        if (std::abs(a[r][col]) > std::abs(a[piv][col])) piv = r;
      if (!(std::abs(a[piv][col]) > 0)) return x;
      for (int k = 0; k < 6; ++k) std::swap(a[col][k], a[piv][k]);
      std::swap(b[col], b[piv]);
      std::swap(perm[col], perm[piv]);
      for (int r = col + 1; r < 6; ++r) {
        const double f = a[r][col] / a[col][col];
        for (int k = col; k < 6; ++k) a[r][k] -= f * a[col][k];
        b[r] -= f * b[col];
      }
    }
    double s[6];
    for (int r = 5; r >= 0; --r) {
      double v = b[r];
      for (int k = r + 1; k < 6; ++k) v -= a[r][k] * s[k];
      s[r] = v / a[r][r];
    }
    const vec3<double> w(s[0], s[1], s[2]), d(s[3], s[4], s[5]);
    // Apply as a rotation about `centre` (exp of w) and a shift.
    const quat<double> dq = quat<double>::from_rotation_vector(w);
    const rigid<double> step{dq, centre + d - dq.rotate(centre)};
    x = step * x;
    x.rotation = x.rotation.normalized();
    if (norm(w) < 1e-12 && norm(d) < 1e-9 * tolerance) break;
  }
  return x;
}

/// rms and largest distance of `from`, moved by x, to the surface.
inline void surface_distances(const std::vector<vec3<double>>& from, const surface_locator& to, const rigid<double>& x,
                              double& rms, double& max) {
  double s2 = 0;
  max = 0;
  for (const vec3<double>& p : from) {
    const vec3<double> q = x.apply(p);
    vec3<double> c, n;
    to.closest(q, c, n);
    const double d = norm(q - c);
    s2 += d * d;
    max = std::max(max, d);
  }
  rms = std::sqrt(s2 / double(from.size()));
}

/// The starting motions: B's principal frame onto A's, under the four
/// proper sign choices, and where two moments agree (the others turn freely
/// about the axis that stands apart) twelve turns about it. Empty when all
/// three moments agree (the axes say nothing).
inline std::vector<rigid<double>> axis_starts(const surface_moments& ma, const surface_moments& mb) {
  const auto ea = sym_eigen<double, 3>(ma.covariance), eb = sym_eigen<double, 3>(mb.covariance);
  auto axes = [](const sym_eigen_result<double, 3>& e) {
    return mat3<double>(vec3<double>(e.vectors[0][0], e.vectors[0][1], e.vectors[0][2]),
                        vec3<double>(e.vectors[1][0], e.vectors[1][1], e.vectors[1][2]),
                        vec3<double>(e.vectors[2][0], e.vectors[2][1], e.vectors[2][2]));
  };
  mat3<double> fa = axes(ea), fb = axes(eb);
  if (glm::determinant(fa) < 0) fa[2] = -fa[2];
  if (glm::determinant(fb) < 0) fb[2] = -fb[2];
  const double l0 = ea.values[0], l1 = ea.values[1], l2 = ea.values[2];
  const auto close = [](double x, double y) { return std::abs(x - y) <= 0.05 * std::max(x, y); };
  std::vector<rigid<double>> starts;
  if (close(l0, l1) && close(l1, l2)) return starts;
  const int apart = close(l0, l1) ? 2 : close(l1, l2) ? 0 : -1;
  const int spins = apart < 0 ? 1 : 12;
  for (int flip = 0; flip < 4; ++flip) {
    // The four proper sign choices: (+,+,+), (+,-,-), (-,+,-), (-,-,+).
    const double sx = flip == 2 || flip == 3 ? -1 : 1, sy = flip == 1 || flip == 3 ? -1 : 1;
    const mat3<double> signs(vec3<double>(sx, 0, 0), vec3<double>(0, sy, 0), vec3<double>(0, 0, sx * sy));
    for (int k = 0; k < spins; ++k) {
      mat3<double> spin(1.0);
      if (apart >= 0) spin = quat<double>::from_axis_angle(fa[apart], 2 * M_PI * k / spins).matrix();
      const quat<double> q = quat<double>::from_matrix(fb * signs * glm::transpose(fa) * spin);
      starts.push_back({q, mb.centroid - q.rotate(ma.centroid)});
    }
  }
  return starts;
}

/// The surface's own vertices (those its triangles use; a vertex no face
/// uses is not on it).
inline std::vector<vec3<double>> used_vertices(const surface& a) {
  std::vector<bool> used(a.v.size(), false);
  for (const std::uint32_t i : a.tri) used[i] = true;
  std::vector<vec3<double>> on;
  for (std::size_t i = 0; i < a.v.size(); ++i)
    if (used[i]) on.push_back(a.v[i]);
  return on;
}

template <class T> rigid<T> narrowed(const rigid<double>& x) {
  return {{T(x.rotation.x), T(x.rotation.y), T(x.rotation.z), T(x.rotation.w)}, cast<T>(x.translation)};
}

/// Every start refined on a sample of at most 500 of `on`; those that come
/// within 4 tolerances refined on all of `on`. Returns the distinct motions
/// that land within the tolerance; `out` gets the best motion and its
/// distances (for none within 4 tolerances, the best sample's).
template <class T>
std::vector<rigid<double>> refine_starts(const std::vector<rigid<double>>& starts, const std::vector<vec3<double>>& on,
                                         const surface_locator& locate, double tol, surface_match<T>& out) {
  std::vector<vec3<double>> sample;
  const std::size_t stride = std::max<std::size_t>(1, on.size() / 500);
  for (std::size_t i = 0; i < on.size(); i += stride) sample.push_back(on[i]);
  std::vector<rigid<double>> fits;
  double best_rms = std::numeric_limits<double>::infinity(), best_max = 0;
  auto best = [&](const rigid<double>& x, double rms, double max) {
    if (rms < best_rms) best_rms = rms, best_max = max, out.transform = narrowed<T>(x);
  };
  for (const rigid<double>& x0 : starts) {
    const rigid<double> coarse = refine_on_surface(sample, locate, x0, tol, 30);
    double rms = 0, max = 0;
    surface_distances(sample, locate, coarse, rms, max);
    if (!(rms <= 4 * tol)) {  // not close: the error reports the best of the sample
      best(coarse, rms, max);
      continue;
    }
    const rigid<double> x = refine_on_surface(on, locate, coarse, tol, 10);  // from a converged sample: a few steps
    surface_distances(on, locate, x, rms, max);
    if (rms <= tol) {
      bool seen = false;
      for (const auto& f : fits) seen = seen || (angle_between(f.rotation, x.rotation) < 1e-4 && norm(f.translation - x.translation) <= tol);
      if (!seen) fits.push_back(x);
    }
    best(x, rms, max);
  }
  out.rms = T(best_rms);
  out.max_error = T(best_max);
  return fits;
}

/// match_surfaces' checks of its input: ok, or the status to return.
template <class T> match_status check_surfaces(const surface& a, const surface& b, T tolerance) {
  if (a.v.size() < 3 || b.v.size() < 3 || a.triangles() == 0 || b.triangles() == 0) return match_status::too_few_points;
  for (const auto* s : {&a, &b}) {
    for (const auto& p : s->v)
      if (!finite(p)) return match_status::non_finite;
    for (const std::uint32_t i : s->tri)
      if (i >= s->v.size()) return match_status::non_finite;
  }
  return tolerance > T(0) ? match_status::ok : match_status::non_finite;
}

}  // namespace detail

/// The rigid motion taking surface `from` (vertices and triangles, 3
/// indices each) onto surface `to`, another triangulation of the same
/// surface; `tolerance` is how far from `to`'s surface `from`'s vertices
/// may land (absolute, positive).
/// Returns the motion and how closely `from`'s vertices land on `to`'s
/// surface (rms, max_error); the status says why not, never throws.
/// Method: the principal frames of the two surfaces (area moments) give the
/// starting motions, each refined on the surface (point to plane); the
/// distinct ones within the tolerance are the symmetries.
template <class T>
surface_match<T> match_surfaces(const std::vector<vec3<T>>& from, const std::vector<std::uint32_t>& from_triangles,
                                const std::vector<vec3<T>>& to, const std::vector<std::uint32_t>& to_triangles,
                                T tolerance) {
  surface_match<T> out;
  detail::surface a, b;
  for (const auto& p : from) a.v.push_back(detail::cast<double>(p));
  for (const auto& p : to) b.v.push_back(detail::cast<double>(p));
  a.tri = from_triangles;
  b.tri = to_triangles;
  if ((out.status = detail::check_surfaces(a, b, tolerance)) != match_status::ok) return out;
  const detail::surface_moments ma = detail::moments_of(a), mb = detail::moments_of(b);
  if (!(ma.area > 0) || !(mb.area > 0)) return out.status = match_status::degenerate, out;
  const double s = std::sqrt(mb.area / ma.area);
  if (std::abs(s - 1) > 1e-3) {
    out.scale = T(s);
    return out.status = match_status::scaled, out;
  }
  const std::vector<rigid<double>> starts = detail::axis_starts(ma, mb);
  if (starts.empty()) return out.status = match_status::degenerate, out;
  const detail::surface_locator locate(b);
  const std::vector<vec3<double>> on = detail::used_vertices(a);
  const std::vector<rigid<double>> fits = detail::refine_starts(starts, on, locate, double(tolerance), out);
  out.symmetries = fits.size();
  if (fits.empty()) return out.status = match_status::no_match, out;
  out.status = fits.size() > 1 ? match_status::symmetric : match_status::ok;
  if (fits.size() > 1) {  // the one that turns least
    std::size_t pick = 0;
    for (std::size_t k = 1; k < fits.size(); ++k)
      if (fits[k].rotation.angle() < fits[pick].rotation.angle()) pick = k;
    out.transform = detail::narrowed<T>(fits[pick]);
    double rms = 0, max = 0;
    detail::surface_distances(on, locate, fits[pick], rms, max);
    out.rms = T(rms);
    out.max_error = T(max);
  }
  return out;
}

}  // namespace posetween
