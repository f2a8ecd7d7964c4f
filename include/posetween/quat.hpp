#pragma once
/// \file quat.hpp
/// quat<T>: unit quaternions as rotations, with their algebra, exp/log and
/// conversions to matrices and to GLM.
///
/// Conventions: Hamilton product; a unit quaternion acts as the active
/// rotation p -> q p q* of column vectors in a right-handed frame; storage
/// order x, y, z, w (the memory order of glTF and GLM). q and -q are the
/// same rotation.

#include <algorithm>
#include <cmath>

#include <glm/gtc/quaternion.hpp>

#include <posetween/detail/horn.hpp>
#include <posetween/types.hpp>

namespace posetween {

/// A quaternion x i + y j + z k + w, used as a rotation when of unit norm.
/// An aggregate: `quat<double>{x, y, z, w}` lists the components in storage
/// order; prefer the named factories, which say their order.
template <class T> struct quat {
  static_assert(std::is_floating_point<T>::value,
                "posetween::quat needs a floating-point scalar");
  T x, y, z, w;

  /// The identity rotation (0, 0, 0, 1).
  static constexpr quat identity() { return {T(0), T(0), T(0), T(1)}; }
  /// The quaternion with the given components, in storage order.
  static constexpr quat from_xyzw(T x, T y, T z, T w) { return {x, y, z, w}; }
  /// The quaternion with the given components, scalar first.
  static constexpr quat from_wxyz(T w, T x, T y, T z) { return {x, y, z, w}; }
  /// The rotation by `angle_rad` (right-handed) about `axis`, which need not
  /// be of unit length. Precondition: axis is non-zero unless angle_rad is 0.
  static quat from_axis_angle(const vec3<T>& axis, T angle_rad);
  /// The rotation exp(v / 2): by |v| radians about v (Rodrigues vector).
  static quat from_rotation_vector(const vec3<T>& v);
  /// The rotation nearest to `m` in the Frobenius norm, for any 3x3 matrix:
  /// the rotation itself for a rotation matrix (at every angle, 0 to pi),
  /// the polar factor for a noisy one, the best proper rotation for a
  /// reflection. Numerics: Horn's 4x4 eigenproblem (Wahba's problem with
  /// B = m), so no branch on the trace and no sign guessing; error about
  /// 1e-16 rad in double for a rotation matrix.
  static quat from_matrix(const mat3<T>& m);
  /// The smallest rotation that turns direction `from` onto direction `to`
  /// (neither need be unit). For exactly opposite directions every half
  /// turn about a perpendicular axis is smallest; this picks the axis
  /// cross(from, e), e the coordinate axis least aligned with `from`.
  /// Precondition: both non-zero.
  static quat from_to(const vec3<T>& from, const vec3<T>& to);
  /// The same quaternion from GLM (whose constructor takes w first).
  static quat from_glm(const glm::qua<T>& q) { return {q.x, q.y, q.z, q.w}; }

  /// This quaternion as GLM's.
  glm::qua<T> to_glm() const { return glm::qua<T>(w, x, y, z); }
  /// The vector part (x, y, z).
  vec3<T> vec() const { return vec3<T>(x, y, z); }
  /// The Euclidean norm of the four components.
  T norm() const { return std::sqrt(x * x + y * y + z * z + w * w); }
  /// This quaternion scaled to unit norm. Precondition: non-zero.
  quat normalized() const;
  /// The conjugate (-x, -y, -z, w): the inverse rotation of a unit quaternion.
  quat conjugate() const { return {-x, -y, -z, w}; }
  /// The multiplicative inverse conjugate / |q|^2. Precondition: non-zero.
  quat inverse() const;
  /// The point p rotated by this unit quaternion (q p q*).
  vec3<T> rotate(const vec3<T>& p) const;
  /// The rotation matrix of this unit quaternion.
  mat3<T> matrix() const;
  /// The rotation angle in [0, pi] (of the shorter of q and -q).
  /// Numerics: 2 atan2(|v|, |w|), accurate to rounding at every angle,
  /// including tiny ones in float (acos of w is not).
  T angle() const;
  /// The unit rotation axis, oriented so that rotating by angle() about it
  /// is this rotation. Returns the zero vector for the identity, whose axis
  /// is undefined (no arbitrary choice is made up).
  vec3<T> axis() const;
};

using quatf = quat<float>;
using quatd = quat<double>;

/// The Hamilton product: a * b rotates by b, then by a.
template <class T> quat<T> operator*(const quat<T>& a, const quat<T>& b) {
  return {a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,
          a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z};
}

/// The negated quaternion: the same rotation.
template <class T> quat<T> operator-(const quat<T>& q) { return {-q.x, -q.y, -q.z, -q.w}; }

/// Component-wise equality (q and -q compare unequal; compare rotations
/// with angle_between in slerp.hpp).
template <class T> bool operator==(const quat<T>& a, const quat<T>& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z && a.w == b.w;
}
template <class T> bool operator!=(const quat<T>& a, const quat<T>& b) { return !(a == b); }

/// The 4-D dot product of the components.
template <class T> T dot(const quat<T>& a, const quat<T>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
}

/// The unit quaternion exp(v / 2) of a rotation vector v (angle |v| about v).
/// Numerics: sin(|v|/2)/|v| through a Taylor branch near 0, so tiny and zero
/// vectors are exact.
template <class T> quat<T> exp(const vec3<T>& v) {
  using W = detail::wide<T>;
  const vec3<W> vw = detail::cast<W>(v);
  const W half = detail::norm(vw) / W(2);
  const W k = detail::sinc(half) / W(2);
  return {T(vw.x * k), T(vw.y * k), T(vw.z * k), T(std::cos(half))};
}

/// The rotation vector of a unit quaternion: angle times unit axis, with the
/// angle in [0, pi] (q and -q give the same vector, except at exactly pi,
/// where v and -v are the same rotation and the sign of q's vector part
/// decides). The inverse of exp.
/// Numerics: the angle comes from atan2, a Taylor branch handles |v| -> 0.
template <class T> vec3<T> log(const quat<T>& q) {
  using W = detail::wide<T>;
  const W s = q.w < T(0) ? W(-1) : W(1);
  const vec3<W> v = detail::cast<W>(q.vec()) * s;
  const W w = W(q.w) * s;
  const W n = detail::norm(v);
  W k;
  if (n < std::sqrt(detail::eps<W>()) * w) {
    const W r = n / w;  // atan(r) / r = 1 - r^2 / 3 + ...
    k = W(2) / w * (W(1) - r * r / W(3));
  } else {
    k = W(2) * std::atan2(n, w) / n;
  }
  return detail::cast<T>(v * k);
}

/// The rotation by `t` times q's angle about q's axis (q to the power t along
/// the shorter arc): pow(q, 0) is the identity, pow(q, 1) is q's rotation.
template <class T> quat<T> pow(const quat<T>& q, detail::scalar_of<T> t) { return exp(log(q) * t); }

// ---------------------------------------------------------------------------

template <class T> quat<T> quat<T>::from_axis_angle(const vec3<T>& axis, T angle_rad) {
  using W = detail::wide<T>;
  const vec3<W> a = detail::cast<W>(axis);
  const W n = detail::norm(a);
  if (angle_rad == T(0)) return identity();
  POSETWEEN_ASSERT(n > W(0), "quat::from_axis_angle: zero axis with a non-zero angle");
  const W half = W(angle_rad) / W(2);
  const W k = std::sin(half) / n;
  return {T(a.x * k), T(a.y * k), T(a.z * k), T(std::cos(half))};
}

template <class T> quat<T> quat<T>::from_rotation_vector(const vec3<T>& v) {
  return posetween::exp(v);
}

template <class T> quat<T> quat<T>::from_matrix(const mat3<T>& m) {
  using W = detail::wide<T>;
  // A rotation to rounding (|m^T m - I| within 64 ulps, det > 0), the
  // common case: Shepperd's method (1978), from the largest of the four
  // squared components, is accurate to a few ulps there and ~30x cheaper
  // than the eigenvector below.
  {
    const auto r = [&](int row, int col) { return W(m[col][row]); };
    W off = 0;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        W d = r(0, i) * r(0, j) + r(1, i) * r(1, j) + r(2, i) * r(2, j) - (i == j ? W(1) : W(0));
        off += d * d;
      }
    const W det = r(0, 0) * (r(1, 1) * r(2, 2) - r(1, 2) * r(2, 1)) - r(0, 1) * (r(1, 0) * r(2, 2) - r(1, 2) * r(2, 0)) +
                  r(0, 2) * (r(1, 0) * r(2, 1) - r(1, 1) * r(2, 0));
    const W limit = W(64) * W(detail::eps<T>());
    if (det > W(0) && off <= limit * limit) {
      const W t = r(0, 0) + r(1, 1) + r(2, 2);
      W q[4];  // w, x, y, z
      if (t >= r(0, 0) && t >= r(1, 1) && t >= r(2, 2)) {
        const W w = std::sqrt(W(1) + t) / W(2), k = W(1) / (W(4) * w);
        q[0] = w, q[1] = (r(2, 1) - r(1, 2)) * k, q[2] = (r(0, 2) - r(2, 0)) * k, q[3] = (r(1, 0) - r(0, 1)) * k;
      } else if (r(0, 0) >= r(1, 1) && r(0, 0) >= r(2, 2)) {
        const W x = std::sqrt(W(1) + r(0, 0) - r(1, 1) - r(2, 2)) / W(2), k = W(1) / (W(4) * x);
        q[0] = (r(2, 1) - r(1, 2)) * k, q[1] = x, q[2] = (r(0, 1) + r(1, 0)) * k, q[3] = (r(0, 2) + r(2, 0)) * k;
      } else if (r(1, 1) >= r(2, 2)) {
        const W y = std::sqrt(W(1) - r(0, 0) + r(1, 1) - r(2, 2)) / W(2), k = W(1) / (W(4) * y);
        q[0] = (r(0, 2) - r(2, 0)) * k, q[1] = (r(0, 1) + r(1, 0)) * k, q[2] = y, q[3] = (r(1, 2) + r(2, 1)) * k;
      } else {
        const W z = std::sqrt(W(1) - r(0, 0) - r(1, 1) + r(2, 2)) / W(2), k = W(1) / (W(4) * z);
        q[0] = (r(1, 0) - r(0, 1)) * k, q[1] = (r(0, 2) + r(2, 0)) * k, q[2] = (r(1, 2) + r(2, 1)) * k, q[3] = z;
      }
      const W n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
      const W sign = q[0] < W(0) ? W(-1) : W(1);  // the w >= 0 representative
      return {T(q[1] * sign / n), T(q[2] * sign / n), T(q[3] * sign / n), T(q[0] * sign / n)};
    }
  }
  // Otherwise the nearest rotation: maximise trace(R^T m): Horn's matrix of S = m^T, and S[i][j] = m_ji is
  // GLM's m[i][j] (column i, row j).
  detail::cross_covariance<W> s{};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) s[i][j] = W(m[glm::length_t(i)][glm::length_t(j)]);
  W f2 = 0;
  for (const auto& row : s)
    for (const W v : row) f2 += v * v;
  // sqrt(3) |m|_F bounds the sum of singular values, the largest eigenvalue.
  const auto e = detail::horn_top(s, std::sqrt(W(3) * f2));
  const auto& q = e.q;
  const W sign = q[0] < W(0) ? W(-1) : W(1);  // report the w >= 0 representative
  return {T(q[1] * sign), T(q[2] * sign), T(q[3] * sign), T(q[0] * sign)};
}

template <class T> quat<T> quat<T>::from_to(const vec3<T>& from, const vec3<T>& to) {
  using W = detail::wide<T>;
  const W nf = detail::norm(detail::cast<W>(from)), nt = detail::norm(detail::cast<W>(to));
  POSETWEEN_ASSERT(nf > W(0) && nt > W(0), "quat::from_to: zero direction");
  const vec3<W> u = detail::cast<W>(from) / nf, v = detail::cast<W>(to) / nt;
  const vec3<W> h = u + v;  // the half-way direction; q = (u x h, u . h) / |h|
  const W nh = detail::norm(h);
  if (nh <= W(8) * detail::eps<W>()) {
    const vec3<W> au(std::abs(u.x), std::abs(u.y), std::abs(u.z));
    const vec3<W> e = (au.x <= au.y && au.x <= au.z) ? vec3<W>(1, 0, 0)
                      : (au.y <= au.z)               ? vec3<W>(0, 1, 0)
                                                     : vec3<W>(0, 0, 1);
    const vec3<W> axis = detail::cross(u, e);
    const vec3<W> a = axis / detail::norm(axis);
    return {T(a.x), T(a.y), T(a.z), T(0)};
  }
  const vec3<W> hu = h / nh;
  const vec3<W> c = detail::cross(u, hu);
  const quat<W> q = quat<W>{c.x, c.y, c.z, detail::dot(u, hu)}.normalized();
  return {T(q.x), T(q.y), T(q.z), T(q.w)};
}

template <class T> quat<T> quat<T>::normalized() const {
  const T n = norm();
  POSETWEEN_ASSERT(n > T(0), "quat::normalized: zero quaternion");
  return {x / n, y / n, z / n, w / n};
}

template <class T> quat<T> quat<T>::inverse() const {
  const T n2 = x * x + y * y + z * z + w * w;
  POSETWEEN_ASSERT(n2 > T(0), "quat::inverse: zero quaternion");
  return {-x / n2, -y / n2, -z / n2, w / n2};
}

template <class T> vec3<T> quat<T>::rotate(const vec3<T>& p) const {
  // p + 2 w (v x p) + 2 v x (v x p), with t = 2 v x p (18 multiplies).
  const vec3<T> v(x, y, z);
  const vec3<T> t = detail::cross(v, p) * T(2);
  return p + t * w + detail::cross(v, t);
}

template <class T> mat3<T> quat<T>::matrix() const {
  const T xx = x * x, yy = y * y, zz = z * z;
  const T xy = x * y, xz = x * z, yz = y * z;
  const T wx = w * x, wy = w * y, wz = w * z;
  mat3<T> m;  // GLM: m[column][row]
  m[0][0] = T(1) - T(2) * (yy + zz);
  m[0][1] = T(2) * (xy + wz);
  m[0][2] = T(2) * (xz - wy);
  m[1][0] = T(2) * (xy - wz);
  m[1][1] = T(1) - T(2) * (xx + zz);
  m[1][2] = T(2) * (yz + wx);
  m[2][0] = T(2) * (xz + wy);
  m[2][1] = T(2) * (yz - wx);
  m[2][2] = T(1) - T(2) * (xx + yy);
  return m;
}

template <class T> T quat<T>::angle() const {
  return T(2) * std::atan2(detail::norm(vec()), std::abs(w));
}

template <class T> vec3<T> quat<T>::axis() const {
  const T n = detail::norm(vec());
  if (n == T(0)) return vec3<T>(T(0));
  return vec() * ((w < T(0) ? T(-1) : T(1)) / n);
}

}  // namespace posetween
