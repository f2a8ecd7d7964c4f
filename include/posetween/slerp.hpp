#pragma once
/// \file slerp.hpp
/// Spherical linear interpolation of rotations (Shoemake 1985), its cheap
/// cousin nlerp, and the angle between two rotations.

#include <cmath>
#include <cstddef>
#include <type_traits>

#include <posetween/detail/kernels.hpp>
#include <posetween/quat.hpp>

namespace posetween {

namespace detail {

/// Tolerance of the "unit quaternion" precondition. It catches quaternions
/// that were never normalised, not rounding: one stored in float and used in
/// double is unit to 6e-8 only, and must pass.
template <class T> T unit_tolerance() { return T(1e-4); }

template <class T> bool is_unit(const quat<T>& q) {
  return std::abs(q.norm() - T(1)) <= unit_tolerance<T>();
}

/// Half the 4-D angle between unit quaternions a and b (in [0, pi/2]), as
/// atan2(|a - b|, |a + b|): accurate near 0 and near pi/2, where acos of the
/// dot product loses half the digits.
template <class W, class T> W half_arc(const quat<T>& a, const quat<T>& b) {
  const W dx = W(a.x) - W(b.x), dy = W(a.y) - W(b.y), dz = W(a.z) - W(b.z), dw = W(a.w) - W(b.w);
  const W sx = W(a.x) + W(b.x), sy = W(a.y) + W(b.y), sz = W(a.z) + W(b.z), sw = W(a.w) + W(b.w);
  return std::atan2(std::sqrt(dx * dx + dy * dy + dz * dz + dw * dw),
                    std::sqrt(sx * sx + sy * sy + sz * sz + sw * sw));
}

}  // namespace detail

/// The rotation angle in [0, pi] that takes rotation a to rotation b
/// (the angle of a* b); q and -q are the same rotation, so
/// angle_between(q, -q) is 0. Precondition: a and b unit.
/// Numerics: from atan2 of |a - b| and |a + b|, exact to rounding at every
/// angle (acos of the dot would lose half the digits near 0).
template <class T> T angle_between(const quat<T>& a, const quat<T>& b) {
  using W = detail::wide<T>;
  const quat<T> bb = dot(a, b) < T(0) ? -b : b;
  return T(W(4) * detail::half_arc<W>(a, bb));
}

namespace detail {

/// The slerp weights by libm: long double, and t outside [0, 1].
template <class W> void slerp_weights_libm(W d2, W s2, W t, W& wa, W& wb) {
  // r = tan(phi / 2) = d / s <= 1 (b is on a's side), so phi = 2 atan(r),
  // sin(phi) = 2 r / (1 + r^2) and cos(phi) = (1 - r^2) / (1 + r^2).
  const W r2 = d2 / s2, r = std::sqrt(r2);
  const W tp = W(2) * t * std::atan(r);
  wb = std::sin(tp) * (W(1) + r2) / (W(2) * r);
  wa = std::cos(tp) - (W(1) - r2) / (W(1) + r2) * wb;
}

inline void slerp_weights(double d2, double s2, double t, double& wa, double& wb) {
  if (!(t >= 0 && t <= 1)) return slerp_weights_libm(d2, s2, t, wa, wb);
  double h, inv_sin;
  kernel::half_arc(d2, s2, h, inv_sin);
  wb = kernel::sin_small(2 * t * h) * inv_sin;
  wa = kernel::sin_small(2 * (1 - t) * h) * inv_sin;
}
inline void slerp_weights(long double d2, long double s2, long double t, long double& wa, long double& wb) {
  slerp_weights_libm(d2, s2, t, wa, wb);
}

/// slerp in scalars of W (see slerp below for the numerics).
template <class T> quat<T> slerp_scalar(const quat<T>& a, const quat<T>& b, T t) {
  using W = wide<T>;
  if (t == T(0)) return a;
  const quat<T> bb = dot(a, b) < T(0) ? -b : b;
  if (t == T(1)) return bb;
  const W ax = W(a.x), ay = W(a.y), az = W(a.z), aw = W(a.w);
  const W bx = W(bb.x), by = W(bb.y), bz = W(bb.z), bw = W(bb.w);
  const W dx = ax - bx, dy = ay - by, dz = az - bz, dw = aw - bw;
  const W sx = ax + bx, sy = ay + by, sz = az + bz, sw = aw + bw;
  const W d2 = dx * dx + dy * dy + dz * dz + dw * dw, s2 = sx * sx + sy * sy + sz * sz + sw * sw;
  if (!(d2 > W(0))) return a;  // the same quaternion: every t gives it
  W wa, wb;
  slerp_weights(d2, s2, W(t), wa, wb);
  W x = wa * ax + wb * bx, y = wa * ay + wb * by, z = wa * az + wb * bz, w = wa * aw + wb * bw;
  const W k = (W(3) - (x * x + y * y + z * z + w * w)) / W(2);  // 1 / |q| to second order
  x *= k, y *= k, z *= k, w *= k;
  return {T(x), T(y), T(z), T(w)};
}

#if defined(POSETWEEN_LANE_PAIRS)
/// Four components in the two lanes of kernel::lane_pair.
struct quat_lanes {
  kernel::lane_pair x, y, z, w;
};

/// slerp_scalar's arithmetic in the two lanes of kernel::lane_pair, each t
/// in [0, 1], its branches as selects: slerp(a, b, t) lane by lane. dab:
/// dot(a, b) as slerp_scalar computes it (in T), for the short way. Written
/// out component by component: GCC at -O2 keeps loops over arrays in memory.
POSETWEEN_ALWAYS_INLINE inline quat_lanes slerp_lanes(const quat_lanes& a, const quat_lanes& b, kernel::lane_pair dab,
                                                      kernel::lane_pair t) {
  using v2 = kernel::lane_pair;
  using kernel::lane_select;
  const v2 zero{}, unit = zero + 1.0;
  // |a - b|^2 and |a + b|^2, swapped where b's other sign is the short way:
  // the same sums as from a and -b, off the dot's dependency chain.
  const v2 dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z, dw = a.w - b.w;
  const v2 sx = a.x + b.x, sy = a.y + b.y, sz = a.z + b.z, sw = a.w + b.w;
  const v2 m2 = (dx * dx + dy * dy) + (dz * dz + dw * dw), p2 = (sx * sx + sy * sy) + (sz * sz + sw * sw);
  const auto flip = dab < zero;
  const v2 d2 = lane_select(flip, p2, m2), s2 = lane_select(flip, m2, p2);
  const v2 side = lane_select(flip, -unit, unit);  // b or -b, exactly
  const quat_lanes bb{b.x * side, b.y * side, b.z * side, b.w * side};
  v2 h, inv_sin;
  kernel::half_arc(d2, s2, h, inv_sin);
  const v2 wb = kernel::sin_small(2.0 * t * h) * inv_sin, wa = kernel::sin_small(2.0 * (1.0 - t) * h) * inv_sin;
  const v2 x = wa * a.x + wb * bb.x, y = wa * a.y + wb * bb.y, z = wa * a.z + wb * bb.z, w = wa * a.w + wb * bb.w;
  const v2 k = (3.0 - ((x * x + y * y) + (z * z + w * w))) * 0.5;  // 1 / |q| to second order
  const auto at_a = (t == zero) | !(d2 > zero), at_b = t == unit;
  return {lane_select(at_a, a.x, lane_select(at_b, bb.x, x * k)), lane_select(at_a, a.y, lane_select(at_b, bb.y, y * k)),
          lane_select(at_a, a.z, lane_select(at_b, bb.z, z * k)), lane_select(at_a, a.w, lane_select(at_b, bb.w, w * k))};
}

/// slerp of quaternion i and i + 1 of each array, in the two lanes.
template <class T> void slerp_two(const quat<T>* a, const quat<T>* b, const T* t, quat<T>* out) {
  using v2 = kernel::lane_pair;
  const quat_lanes la{{double(a[0].x), double(a[1].x)}, {double(a[0].y), double(a[1].y)},
                      {double(a[0].z), double(a[1].z)}, {double(a[0].w), double(a[1].w)}};
  const quat_lanes lb{{double(b[0].x), double(b[1].x)}, {double(b[0].y), double(b[1].y)},
                      {double(b[0].z), double(b[1].z)}, {double(b[0].w), double(b[1].w)}};
  const quat_lanes q =
      slerp_lanes(la, lb, v2{double(dot(a[0], b[0])), double(dot(a[1], b[1]))}, v2{double(t[0]), double(t[1])});
  out[0] = {T(q.x[0]), T(q.y[0]), T(q.z[0]), T(q.w[0])};
  out[1] = {T(q.x[1]), T(q.y[1]), T(q.z[1]), T(q.w[1])};
}

/// slerp_scalar in double for t in [0, 1] (not 0) with the kernel's
/// arithmetic: scalars where GCC keeps them branch-free, lanes where it
/// would branch (the short way's sign, the half arc's reduction) and where
/// two values share a step (the two weights' sines in one polynomial).
template <class T> quat<T> slerp_one(const quat<T>& a, const quat<T>& b, double t) {
  using v2 = kernel::lane_pair;
  const double ax = a.x, ay = a.y, az = a.z, aw = a.w, bx = b.x, by = b.y, bz = b.z, bw = b.w;
  const double dx = ax - bx, dy = ay - by, dz = az - bz, dw = aw - bw;
  const double sx = ax + bx, sy = ay + by, sz = az + bz, sw = aw + bw;
  const double m2 = (dx * dx + dy * dy) + (dz * dz + dw * dw), p2 = (sx * sx + sy * sy) + (sz * sz + sw * sw);
  const v2 zero{};
  const auto flip = (zero + double(dot(a, b))) < zero;  // b's other sign is the short way
  const v2 ds2 = kernel::lane_select(flip, v2{p2, m2}, v2{m2, p2});
  const double d2 = ds2[0], s2 = ds2[1];
  const double side = kernel::lane_select(flip, zero - 1.0, zero + 1.0)[0];
  const double cx = side * bx, cy = side * by, cz = side * bz, cw = side * bw;
  if (t == 1) return {T(cx), T(cy), T(cz), T(cw)};
  if (!(d2 > 0)) return a;  // the same quaternion: every t gives it
  v2 h, inv_sin;
  kernel::half_arc(zero + d2, zero + s2, h, inv_sin);
  const v2 w = kernel::sin_small(2.0 * v2{t, 1.0 - t} * h) * inv_sin;  // w_b, w_a
  const double wb = w[0], wa = w[1];
  double x = wa * ax + wb * cx, y = wa * ay + wb * cy, z = wa * az + wb * cz, ww = wa * aw + wb * cw;
  const double k = (3.0 - ((x * x + y * y) + (z * z + ww * ww))) * 0.5;  // 1 / |q| to second order
  x *= k, y *= k, z *= k, ww *= k;
  return {T(x), T(y), T(z), T(ww)};
}
#endif

}  // namespace detail

/// Interpolates from a (t = 0) to b (t = 1) along the shorter great arc at
/// constant angular speed (Shoemake 1985). t outside [0, 1] extrapolates on
/// the same arc.
/// Returns: exactly a at t = 0; at t = 1 exactly b or -b, whichever ends the
/// short path (both are b's rotation; the sign keeps a sequence of frames
/// continuous in quaternion space). When a and b are exactly a half turn
/// apart (dot(a, b) == 0) both ways are equally short: slerp then heads for
/// b as given, so slerp(a, b, t) and slerp(a, -b, t) turn opposite ways.
/// Precondition: a and b unit.
/// Numerics: with d = |a - b| and s = |a + b| (b on a's side), d / s is
/// tan(phi / 2) of the arc phi between them: phi = 2 atan(d / s) is exact to
/// rounding at every angle (acos of the dot loses half the digits near 0),
/// sin(phi) = 2 d s / (d^2 + s^2) and cos(phi) = (s^2 - d^2) / (d^2 + s^2)
/// come free, and one sine and one cosine of t phi give both weights: w_b =
/// sin(t phi) / sin(phi), w_a = cos(t phi) - cos(phi) w_b (= sin((1 - t)
/// phi) / sin(phi)). Both sines are accurate to rounding however small phi
/// is, so their ratio is too; no threshold switches to lerp. In double (and
/// for float input, computed in double) with t in [0, 1], atan, sin and cos
/// are the polynomials of detail/kernels.hpp, each within an ulp, and with
/// GCC or Clang the whole computation is branch-free in SIMD lanes (random
/// arcs would mispredict its branches); glm::slerp calls libm's acos and
/// three sines. long double and t outside [0, 1] call libm. A final Newton
/// step keeps |q| - 1 within an ulp or two.
template <class T> quat<T> slerp(const quat<T>& a, const quat<T>& b, detail::scalar_of<T> t) {
  POSETWEEN_ASSERT(detail::is_unit(a) && detail::is_unit(b), "slerp: non-unit quaternion");
#if defined(POSETWEEN_LANE_PAIRS)
  if constexpr (std::is_same<detail::wide<T>, double>::value) {
    if (t > T(0) && t <= T(1)) return detail::slerp_one(a, b, double(t));
  }
#endif
  return detail::slerp_scalar(a, b, T(t));
}

/// slerp(a[i], b[i], t[i]) into out[i] for i < n: what a writer needs per
/// frame over many parts. The same results as slerp one by one; in double
/// and float with GCC or Clang, two at a time in SIMD lanes (SSE2 and up).
/// out may be a or b (in place); otherwise the arrays must not overlap.
/// Precondition: every a[i] and b[i] unit.
template <class T>
void slerp(const quat<T>* a, const quat<T>* b, const T* t, quat<T>* out, std::size_t n) {
  std::size_t i = 0;
#if defined(POSETWEEN_LANE_PAIRS)
  if constexpr (std::is_same<detail::wide<T>, double>::value) {
    for (; i + 2 <= n; i += 2) {
      if (t[i] >= T(0) && t[i] <= T(1) && t[i + 1] >= T(0) && t[i + 1] <= T(1))
        detail::slerp_two(a + i, b + i, t + i, out + i);
      else
        for (std::size_t j = i; j < i + 2; ++j) out[j] = slerp(a[j], b[j], t[j]);
    }
  }
#endif
  for (; i < n; ++i) out[i] = slerp(a[i], b[i], t[i]);
}

/// Normalised linear interpolation along the shorter way: the same path as
/// slerp but not at constant speed (the error in angle peaks at t = 1/2 and
/// grows with the cube of the total angle). Exactly a at t = 0.
/// Precondition: a and b unit and not exactly opposite rotations at t = 1/2.
template <class T> quat<T> nlerp(const quat<T>& a, const quat<T>& b, detail::scalar_of<T> t) {
  if (t == T(0)) return a;
  const quat<T> bb = dot(a, b) < T(0) ? -b : b;
  const T u = T(1) - t;
  return quat<T>{u * a.x + t * bb.x, u * a.y + t * bb.y, u * a.z + t * bb.z, u * a.w + t * bb.w}
      .normalized();
}

}  // namespace posetween
