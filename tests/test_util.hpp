#pragma once
// Shared helpers of the unit tests: seeded random poses, reference
// conversions to Eigen, and comparisons done on the group (the angle between
// rotations), never component-wise.

#include <cmath>
#include <random>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <posetween/posetween.hpp>

namespace pt_test {

using namespace posetween;

/// Tolerance by scalar: the double figure, or the float one.
template <class T> constexpr double tol(double for_double, double for_float) {
  return sizeof(T) >= sizeof(double) ? for_double : for_float;
}

constexpr unsigned seed = 20261213;

inline std::mt19937_64& rng() {
  static std::mt19937_64 g(seed);  // fixed seed, reset per test case: failures repeat
  return g;
}

inline double uniform(double lo = -1, double hi = 1) {
  return std::uniform_real_distribution<double>(lo, hi)(rng());
}

/// A uniformly distributed rotation (Shoemake, Graphics Gems III), in double.
inline quatd random_rotation() {
  const double u1 = uniform(0, 1), u2 = uniform(0, 2 * M_PI), u3 = uniform(0, 2 * M_PI);
  const double a = std::sqrt(1 - u1), b = std::sqrt(u1);
  return quatd::from_xyzw(a * std::sin(u2), a * std::cos(u2), b * std::sin(u3), b * std::cos(u3));
}

inline vec3<double> random_vector(double scale = 1) {
  return vec3<double>(uniform(), uniform(), uniform()) * scale;
}

inline vec3<double> random_unit() {
  for (;;) {
    const vec3<double> v = random_vector();
    const double n = std::sqrt(detail::dot(v, v));
    if (n > 0.1 && n <= 1) return v / n;
  }
}

template <class T> quat<T> to(const quatd& q) { return {T(q.x), T(q.y), T(q.z), T(q.w)}; }
template <class T> vec3<T> to(const vec3<double>& v) { return vec3<T>(T(v.x), T(v.y), T(v.z)); }
template <class T> quatd to_d(const quat<T>& q) { return {double(q.x), double(q.y), double(q.z), double(q.w)}; }
template <class T> vec3<double> to_d(const vec3<T>& v) { return {double(v.x), double(v.y), double(v.z)}; }

/// The angle between two rotations, evaluated in long double.
template <class A, class B> double rot_error(const quat<A>& a, const quat<B>& b) {
  using L = long double;
  const quat<L> la{L(a.x), L(a.y), L(a.z), L(a.w)}, lb{L(b.x), L(b.y), L(b.z), L(b.w)};
  return double(angle_between(la.normalized(), lb.normalized()));
}

template <class A, class B> double dist(const vec3<A>& a, const vec3<B>& b) {
  const long double dx = (long double)a.x - b.x, dy = (long double)a.y - b.y,
                    dz = (long double)a.z - b.z;
  return double(std::sqrt(dx * dx + dy * dy + dz * dz));
}

inline Eigen::Quaterniond to_eigen(const quatd& q) { return Eigen::Quaterniond(q.w, q.x, q.y, q.z); }
inline quatd from_eigen(const Eigen::Quaterniond& q) { return quatd::from_wxyz(q.w(), q.x(), q.y(), q.z()); }

inline Eigen::Matrix3d to_eigen(const mat3<double>& m) {
  Eigen::Matrix3d e;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) e(r, c) = m[c][r];
  return e;
}
inline mat3<double> from_eigen(const Eigen::Matrix3d& e) {
  mat3<double> m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) m[c][r] = e(r, c);
  return m;
}

/// The nearest proper rotation by SVD (the reference for from_matrix and the
/// Kabsch fit): U diag(1, 1, det(U V^T)) V^T.
inline Eigen::Matrix3d svd_rotation(const Eigen::Matrix3d& m) {
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
  return svd.matrixU() * d * svd.matrixV().transpose();
}

}  // namespace pt_test
