#pragma once
/// \file interpolate.hpp
/// Pose interpolation between two rigid motions: decoupled (slerp the
/// rotation, move a pivot point in a straight line) or screw (the SE(3)
/// geodesic).

#include <posetween/rigid.hpp>
#include <posetween/slerp.hpp>

namespace posetween {

/// How a pose moves from one key to the next.
enum class motion {
  /// The rotation turns by slerp while the pivot point travels on a straight
  /// line at constant speed: the motion an animator expects ("the centre
  /// glides, the body spins about it"). Depends on the pivot.
  decoupled,
  /// The screw motion: a constant-speed rotation about one fixed axis in
  /// space combined with a proportional slide along that axis (Chasles), the
  /// geodesic of SE(3). Independent of any pivot.
  screw
};

/// The pose at time t between pose a (t = 0) and pose b (t = 1).
/// decoupled: rotation slerp(a.rotation, b.rotation, t); the pivot point
/// `pivot` (in the object's own coordinates, the space a and b map from)
/// lands at (1 - t) a(pivot) + t b(pivot). For a = identity this is
/// p -> R(t)(p - c) + c + t (b(c) - c).
/// screw: a * exp(t log(a^-1 b)); `pivot` is ignored. Exact for pure
/// translations and pure rotations, continuous through zero rotation and up
/// to a half turn (at exactly a half turn see log of rigid).
/// Returns: exactly a at t = 0; b at t = 1, with the rotation's sign chosen
/// (b or -b) to continue the path, as in slerp. t outside [0, 1]
/// extrapolates the same motion.
/// Precondition: unit rotations.
template <class T>
rigid<T> interpolate(const rigid<T>& a, const rigid<T>& b, detail::scalar_of<T> t,
                     motion m = motion::decoupled, const vec3<T>& pivot = vec3<T>(0)) {
  if (t == T(0)) return a;
  if (t == T(1)) return {dot(a.rotation, b.rotation) < T(0) ? -b.rotation : b.rotation,
                         b.translation};
  if (m == motion::screw) return a * pow(a.inverse() * b, t);
  using W = detail::wide<T>;
  const quat<T> r = slerp(a.rotation, b.rotation, t);
  const vec3<W> ca = detail::cast<W>(a.apply(pivot)), cb = detail::cast<W>(b.apply(pivot));
  const vec3<W> c = ca + (cb - ca) * W(t);
  return {r, detail::cast<T>(c - detail::cast<W>(r.rotate(pivot)))};
}

}  // namespace posetween
