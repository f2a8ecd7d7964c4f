#pragma once
/// \file detail/rotation_spline.hpp
/// Not API. The pieces of path.hpp's smooth paths: the SO(3) Jacobians, a
/// block-tridiagonal solver, the C2 rotation spline (the construction of
/// scipy's RotationSpline, solved by Newton's method to convergence) and a
/// C2 cubic spline of points.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include <glm/matrix.hpp>

#include <posetween/rigid.hpp>

namespace posetween {

/// The end condition of a smooth path, at the first and the last key.
enum class end_condition {
  /// The angular velocity (and the pivot's velocity) at an end key is that
  /// of the straight chord to its neighbour: scipy's RotationSpline.
  chord,
  /// The angular acceleration (and the pivot's acceleration) is zero at both
  /// ends: the natural spline.
  natural
};

namespace detail {

template <class W> mat3<W> skew(const vec3<W>& v) {
  mat3<W> m(W(0));  // GLM: m[column][row]
  m[1][0] = -v.z; m[2][0] = v.y;
  m[0][1] = v.z;  m[2][1] = -v.x;
  m[0][2] = -v.y; m[1][2] = v.x;
  return m;
}

/// The right Jacobian of SO(3): the body angular velocity of exp(r(t)) is
/// J_r(r) r'. J_r = I - (1 - cos x)/x^2 [r] + (x - sin x)/x^3 [r]^2.
template <class W> mat3<W> right_jacobian(const vec3<W>& r) {
  const W x = detail::norm(r);
  const mat3<W> s = skew(r);
  return mat3<W>(W(1)) - s * se3_a(x) + s * s * se3_b(x);
}

/// The inverse of the right Jacobian: r' = J_r^-1(r) omega_body,
/// J_r^-1 = I + [r]/2 + (1 - (x/2) cot(x/2))/x^2 [r]^2; finite for |r| < 2 pi.
template <class W> mat3<W> right_jacobian_inverse(const vec3<W>& r) {
  const W x = detail::norm(r);
  const mat3<W> s = skew(r);
  return mat3<W>(W(1)) + s * W(0.5) + s * s * se3_c(x);
}

/// The coefficients of the term of the body angular acceleration of exp(r(t))
/// that does not hold r'': with d = r . r', c = r x r',
/// n(r, r') = d (k1 c + k2 r x c) + k3 r' x c, where (x = |r|)
/// k1 = (2 - 2 cos x - x sin x)/x^4, k2 = (3 sin x - 2x - x cos x)/x^5 and
/// k3 = (x - sin x)/x^3 (the time derivative of J_r, applied to r').
/// Numerics: Taylor series below x = 0.25 (the closed forms cancel there),
/// four terms each, so both branches are good to about 1e-12 relative.
/// (scipy's small-angle k2 has 1/12604 where the series has 1/1260; it only
/// uses it below 1e-4, where that makes no difference.)
template <class W> struct accel_coefficients {
  W k1, k2, k3;
  explicit accel_coefficients(W x) {
    const W x2 = x * x;
    if (x < W(0.25)) {
      k1 = W(1) / W(12) - x2 * (W(1) / W(180) - x2 * (W(1) / W(6720) - x2 / W(453600)));
      k2 = -W(1) / W(60) + x2 * (W(1) / W(1260) - x2 * (W(1) / W(60480) - x2 / W(4989600)));
    } else {
      const W s = std::sin(x), c = std::cos(x), x4 = x2 * x2;
      k1 = (W(2) - W(2) * c - x * s) / x4;
      k2 = (W(3) * s - W(2) * x - x * c) / (x4 * x);
    }
    k3 = se3_b(x);
  }
};

template <class W> vec3<W> accel_nonlinear(const vec3<W>& r, const vec3<W>& rd) {
  const accel_coefficients<W> k(detail::norm(r));
  const W d = detail::dot(r, rd);
  const vec3<W> c = detail::cross(r, rd);
  return d * (k.k1 * c + k.k2 * detail::cross(r, c)) + k.k3 * detail::cross(rd, c);
}

/// The Jacobian of accel_nonlinear(r, rd) with respect to rd.
template <class W> mat3<W> accel_nonlinear_jacobian(const vec3<W>& r, const vec3<W>& rd) {
  const accel_coefficients<W> k(detail::norm(r));
  const W d = detail::dot(r, rd);
  const mat3<W> s = skew(r);
  const mat3<W> p = s * k.k1 + s * s * k.k2;  // n = d p rd + k3 (r |rd|^2 - rd d)
  const vec3<W> u = p * rd;
  const mat3<W> outer_ur = glm::outerProduct(u, r);
  const mat3<W> outer_r_rd = glm::outerProduct(r, rd);
  const mat3<W> outer_rd_r = glm::outerProduct(rd, r);
  return outer_ur + p * d + (outer_r_rd * W(2) - mat3<W>(d) - outer_rd_r) * k.k3;
}

/// Solves the block-tridiagonal system lower[i] x[i-1] + diag[i] x[i] +
/// upper[i] x[i+1] = rhs[i] by block elimination (Thomas), in place: `diag`
/// and `rhs` are overwritten, the solution is left in `rhs`. lower[0] and
/// upper[n-1] are not used. Stable for the block diagonally dominant systems
/// of the splines here.
template <class W>
void solve_block_tridiagonal(const std::vector<mat3<W>>& lower, std::vector<mat3<W>>& diag,
                             const std::vector<mat3<W>>& upper, std::vector<vec3<W>>& rhs) {
  const std::size_t n = diag.size();
  if (n == 0) return;
  diag[0] = glm::inverse(diag[0]);
  for (std::size_t i = 1; i < n; ++i) {
    const mat3<W> m = lower[i] * diag[i - 1];
    diag[i] = glm::inverse(diag[i] - m * upper[i - 1]);
    rhs[i] -= m * rhs[i - 1];
  }
  rhs[n - 1] = diag[n - 1] * rhs[n - 1];
  for (std::size_t i = n - 1; i-- > 0;) rhs[i] = diag[i] * (rhs[i] - upper[i] * rhs[i + 1]);
}

/// The segment index i with knots[i] <= t < knots[i + 1], clamped to the
/// segments (t is assumed inside [knots.front(), knots.back()]).
template <class W> std::size_t segment_of(const std::vector<W>& knots, W t) {
  const auto it = std::upper_bound(knots.begin(), knots.end(), t);
  const std::size_t i = it == knots.begin() ? 0 : std::size_t(it - knots.begin()) - 1;
  return std::min(i, knots.size() - 2);
}

/// A C2 spline of rotations through keys q[i] at knots[i]: on each segment
/// q(t) = q[i] exp(r(t - knots[i])), r a cubic in the body-frame rotation
/// vector with r(0) = 0, r(dt) = rotvec[i]; the key angular rates are chosen
/// so that the angular acceleration is continuous at every interior knot
/// (the construction of scipy's RotationSpline).
template <class W> struct rotation_spline {
  std::vector<W> knots;
  std::vector<quat<W>> q;
  std::vector<vec3<W>> c1, c2, c3;  // r(s) = ((c3 s + c2) s + c1) s on each segment
  int iterations = 0;
  bool converged = false;

  struct sample {
    quat<W> rotation;
    vec3<W> rate, acceleration;  // world frame
  };

  /// Builds the spline from knots, key rotations and each segment's body
  /// rotation vector (rotvec[i] takes q[i] to q[i + 1]; |rotvec| < 2 pi).
  /// Newton's method on the continuity equations, to `tolerance` (relative
  /// to 1 + |omega|) within `max_iterations`; `converged` says if it got
  /// there.
  void build(std::vector<W> t, std::vector<quat<W>> keys, const std::vector<vec3<W>>& rotvec, end_condition ends,
             int max_iterations, W tolerance);

  /// The rotation (and its world-frame rate and acceleration) at t.
  sample at(W t, bool derivatives) const { return at(segment_of(knots, t), t, derivatives); }
  /// The same on segment i (knots[i] <= t <= knots[i + 1]), found by the caller.
  sample at(std::size_t i, W t, bool derivatives) const {
    const W s = t - knots[i];
    const vec3<W> r = ((c3[i] * s + c2[i]) * s + c1[i]) * s;
    sample out;
    out.rotation = q[i] * posetween::exp(r);
    if (derivatives) {
      const vec3<W> rd = (c3[i] * (W(3) * s) + c2[i] * W(2)) * s + c1[i];
      const vec3<W> rdd = c3[i] * (W(6) * s) + c2[i] * W(2);
      const mat3<W> jr = right_jacobian(r);
      out.rate = out.rotation.rotate(jr * rd);
      out.acceleration = out.rotation.rotate(jr * rdd + accel_nonlinear(r, rd));
    }
    return out;
  }
};

template <class W>
void rotation_spline<W>::build(std::vector<W> t, std::vector<quat<W>> keys, const std::vector<vec3<W>>& rotvec,
                               end_condition ends, int max_iterations, W tolerance) {
  knots = std::move(t);
  q = std::move(keys);
  const std::size_t m = knots.size();  // knots; m - 1 segments
  std::vector<W> dt(m - 1);
  std::vector<mat3<W>> jr(m - 1), ja(m - 1);
  for (std::size_t i = 0; i + 1 < m; ++i) {
    dt[i] = knots[i + 1] - knots[i];
    jr[i] = right_jacobian(rotvec[i]);
    ja[i] = right_jacobian_inverse(rotvec[i]);
  }
  // Key angular rates (body frame). Start from the chords; with `chord`
  // ends the first and the last stay there.
  std::vector<vec3<W>> w(m);
  for (std::size_t i = 0; i + 1 < m; ++i) w[i] = rotvec[i] / dt[i];
  w[m - 1] = rotvec[m - 2] / dt[m - 2];
  const bool natural = ends == end_condition::natural;
  const std::size_t first = natural ? 0 : 1, last = natural ? m - 1 : m - 2;  // unknown knots
  converged = true;
  iterations = 0;
  if (last + 1 > first && last < m) {
    const std::size_t n = last - first + 1;
    std::vector<mat3<W>> lower(n, mat3<W>(W(0))), diag(n), upper(n, mat3<W>(W(0)));
    std::vector<vec3<W>> rhs(n);
    converged = false;
    for (iterations = 1; iterations <= max_iterations; ++iterations) {
      // Residual F of the continuity equations at each unknown knot, and
      // its Jacobian (the non-linear term depends on the knot's own rate).
      for (std::size_t k = 0; k < n; ++k) {
        const std::size_t j = first + k;
        vec3<W> f(W(0));
        mat3<W> d(W(0));
        if (j > 0) {  // the segment before knot j: its end acceleration
          const std::size_t p = j - 1;
          const W h = W(1) / dt[p];
          const vec3<W> rd = ja[p] * w[j];
          lower[k] = jr[p] * (W(2) * h);
          f += lower[k] * w[j - 1] + w[j] * (W(4) * h) - rotvec[p] * (W(6) * h * h) + accel_nonlinear(rotvec[p], rd);
          d += mat3<W>(W(4) * h) + accel_nonlinear_jacobian(rotvec[p], rd) * ja[p];
        }
        if (j + 1 < m) {  // the segment after: its start acceleration, r''(0)
          const W h = W(1) / dt[j];
          upper[k] = ja[j] * (W(2) * h);
          f += w[j] * (W(4) * h) + upper[k] * w[j + 1] - rotvec[j] * (W(6) * h * h);
          d += mat3<W>(W(4) * h);
        }
        diag[k] = d;
        rhs[k] = -f;
      }
      solve_block_tridiagonal(lower, diag, upper, rhs);
      bool small = true;
      for (std::size_t k = 0; k < n; ++k) {
        vec3<W>& wj = w[first + k];
        wj += rhs[k];
        for (int c = 0; c < 3; ++c)
          small = small && std::abs(rhs[k][c]) <= tolerance * (W(1) + std::abs(wj[c]));
        if (!detail::finite(wj)) return;  // not converged
      }
      if (small) {
        converged = true;
        break;
      }
    }
    iterations = std::min(iterations, max_iterations);
  }
  c1.resize(m - 1);
  c2.resize(m - 1);
  c3.resize(m - 1);
  for (std::size_t i = 0; i + 1 < m; ++i) {
    const W h = dt[i];
    const vec3<W> rd_end = ja[i] * w[i + 1];
    c1[i] = w[i];
    c2[i] = (rotvec[i] * W(3) - w[i] * (W(2) * h) - rd_end * h) / (h * h);
    c3[i] = (rotvec[i] * W(-2) + w[i] * h + rd_end * h) / (h * h * h);
  }
}

/// A C2 cubic spline of points p[i] at knots[i] (Hermite form, the slopes
/// solved from the continuity of the second derivative).
template <class W> struct point_spline {
  std::vector<W> knots;
  std::vector<vec3<W>> p, v;  // positions and velocities at the knots

  void build(std::vector<W> t, std::vector<vec3<W>> points, end_condition ends) {
    knots = std::move(t);
    p = std::move(points);
    const std::size_t m = knots.size();
    v.assign(m, vec3<W>(W(0)));
    std::vector<mat3<W>> lower(m, mat3<W>(W(0))), diag(m, mat3<W>(W(0))), upper(m, mat3<W>(W(0)));
    // Row j: v[j-1]/h0 + 2 v[j] (1/h0 + 1/h1) + v[j+1]/h1 = 3 (s0/h0 + s1/h1)
    // with s the chord slopes; natural ends drop the missing side; chord
    // ends are rows v = chord slope.
    for (std::size_t j = 0; j < m; ++j) {
      const bool pinned = ends == end_condition::chord && (j == 0 || j + 1 == m);
      if (pinned) {
        const std::size_t s = j == 0 ? 0 : m - 2;
        diag[j] = mat3<W>(W(1));
        v[j] = (p[s + 1] - p[s]) / (knots[s + 1] - knots[s]);
        continue;
      }
      if (j > 0) {
        const W h = W(1) / (knots[j] - knots[j - 1]);
        lower[j] = mat3<W>(h);
        diag[j] += mat3<W>(W(2) * h);
        v[j] += (p[j] - p[j - 1]) * (W(3) * h * h);
      }
      if (j + 1 < m) {
        const W h = W(1) / (knots[j + 1] - knots[j]);
        upper[j] = mat3<W>(h);
        diag[j] += mat3<W>(W(2) * h);
        v[j] += (p[j + 1] - p[j]) * (W(3) * h * h);
      }
    }
    solve_block_tridiagonal(lower, diag, upper, v);
  }

  /// Position, velocity and acceleration at t on segment i (knots[i] <= t <= knots[i + 1]).
  void at(std::size_t i, W t, vec3<W>& pos, vec3<W>* vel, vec3<W>* acc) const {
    const W h = knots[i + 1] - knots[i], s = t - knots[i];
    const vec3<W> slope = (p[i + 1] - p[i]) / h;
    const vec3<W> a2 = (slope * W(3) - v[i] * W(2) - v[i + 1]) / h;
    const vec3<W> a3 = (v[i] + v[i + 1] - slope * W(2)) / (h * h);
    pos = p[i] + ((a3 * s + a2) * s + v[i]) * s;
    if (vel) *vel = (a3 * (W(3) * s) + a2 * W(2)) * s + v[i];
    if (acc) *acc = a3 * (W(6) * s) + a2 * W(2);
  }
};

}  // namespace detail
}  // namespace posetween
