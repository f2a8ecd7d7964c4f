#pragma once
/// \file slerp.hpp
/// Spherical linear interpolation of rotations (Shoemake 1985), its cheap
/// cousin nlerp, and the angle between two rotations.

#include <cmath>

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

/// Interpolates from a (t = 0) to b (t = 1) along the shorter great arc at
/// constant angular speed (Shoemake 1985). t outside [0, 1] extrapolates on
/// the same arc.
/// Returns: exactly a at t = 0; at t = 1 exactly b or -b, whichever ends the
/// short path (both are b's rotation; the sign keeps a sequence of frames
/// continuous in quaternion space). When a and b are exactly a half turn
/// apart (dot(a, b) == 0) both ways are equally short: slerp then heads for
/// b as given, so slerp(a, b, t) and slerp(a, -b, t) turn opposite ways.
/// Precondition: a and b unit.
/// Numerics: with d = |a - b| and s = |a + b| (b on a's side), r = d / s is
/// tan(phi / 2) of the arc phi between them: phi = 2 atan(r) is exact to
/// rounding at every angle (acos of the dot loses half the digits near 0),
/// sin(phi) = 2r / (1 + r^2) and cos(phi) = (1 - r^2) / (1 + r^2) come
/// free, and one sincos of t phi gives both weights: w_b = sin(t phi) /
/// sin(phi), w_a = cos(t phi) - cos(phi) w_b (= sin((1 - t) phi) /
/// sin(phi)). Both sines are accurate to rounding however small phi is, so
/// their ratio is too; no threshold switches to lerp. One square root, one
/// atan, one sincos (glm::slerp: an acos and three sines). Computed in
/// double for float input; a final Newton step keeps |q| - 1 within an ulp
/// or two.
template <class T> quat<T> slerp(const quat<T>& a, const quat<T>& b, detail::scalar_of<T> t) {
  POSETWEEN_ASSERT(detail::is_unit(a) && detail::is_unit(b), "slerp: non-unit quaternion");
  using W = detail::wide<T>;
  if (t == T(0)) return a;
  const quat<T> bb = dot(a, b) < T(0) ? -b : b;
  if (t == T(1)) return bb;
  const W ax = W(a.x), ay = W(a.y), az = W(a.z), aw = W(a.w);
  const W bx = W(bb.x), by = W(bb.y), bz = W(bb.z), bw = W(bb.w);
  const W dx = ax - bx, dy = ay - by, dz = az - bz, dw = aw - bw;
  const W sx = ax + bx, sy = ay + by, sz = az + bz, sw = aw + bw;
  const W d2 = dx * dx + dy * dy + dz * dz + dw * dw, s2 = sx * sx + sy * sy + sz * sz + sw * sw;
  if (!(d2 > W(0))) return a;  // the same quaternion: every t gives it
  // r = tan(phi / 2) = d / s <= 1 (b is on a's side), so phi = 2 atan(r),
  // sin(phi) = 2 r / (1 + r^2) and cos(phi) = (1 - r^2) / (1 + r^2).
  const W r2 = d2 / s2, r = std::sqrt(r2);
  const W tp = W(2) * W(t) * std::atan(r);
  const W wb = std::sin(tp) * (W(1) + r2) / (W(2) * r);
  const W wa = std::cos(tp) - (W(1) - r2) / (W(1) + r2) * wb;
  W x = wa * ax + wb * bx, y = wa * ay + wb * by, z = wa * az + wb * bz, w = wa * aw + wb * bw;
  const W k = (W(3) - (x * x + y * y + z * z + w * w)) / W(2);  // 1 / |q| to second order
  x *= k, y *= k, z *= k, w *= k;
  return {T(x), T(y), T(z), T(w)};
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
