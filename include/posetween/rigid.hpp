#pragma once
/// \file rigid.hpp
/// rigid<T>: a proper rigid transform p -> rotation * p + translation, its
/// algebra, 4x4 matrix conversions, and the SE(3) exponential and logarithm.

#include <cmath>

#include <posetween/quat.hpp>

namespace posetween {

/// A rigid motion (rotation, then translation): apply(p) = rotation * p +
/// translation. `a * b` applies b first, then a. An aggregate:
/// `rigid<double>{q, t}`. Precondition everywhere: rotation is unit.
template <class T> struct rigid {
  static_assert(std::is_floating_point<T>::value,
                "posetween::rigid needs a floating-point scalar");
  quat<T> rotation;
  vec3<T> translation;

  /// The identity motion.
  static rigid identity() { return {quat<T>::identity(), vec3<T>(T(0))}; }
  /// The pure translation by t.
  static rigid from_translation(const vec3<T>& t) { return {quat<T>::identity(), t}; }
  /// The rotation q about the point `center` (which stays fixed).
  static rigid about(const quat<T>& q, const vec3<T>& center) {
    return {q, center - q.rotate(center)};
  }
  /// The rigid part of a 4x4 matrix: the nearest rotation of its upper-left
  /// 3x3 block (see quat::from_matrix) and its last column as translation.
  /// The bottom row is ignored. Precondition: m is affine.
  static rigid from_matrix(const mat4<T>& m) {
    const mat3<T> r(m);
    return {quat<T>::from_matrix(r), vec3<T>(m[3][0], m[3][1], m[3][2])};
  }

  /// The image rotation * p + translation of point p.
  vec3<T> apply(const vec3<T>& p) const { return rotation.rotate(p) + translation; }
  /// The image of direction d (rotation only).
  vec3<T> apply_vector(const vec3<T>& d) const { return rotation.rotate(d); }
  /// The inverse motion: p -> rotation* (p - translation).
  rigid inverse() const {
    const quat<T> r = rotation.conjugate();
    return {r, -r.rotate(translation)};
  }
  /// The 4x4 homogeneous matrix (GLM, column-major; translation in column 3).
  mat4<T> matrix() const {
    const mat3<T> r = rotation.matrix();
    mat4<T> m(r);
    m[3] = glm::vec<4, T>(translation, T(1));
    return m;
  }
};

using rigidf = rigid<float>;
using rigidd = rigid<double>;

/// Composition: (a * b).apply(p) == a.apply(b.apply(p)).
template <class T> rigid<T> operator*(const rigid<T>& a, const rigid<T>& b) {
  return {a.rotation * b.rotation, a.rotation.rotate(b.translation) + a.translation};
}

/// An element of se(3), the tangent of a rigid motion: `omega` the rotation
/// vector (angle times axis), `v` the translational part, so that the motion
/// exp(s * xi) for s in [0, 1] is a screw: a rotation about a fixed axis
/// with a proportional slide along it (Murray, Li & Sastry 1994, ch. 2.3).
template <class T> struct twist {
  vec3<T> omega;
  vec3<T> v;
};

namespace detail {

/// (1 - cos x) / x^2 = sinc(x/2)^2 / 2, without cancellation.
template <class W> W se3_a(W x) {
  const W s = sinc(x / W(2));
  return s * s / W(2);
}
/// (x - sin x) / x^3, with a Taylor branch where the difference cancels.
template <class W> W se3_b(W x) {
  const W x2 = x * x;
  if (x < W(0.1))  // truncation below 1e-16 relative: next term x^8 / 39916800
    return W(1) / W(6) - x2 * (W(1) / W(120) - x2 * (W(1) / W(5040) - x2 / W(362880)));
  return (x - std::sin(x)) / (x2 * x);
}
/// (1 - (x/2) cot(x/2)) / x^2, the coefficient of [w]^2 in V^-1; finite on
/// [0, pi], Taylor branch near 0.
template <class W> W se3_c(W x) {
  const W x2 = x * x;
  if (x < W(0.1))
    return W(1) / W(12) + x2 * (W(1) / W(720) + x2 * (W(1) / W(30240) + x2 / W(1209600)));
  const W h = x / W(2);
  return (W(1) - h * std::cos(h) / std::sin(h)) / x2;
}

}  // namespace detail

/// The rigid motion exp(xi): rotation exp(omega), translation V(omega) v with
/// V = I + a [omega]x + b [omega]x^2 (Murray, Li & Sastry 1994, eq. 2.36).
/// Numerics: a and b through Taylor branches near omega = 0, so a pure
/// translation (omega = 0) is exact; computed in double for float.
template <class T> rigid<T> exp(const twist<T>& xi) {
  using W = detail::wide<T>;
  const vec3<W> w = detail::cast<W>(xi.omega), v = detail::cast<W>(xi.v);
  const W th = detail::norm(w);
  const vec3<W> wv = detail::cross(w, v);
  const vec3<W> p = v + wv * detail::se3_a(th) + detail::cross(w, wv) * detail::se3_b(th);
  return {exp(xi.omega), detail::cast<T>(p)};
}

/// The twist of a rigid motion, with rotation angle |omega| in [0, pi]: the
/// inverse of exp. At exactly a half turn both senses of the screw are
/// shortest; the sign of the rotation's vector part picks one (see log of
/// quat). Numerics: V^-1 = I - [omega]x / 2 + c [omega]x^2 with c finite up
/// to pi and a Taylor branch near 0; computed in double for float.
template <class T> twist<T> log(const rigid<T>& x) {
  using W = detail::wide<T>;
  const vec3<T> omega = log(x.rotation);
  const vec3<W> w = detail::cast<W>(omega), p = detail::cast<W>(x.translation);
  const W th = detail::norm(w);
  const vec3<W> wp = detail::cross(w, p);
  const vec3<W> v = p - wp / W(2) + detail::cross(w, wp) * detail::se3_c(th);
  return {omega, detail::cast<T>(v)};
}

/// The motion x scaled along its screw: exp(t log x). pow(x, 0) is the
/// identity and pow(x, 1) is x (to rounding); pow(x, 1/2) applied twice is x.
template <class T> rigid<T> pow(const rigid<T>& x, detail::scalar_of<T> t) {
  const twist<T> xi = log(x);
  return exp(twist<T>{xi.omega * t, xi.v * t});
}

}  // namespace posetween
