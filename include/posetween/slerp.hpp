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
/// Numerics: the arc from atan2 (not acos); weights sin(k theta)/sin(theta)
/// written with sinc so that no threshold switches to lerp and nothing
/// divides by zero for equal or nearly equal inputs; computed in double for
/// float input; result renormalised (|q| - 1 within an ulp or two).
template <class T> quat<T> slerp(const quat<T>& a, const quat<T>& b, detail::scalar_of<T> t) {
  POSETWEEN_ASSERT(detail::is_unit(a) && detail::is_unit(b), "slerp: non-unit quaternion");
  using W = detail::wide<T>;
  if (t == T(0)) return a;
  const quat<T> bb = dot(a, b) < T(0) ? -b : b;
  if (t == T(1)) return bb;
  const W theta = W(2) * detail::half_arc<W>(a, bb);
  const W tw = W(t);
  const W inv_sinc = W(1) / detail::sinc(theta);
  const W wa = (W(1) - tw) * detail::sinc((W(1) - tw) * theta) * inv_sinc;
  const W wb = tw * detail::sinc(tw * theta) * inv_sinc;
  const W x = wa * W(a.x) + wb * W(bb.x), y = wa * W(a.y) + wb * W(bb.y);
  const W z = wa * W(a.z) + wb * W(bb.z), w = wa * W(a.w) + wb * W(bb.w);
  const W n = std::sqrt(x * x + y * y + z * z + w * w);
  return {T(x / n), T(y / n), T(z / n), T(w / n)};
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
