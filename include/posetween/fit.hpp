#pragma once
/// \file fit.hpp
/// fit_rigid: the rigid (or similarity) transform that best maps one point
/// set onto another in the least-squares sense, with the diagnostics that
/// say how well it is determined.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include <posetween/detail/horn.hpp>
#include <posetween/detail/sym_eigen.hpp>
#include <posetween/rigid.hpp>

namespace posetween {

/// Why a fit is, or is not, a unique answer.
enum class fit_status {
  ok,              ///< unique best transform
  too_few_points,  ///< no points (or all weights zero)
  size_mismatch,   ///< source, target (and weights) differ in count
  non_finite,      ///< NaN or infinity in a coordinate or weight, a negative weight, or a translation past T's range
  degenerate       ///< the rotation is not unique (one point, coincident or collinear points)
};

/// The status as an identifier: "ok", "too_few_points", "size_mismatch",
/// "non_finite" or "degenerate".
inline const char* to_string(fit_status s) {
  switch (s) {
    case fit_status::ok: return "ok";
    case fit_status::too_few_points: return "too_few_points";
    case fit_status::size_mismatch: return "size_mismatch";
    case fit_status::non_finite: return "non_finite";
    case fit_status::degenerate: return "degenerate";
  }
  return "unknown";
}

/// A read-only view of `count` 3-D points laid out with `stride` scalars
/// from one point's x to the next (3 for packed x y z; more for interleaved
/// vertex buffers). Lets callers fit their own arrays without copying.
template <class T> struct point_view {
  const T* data = nullptr;
  std::size_t count = 0;
  std::size_t stride = 3;
  vec3<T> operator[](std::size_t i) const {
    const T* p = data + i * stride;
    return vec3<T>(p[0], p[1], p[2]);
  }
};

/// A view of packed vec3 points (GLM vectors are three packed scalars).
template <class T> point_view<T> view(const vec3<T>* points, std::size_t count) {
  return {count ? &points[0].x : nullptr, count, 3};
}
template <class T> point_view<T> view(const std::vector<vec3<T>>& points) {
  return view(points.data(), points.size());
}

/// Options of fit_rigid.
template <class T> struct fit_options {
  /// Per-point weights (non-negative), or null for all ones; weight_count
  /// must then equal the number of points.
  const T* weights = nullptr;
  std::size_t weight_count = 0;
  /// Also fit a uniform scale s (Umeyama 1991): x -> s R x + t.
  bool with_scale = false;
  /// Make a second pass over the points for the exact rms and max_error.
  /// Off, rms comes from the eigenvalue (inaccurate when rms is far below
  /// the objects' size) and max_error is NaN.
  bool residuals = true;
};

/// The result of fit_rigid. Maps a source point p to
/// scale * transform.rotation * p + transform.translation.
template <class T> struct fit_result {
  fit_status status = fit_status::too_few_points;
  rigid<T> transform = rigid<T>::identity();
  /// The fitted scale; 1 unless fit_options::with_scale.
  T scale = T(1);
  /// Root of the (weighted) mean squared distance between mapped source and
  /// target points, recomputed from the points.
  T rms = std::numeric_limits<T>::quiet_NaN();
  /// The largest distance between a mapped source point and its target.
  T max_error = std::numeric_limits<T>::quiet_NaN();
  /// The dimension (0 to 3) that the centred source points span, at the
  /// precision of T: 0 coincident, 1 collinear, 2 coplanar.
  int rank = 0;
  /// How well the rotation is determined: the gap between the two largest
  /// eigenvalues of Horn's matrix relative to the largest, in [0, 2]. 0 for
  /// a rotation that is not unique; small means barely determined (the
  /// rotation error grows as noise / uniqueness).
  T uniqueness = T(0);

  /// True if the fit is unique (status ok).
  explicit operator bool() const { return status == fit_status::ok; }
  /// The image of source point p under the fitted transform (with scale).
  vec3<T> apply(const vec3<T>& p) const {
    return transform.rotation.rotate(p) * scale + transform.translation;
  }
};

namespace detail {

/// Relative spread (RMS extent along a principal axis over the RMS radius)
/// below which a direction counts as empty. The covariance is accumulated in
/// W, so its eigenvalues carry an error of a few eps_W; their square roots,
/// the extents, then carry sqrt(eps_W): below 16 sqrt(eps_W) an extent is
/// indistinguishable from rounding.
template <class W> W rank_tolerance() { return W(16) * std::sqrt(eps<W>()); }

/// Absolute extent below which points stored in T at magnitude `m` are
/// indistinguishable from rounding of the input itself.
template <class T, class W> W input_resolution(W m) { return W(64) * W(eps<T>()) * m; }

/// First and second moments of two point sets about origins oa and ob.
template <class W> struct moments {
  W sw = 0;
  W sa[3] = {0, 0, 0}, sb[3] = {0, 0, 0};
  W aa[6] = {0, 0, 0, 0, 0, 0};  // xx xy xz yy yz zz
  W ab[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};  // a_i b_j, row-major
  W bb = 0;
  bool bad_weight = false;
};

/// The points are visited in groups of `lanes`, each point of a group
/// adding into its own set of sums: floating-point sums in one chain cannot
/// be reordered (so neither pipelined nor vectorised); independent chains
/// can. Summing the partial sums at the end changes rounding, not accuracy.
/// Below `lanes_from` points, one set of moment sums (kept in registers) is
/// faster.
constexpr std::size_t lanes = 4;
constexpr std::size_t lanes_from = 32;
/// From this many points, without weights, in double: pairs of doubles
/// (accumulate_pairs). Below it, at 8 points, they were no faster than one
/// set of sums (measured).
constexpr std::size_t pairs_from = lanes_from;

/// Calls one(i, l) for every point i < n, with l = i mod L its lane.
template <std::size_t L, class F> void for_each_in_lanes(std::size_t n, F&& one) {
  std::size_t i = 0;
  for (; i + L <= n; i += L)
    for (std::size_t l = 0; l < L; ++l) one(i + l, l);
  for (std::size_t l = 0; i < n; ++i, ++l) one(i, l);
}

/// One pass over the points: the moments about (oa, ob), in W.
template <class W, bool weighted, std::size_t L, class T>
moments<W> accumulate(const point_view<T>& from, const point_view<T>& to, const T* weights,
                      const vec3<W>& oa, const vec3<W>& ob) {
  W sw[L] = {}, sa[3][L] = {}, sb[3][L] = {}, aa[6][L] = {}, ab[9][L] = {}, bb[L] = {};
  bool bad = false;
  const std::size_t n = from.count;
  const auto one = [&](std::size_t i, std::size_t l) {
    const T* pa = from.data + i * from.stride;
    const T* pb = to.data + i * to.stride;
    W w = 1;
    if (weighted) {
      const T wi = weights[i];
      bad |= !(wi >= T(0)) || !std::isfinite(wi);
      w = W(wi);
    }
    const W ax = W(pa[0]) - oa.x, ay = W(pa[1]) - oa.y, az = W(pa[2]) - oa.z;
    const W bx = W(pb[0]) - ob.x, by = W(pb[1]) - ob.y, bz = W(pb[2]) - ob.z;
    const W wax = weighted ? w * ax : ax, way = weighted ? w * ay : ay, waz = weighted ? w * az : az;
    sw[l] += w;
    sa[0][l] += wax; sa[1][l] += way; sa[2][l] += waz;
    sb[0][l] += weighted ? w * bx : bx; sb[1][l] += weighted ? w * by : by; sb[2][l] += weighted ? w * bz : bz;
    aa[0][l] += wax * ax; aa[1][l] += wax * ay; aa[2][l] += wax * az;
    aa[3][l] += way * ay; aa[4][l] += way * az; aa[5][l] += waz * az;
    ab[0][l] += wax * bx; ab[1][l] += wax * by; ab[2][l] += wax * bz;
    ab[3][l] += way * bx; ab[4][l] += way * by; ab[5][l] += way * bz;
    ab[6][l] += waz * bx; ab[7][l] += waz * by; ab[8][l] += waz * bz;
    const W b2 = bx * bx + by * by + bz * bz;
    bb[l] += weighted ? w * b2 : b2;
  };
  for_each_in_lanes<L>(n, one);
  moments<W> m;
  m.bad_weight = bad;
  for (std::size_t l = 0; l < L; ++l) {
    m.sw += sw[l];
    m.bb += bb[l];
    for (int k = 0; k < 3; ++k) { m.sa[k] += sa[k][l]; m.sb[k] += sb[k][l]; }
    for (int k = 0; k < 6; ++k) m.aa[k] += aa[k][l];
    for (int k = 0; k < 9; ++k) m.ab[k] += ab[k][l];
  }
  return m;
}

/// Second pass: sum of w |s R (a - ca) - (b - cb)|^2 and the largest
/// squared distance (over points of non-zero weight).
template <class W, bool weighted, std::size_t L, class T>
void residuals(const point_view<T>& from, const point_view<T>& to, const T* weights,
               const mat3<W>& sr, const vec3<W>& ca, const vec3<W>& cb, W& sum, W& max2) {
  W se[L] = {}, mx[L] = {};
  const W r00 = sr[0][0], r01 = sr[1][0], r02 = sr[2][0];  // r_ij: row i, column j
  const W r10 = sr[0][1], r11 = sr[1][1], r12 = sr[2][1];
  const W r20 = sr[0][2], r21 = sr[1][2], r22 = sr[2][2];
  const std::size_t n = from.count;
  const T* pa = from.data;
  const T* pb = to.data;
  const auto one = [&](std::size_t i, std::size_t l) {
    const T* a = pa + i * from.stride;
    const T* b = pb + i * to.stride;
    const W ax = W(a[0]) - ca.x, ay = W(a[1]) - ca.y, az = W(a[2]) - ca.z;
    const W ex = r00 * ax + r01 * ay + r02 * az - (W(b[0]) - cb.x);
    const W ey = r10 * ax + r11 * ay + r12 * az - (W(b[1]) - cb.y);
    const W ez = r20 * ax + r21 * ay + r22 * az - (W(b[2]) - cb.z);
    const W e2 = ex * ex + ey * ey + ez * ez;
    const W w = weighted ? W(weights[i]) : W(1);
    se[l] += weighted ? w * e2 : e2;
    const W m2 = weighted ? (w > W(0) ? e2 : W(0)) : e2;
    mx[l] = mx[l] < m2 ? m2 : mx[l];
  };
  for_each_in_lanes<L>(n, one);
  sum = 0;
  max2 = 0;
  for (std::size_t l = 0; l < L; ++l) {
    sum += se[l];
    max2 = std::max(max2, mx[l]);
  }
}

#if defined(__GNUC__)
/// Two lanes of doubles as one SSE2 register (GCC and Clang vector
/// extensions; any target, lowered to scalars where there is no SIMD): the
/// passes below keep their sums in such pairs, two points at a time, so
/// they run as SIMD at -O2 as well as at -O3 (GCC vectorises the lane
/// arrays above only at -O3).
#define POSETWEEN_PAIRS 1
typedef double pair_of_doubles __attribute__((vector_size(16)));

template <class T> inline pair_of_doubles pair_at(const T* p0, const T* p1, std::size_t c, double origin) {
  return pair_of_doubles{double(p0[c]) - origin, double(p1[c]) - origin};
}
inline double sum_of(pair_of_doubles v) { return v[0] + v[1]; }

/// Pass 1 without weights, two points at a time (see accumulate).
template <class T>
moments<double> accumulate_pairs(const point_view<T>& from, const point_view<T>& to, const vec3<double>& oa,
                                 const vec3<double>& ob) {
  using v2 = pair_of_doubles;
  v2 sax{}, say{}, saz{}, sbx{}, sby{}, sbz{};
  v2 xx{}, xy{}, xz{}, yy{}, yz{}, zz{};
  v2 ab0{}, ab1{}, ab2{}, ab3{}, ab4{}, ab5{}, ab6{}, ab7{}, ab8{}, bb{};
  const std::size_t n = from.count;
  std::size_t i = 0;
  for (; i + 2 <= n; i += 2) {
    const T* a0 = from.data + i * from.stride;
    const T* a1 = a0 + from.stride;
    const T* b0 = to.data + i * to.stride;
    const T* b1 = b0 + to.stride;
    const v2 ax = pair_at(a0, a1, 0, oa.x), ay = pair_at(a0, a1, 1, oa.y), az = pair_at(a0, a1, 2, oa.z);
    const v2 bx = pair_at(b0, b1, 0, ob.x), by = pair_at(b0, b1, 1, ob.y), bz = pair_at(b0, b1, 2, ob.z);
    sax += ax; say += ay; saz += az;
    sbx += bx; sby += by; sbz += bz;
    xx += ax * ax; xy += ax * ay; xz += ax * az; yy += ay * ay; yz += ay * az; zz += az * az;
    ab0 += ax * bx; ab1 += ax * by; ab2 += ax * bz;
    ab3 += ay * bx; ab4 += ay * by; ab5 += ay * bz;
    ab6 += az * bx; ab7 += az * by; ab8 += az * bz;
    bb += bx * bx + by * by + bz * bz;
  }
  moments<double> m;
  const v2 sums[22] = {sax, say, saz, sbx, sby, sbz, xx, xy, xz, yy, yz, zz, ab0, ab1, ab2, ab3, ab4, ab5, ab6, ab7, ab8, bb};
  double* out[22] = {&m.sa[0], &m.sa[1], &m.sa[2], &m.sb[0], &m.sb[1], &m.sb[2], &m.aa[0], &m.aa[1], &m.aa[2],
                     &m.aa[3], &m.aa[4], &m.aa[5], &m.ab[0], &m.ab[1], &m.ab[2], &m.ab[3], &m.ab[4], &m.ab[5],
                     &m.ab[6], &m.ab[7], &m.ab[8], &m.bb};
  for (int k = 0; k < 22; ++k) *out[k] = sum_of(sums[k]);
  if (i < n) {  // the odd point out
    const point_view<T> fa{from.data + i * from.stride, 1, from.stride}, fb{to.data + i * to.stride, 1, to.stride};
    const moments<double> last = accumulate<double, false, 1>(fa, fb, static_cast<const T*>(nullptr), oa, ob);
    for (int k = 0; k < 3; ++k) m.sa[k] += last.sa[k], m.sb[k] += last.sb[k];
    for (int k = 0; k < 6; ++k) m.aa[k] += last.aa[k];
    for (int k = 0; k < 9; ++k) m.ab[k] += last.ab[k];
    m.bb += last.bb;
  }
  m.sw = double(n);
  return m;
}

/// Pass 2 without weights, two points at a time (see residuals).
template <class T>
void residuals_pairs(const point_view<T>& from, const point_view<T>& to, const mat3<double>& sr, const vec3<double>& ca,
                     const vec3<double>& cb, double& sum, double& max2) {
  using v2 = pair_of_doubles;
  const double r00 = sr[0][0], r01 = sr[1][0], r02 = sr[2][0];  // r_ij: row i, column j
  const double r10 = sr[0][1], r11 = sr[1][1], r12 = sr[2][1];
  const double r20 = sr[0][2], r21 = sr[1][2], r22 = sr[2][2];
  v2 se{}, mx{};
  const std::size_t n = from.count;
  std::size_t i = 0;
  for (; i + 2 <= n; i += 2) {
    const T* a0 = from.data + i * from.stride;
    const T* a1 = a0 + from.stride;
    const T* b0 = to.data + i * to.stride;
    const T* b1 = b0 + to.stride;
    const v2 ax = pair_at(a0, a1, 0, ca.x), ay = pair_at(a0, a1, 1, ca.y), az = pair_at(a0, a1, 2, ca.z);
    const v2 ex = r00 * ax + r01 * ay + r02 * az - pair_at(b0, b1, 0, cb.x);
    const v2 ey = r10 * ax + r11 * ay + r12 * az - pair_at(b0, b1, 1, cb.y);
    const v2 ez = r20 * ax + r21 * ay + r22 * az - pair_at(b0, b1, 2, cb.z);
    const v2 e2 = ex * ex + ey * ey + ez * ez;
    se += e2;
    mx = mx < e2 ? e2 : mx;
  }
  sum = sum_of(se);
  max2 = std::max(mx[0], mx[1]);
  if (i < n) {
    const point_view<T> fa{from.data + i * from.stride, 1, from.stride}, fb{to.data + i * to.stride, 1, to.stride};
    double s1 = 0, m1 = 0;
    residuals<double, false, 1>(fa, fb, static_cast<const T*>(nullptr), sr, ca, cb, s1, m1);
    sum += s1;
    max2 = std::max(max2, m1);
  }
}
#endif

}  // namespace detail

namespace detail {

/// For fit_rigid's overflow: the powers of two that bring the largest
/// coordinate to 2^64 and the heaviest weight below 1 (each 0 if already
/// there); false if a value is not finite or a weight negative, or if
/// neither needs scaling (then the overflow has another cause).
template <class T>
bool overflow_shifts(const point_view<T>& from, const point_view<T>& to, const fit_options<T>& options, int& shift,
                     int& weight_shift) {
  T big = T(0), heavy = T(0);
  for (std::size_t i = 0; i < from.count; ++i)
    for (int c = 0; c < 3; ++c) {
      const T a = std::abs(from[i][c]), b = std::abs(to[i][c]);
      if (!std::isfinite(a) || !std::isfinite(b)) return false;
      big = std::max({big, a, b});
    }
  for (std::size_t i = 0; options.weights && i < from.count; ++i) {
    if (!std::isfinite(options.weights[i]) || options.weights[i] < T(0)) return false;
    heavy = std::max(heavy, options.weights[i]);
  }
  int e = 0;
  std::frexp(big, &e);
  shift = std::max(0, e - 64);
  std::frexp(heavy, &e);
  weight_shift = std::max(0, e - 1);
  return shift > 0 || weight_shift > 0;
}

}  // namespace detail

/// The transform X (rigid, or similarity with fit_options::with_scale) that
/// minimises sum_i w_i |X(from[i]) - to[i]|^2, with the points given in the
/// same order.
///
/// Method: Horn's closed form (Horn 1987): one pass accumulates the
/// centroids and the 3x3 cross-covariance in double (for float input too),
/// about the first point so that coordinates far from the origin lose no
/// digits; the covariance is normalised by both sets' RMS radii, so every
/// tolerance is scale-free; the top eigenvector of Horn's symmetric 4x4
/// matrix is the rotation. Always a proper rotation: mirrored input gets the
/// best rotation, no reflection fix-up. The optional scale is Umeyama's
/// (1991). A second pass recomputes rms and max_error from the points.
///
/// Degenerate input still gets the best fit: translation exact and, among
/// the equally good rotations, the one nearest the identity: the identity
/// for a single point or coincident points (or a target collapsed to one
/// point), and for collinear points the smallest rotation that turns the
/// source line onto the target line. Coplanar points and three points are
/// not degenerate.
///
/// Returns: status too_few_points, size_mismatch or non_finite with the
/// identity transform; otherwise ok or degenerate with the best fit.
/// No allocation (except for moments that overflow: see fit_scaled).
template <class T>
fit_result<T> fit_rigid(const point_view<T>& from, const point_view<T>& to, const fit_options<T>& options = {});

namespace detail {

/// Pass 1: the moments about (oa, ob), by the fastest summation for the
/// input (pairs of doubles, lanes, or one set of sums for few points).
template <class T, class W>
moments<W> first_pass(const point_view<T>& from, const point_view<T>& to, const T* w, const vec3<W>& oa,
                      const vec3<W>& ob) {
  const bool many = from.count >= lanes_from;
#ifdef POSETWEEN_PAIRS
  if constexpr (std::is_same<W, double>::value)
    if (!w && from.count >= pairs_from) return accumulate_pairs(from, to, oa, ob);
#endif
  return w ? (many ? accumulate<W, true, lanes>(from, to, w, oa, ob) : accumulate<W, true, 1>(from, to, w, oa, ob))
           : (many ? accumulate<W, false, lanes>(from, to, w, oa, ob) : accumulate<W, false, 1>(from, to, w, oa, ob));
}

/// True if a moment (or an origin) is not finite, or a weight bad.
template <class W> bool overflowed(const moments<W>& mo, const vec3<W>& oa, const vec3<W>& ob) {
  W check = mo.sw + mo.bb;
  for (int k = 0; k < 3; ++k) check += mo.sa[k] + mo.sb[k];
  for (int k = 0; k < 6; ++k) check += mo.aa[k];
  for (int k = 0; k < 9; ++k) check += mo.ab[k];
  return mo.bad_weight || !std::isfinite(check) || !finite(oa) || !finite(ob);
}

/// fit_rigid of finite points so large (beyond 1e154 in double) or weights
/// so heavy that their moments overflow: the fit of the points scaled by a
/// power of two, which is exact, scaled back; non_finite when the input is
/// not finite or the answer is beyond T.
template <class T>
fit_result<T> fit_scaled(const point_view<T>& from, const point_view<T>& to, const fit_options<T>& options,
                         bool bad_weight) {
  fit_result<T> out;
  out.status = fit_status::non_finite;
  int shift = 0, weight_shift = 0;
  if (bad_weight || !overflow_shifts(from, to, options, shift, weight_shift)) return out;
  const std::size_t n = from.count;
  std::vector<vec3<T>> a(n), b(n);
  std::vector<T> wt;
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) {
      a[i][c] = std::ldexp(from[i][c], -shift);
      b[i][c] = std::ldexp(to[i][c], -shift);
    }
  fit_options<T> scaled = options;
  if (options.weights) {
    for (std::size_t i = 0; i < n; ++i) wt.push_back(std::ldexp(options.weights[i], -weight_shift));
    scaled.weights = wt.data();
  }
  fit_result<T> r = fit_rigid(view(a), view(b), scaled);
  for (int c = 0; c < 3; ++c) r.transform.translation[c] = std::ldexp(r.transform.translation[c], shift);
  r.rms = std::ldexp(r.rms, shift);
  r.max_error = std::ldexp(r.max_error, shift);
  // Points near the largest double can need a translation past it (the
  // fuzzer's 1.8e308 corners): an answer T cannot hold.
  return finite(r.transform.translation) ? r : out;
}

/// The centred moments: centroids, the source covariance caa, the
/// cross-covariance cab = sum w (a - ma)(b - mb)^T / sw, and the RMS radii.
template <class W> struct centred_moments {
  vec3<W> ca, cb;  // the centroids
  std::array<std::array<W, 3>, 3> caa{};
  cross_covariance<W> cab{};
  W ra2 = 0, rb2 = 0, ra = 0, rb = 0;
};

template <class W> centred_moments<W> centre(const moments<W>& mo, const vec3<W>& oa, const vec3<W>& ob) {
  centred_moments<W> c;
  const W sw = mo.sw;
  const vec3<W> ma(mo.sa[0] / sw, mo.sa[1] / sw, mo.sa[2] / sw);
  const vec3<W> mb(mo.sb[0] / sw, mo.sb[1] / sw, mo.sb[2] / sw);
  auto& caa = c.caa;
  caa[0][0] = mo.aa[0] / sw - ma.x * ma.x;
  caa[0][1] = caa[1][0] = mo.aa[1] / sw - ma.x * ma.y;
  caa[0][2] = caa[2][0] = mo.aa[2] / sw - ma.x * ma.z;
  caa[1][1] = mo.aa[3] / sw - ma.y * ma.y;
  caa[1][2] = caa[2][1] = mo.aa[4] / sw - ma.y * ma.z;
  caa[2][2] = mo.aa[5] / sw - ma.z * ma.z;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      c.cab[i][j] = mo.ab[3 * i + j] / sw - ma[glm::length_t(i)] * mb[glm::length_t(j)];
  c.ra2 = std::max(W(0), caa[0][0] + caa[1][1] + caa[2][2]);
  c.rb2 = std::max(W(0), mo.bb / sw - dot(mb, mb));
  c.ra = std::sqrt(c.ra2), c.rb = std::sqrt(c.rb2);
  c.ca = oa + ma, c.cb = ob + mb;
  return c;
}

/// The dimension the centred source spans, at the resolution of the input
/// (stored in T) and of W; for rank 1, `line` is its direction.
/// With mu1 >= mu2 >= mu3 the eigenvalues of caa, e2 = sum of its 2x2
/// principal minors and e3 = det: mu2 lies in [e2 / 3 tr, 3 e2 / tr] and
/// mu3 in [e3 / e2, 3 e3 / e2], which decides most inputs without an eigen
/// decomposition; the rest (flat, thin or collinear sets) get one.
template <class T, class W> int source_rank(const centred_moments<W>& c, std::array<W, 3>& line) {
  const W resolution = input_resolution<T>(norm(c.ca) + c.ra);
  if (!(c.ra > resolution)) return 0;
  const auto& caa = c.caa;
  const W floor = std::max(rank_tolerance<W>() * c.ra, resolution);
  const W f2 = floor * floor;
  const W e2 = caa[0][0] * caa[1][1] - caa[0][1] * caa[0][1] + caa[0][0] * caa[2][2] - caa[0][2] * caa[0][2] +
               caa[1][1] * caa[2][2] - caa[1][2] * caa[1][2];
  const W e3 = caa[0][0] * (caa[1][1] * caa[2][2] - caa[1][2] * caa[1][2]) -
               caa[0][1] * (caa[0][1] * caa[2][2] - caa[1][2] * caa[0][2]) +
               caa[0][2] * (caa[0][1] * caa[1][2] - caa[1][1] * caa[0][2]);
  if (e2 > W(12) * f2 * c.ra2 && e3 > W(4) * f2 * e2) return 3;
  if (e2 > W(12) * f2 * c.ra2 && W(12) * e3 < f2 * e2) return 2;  // mu2 > 4 floor^2, mu3 < floor^2 / 4
  const auto e = sym_eigen<W, 3>(caa);
  line = e.vectors[0];
  int rank = 0;
  for (std::size_t k = 0; k < 3; ++k) rank += std::sqrt(std::max(W(0), e.values[k])) > floor ? 1 : 0;
  return std::max(rank, 1);
}

/// The rotation (w, x, y, z) and its uniqueness: Horn's top eigenvector for
/// rank >= 2; for collinear points the smallest rotation that turns the
/// source line onto the target direction d = sum w (a.u) b; else the
/// identity. w >= 0.
template <class W>
std::array<W, 4> best_rotation(const centred_moments<W>& c, int rank, bool target_collapsed,
                               const std::array<W, 3>& line, W& uniqueness) {
  std::array<W, 4> q{W(1), W(0), W(0), W(0)};
  uniqueness = 0;
  if (rank >= 2 && !target_collapsed) {
    cross_covariance<W> s = c.cab;
    const W k = W(1) / (c.ra * c.rb);
    for (auto& row : s)
      for (auto& v : row) v *= k;
    // Normalised, the largest eigenvalue is at most 1 (Cauchy-Schwarz).
    const auto e = horn_top(s, W(1));
    q = e.q;
    uniqueness = e.lambda1 > W(0) ? (e.lambda1 - e.lambda2) / e.lambda1 : W(0);
  } else if (rank == 1 && !target_collapsed) {
    const auto& cab = c.cab;
    const vec3<W> u(line[0], line[1], line[2]);
    const vec3<W> d(u.x * cab[0][0] + u.y * cab[1][0] + u.z * cab[2][0],
                    u.x * cab[0][1] + u.y * cab[1][1] + u.z * cab[2][1],
                    u.x * cab[0][2] + u.y * cab[1][2] + u.z * cab[2][2]);
    if (norm(d) > rank_tolerance<W>() * c.ra * c.rb) {
      const quat<W> r = quat<W>::from_to(u, d);
      q = {r.w, r.x, r.y, r.z};
    }
  }
  if (q[0] < W(0))
    for (auto& v : q) v = -v;
  return q;
}

/// Pass 2: the sum of w |sR (a - ca) - (b - cb)|^2 and the largest squared
/// distance.
template <class T, class W>
void second_pass(const point_view<T>& from, const point_view<T>& to, const T* w, const mat3<W>& sr,
                 const vec3<W>& ca, const vec3<W>& cb, W& se, W& emax) {
#ifdef POSETWEEN_PAIRS
  if constexpr (std::is_same<W, double>::value)
    if (!w) return residuals_pairs(from, to, sr, ca, cb, se, emax);
#endif
  if (w) residuals<W, true, lanes>(from, to, w, sr, ca, cb, se, emax);
  else residuals<W, false, lanes>(from, to, w, sr, ca, cb, se, emax);
}

}  // namespace detail

/// fit_rigid: the steps above, in order.
template <class T>
fit_result<T> fit_rigid(const point_view<T>& from, const point_view<T>& to, const fit_options<T>& options) {
  static_assert(std::is_floating_point<T>::value, "fit_rigid needs a floating-point scalar");
  using W = detail::wide<T>;
  fit_result<T> out;
  const std::size_t n = from.count;
  if (n != to.count || (options.weights && options.weight_count != n)) {
    out.status = fit_status::size_mismatch;
    return out;
  }
  if (n == 0) return out;  // too_few_points

  // Pass 1: moments about the first points (the shift keeps the digits of
  // coordinates far from the origin; Welford updates would cost a division
  // per point).
  const vec3<W> oa = detail::cast<W>(from[0]), ob = detail::cast<W>(to[0]);
  const T* w = options.weights;
  const detail::moments<W> mo = detail::first_pass(from, to, w, oa, ob);
  if (detail::overflowed(mo, oa, ob)) return detail::fit_scaled(from, to, options, mo.bad_weight);
  if (!(mo.sw > W(0))) return out;  // too_few_points: all weights zero

  const detail::centred_moments<W> c = detail::centre(mo, oa, ob);
  std::array<W, 3> line{W(1), W(0), W(0)};
  const int rank = detail::source_rank<T>(c, line);
  const bool target_collapsed = !(c.rb > detail::input_resolution<T>(detail::norm(c.cb) + c.rb));
  W uniqueness = 0;
  const std::array<W, 4> q = detail::best_rotation(c, rank, target_collapsed, line, uniqueness);
  const quat<W> rw = quat<W>{q[1], q[2], q[3], q[0]}.normalized();
  const mat3<W> r = rw.matrix();

  // The alignment trace(R^T C_ba) = sum R_ji C_ij; the scale (Umeyama
  // 1991, eq. 42) is alignment / ra^2.
  W alignment = 0;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) alignment += r[glm::length_t(i)][glm::length_t(j)] * c.cab[i][j];
  // A source of no spread at its precision (rank 0) has no scale to fit:
  // 1 (the fuzzer found weights 1e308 apart whose ratio overflowed).
  const W s = options.with_scale && rank > 0 && c.ra > W(0) ? alignment / c.ra2 : W(1);
  const vec3<W> t = c.cb - r * c.ca * s;

  out.status = (rank >= 2 && !target_collapsed) ? fit_status::ok : fit_status::degenerate;
  out.rank = rank;
  out.uniqueness = T(uniqueness);
  out.scale = T(s);
  out.transform = {quat<T>{T(rw.x), T(rw.y), T(rw.z), T(rw.w)}, detail::cast<T>(t)};
  if (options.residuals) {  // pass 2: residuals about the centroids, s R (a - ca) - (b - cb)
    W se = 0, emax = 0;
    detail::second_pass(from, to, w, r * s, c.ca, c.cb, se, emax);
    out.rms = T(std::sqrt(se / mo.sw));
    out.max_error = T(std::sqrt(emax));
  } else {
    // |sR a - b|^2 summed = s^2 ra^2 + rb^2 - 2 s trace(R^T C_ba), per weight.
    out.rms = T(std::sqrt(std::max(W(0), s * s * c.ra2 + c.rb2 - W(2) * s * alignment)));
  }
  return out;
}

/// fit_rigid over packed arrays of `count` points each.
template <class T>
fit_result<T> fit_rigid(const vec3<T>* from, const vec3<T>* to, std::size_t count,
                        const fit_options<T>& options = {}) {
  return fit_rigid(view(from, count), view(to, count), options);
}

/// fit_rigid over two vectors; their sizes must match (else size_mismatch).
template <class T>
fit_result<T> fit_rigid(const std::vector<vec3<T>>& from, const std::vector<vec3<T>>& to,
                        const fit_options<T>& options = {}) {
  return fit_rigid(view(from), view(to), options);
}

}  // namespace posetween
