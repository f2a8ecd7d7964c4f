#pragma once
/// \file types.hpp
/// The vector and matrix types of posetween (GLM's), the contract-check macro,
/// and the few scalar helpers every header shares.

#include <cassert>
#include <cmath>
#include <limits>
#include <type_traits>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

/// Checks a precondition of the API (a contract, never a data-dependent
/// failure). Define POSETWEEN_ASSERT before including posetween to throw, log
/// or ignore instead of the default `assert`.
#ifndef POSETWEEN_ASSERT
#define POSETWEEN_ASSERT(condition, message) assert((condition) && (message))
#endif

namespace posetween {

/// A 3-vector of scalar T (GLM's `glm::vec<3, T>`).
template <class T> using vec3 = glm::vec<3, T>;
/// A 3x3 column-major matrix (GLM's `glm::mat<3, 3, T>`); m[c][r] is column c, row r.
template <class T> using mat3 = glm::mat<3, 3, T>;
/// A 4x4 column-major matrix (GLM's `glm::mat<4, 4, T>`).
template <class T> using mat4 = glm::mat<4, 4, T>;

namespace detail {

template <class T> constexpr void check_scalar() {
  static_assert(std::is_floating_point<T>::value,
                "posetween types need a floating-point scalar (float, double, long double)");
}

/// The type posetween computes in for inputs of type T: double for float (a
/// float result then carries float's own rounding only), T otherwise.
template <class T> using wide = std::conditional_t<std::is_same<T, float>::value, double, T>;

template <class T> constexpr T eps() { return std::numeric_limits<T>::epsilon(); }

/// T in a non-deduced context: `slerp(qa, qb, 0.5)` then takes T from the
/// quaternions and converts the literal, also for float quaternions.
template <class T> struct identity { using type = T; };
template <class T> using scalar_of = typename identity<T>::type;

template <class T> constexpr T pi() { return T(3.141592653589793238462643383279502884L); }

template <class T> inline T dot(const vec3<T>& a, const vec3<T>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

template <class T> inline vec3<T> cross(const vec3<T>& a, const vec3<T>& b) {
  return vec3<T>(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}

/// Euclidean length without overflow or underflow of the squares.
template <class T> inline T norm(const vec3<T>& a) {
  using std::abs;
  using std::sqrt;
  const T m = std::max(abs(a.x), std::max(abs(a.y), abs(a.z)));
  if (!(m > T(0)) || !std::isfinite(m)) return m == T(0) ? T(0) : abs(a.x) + abs(a.y) + abs(a.z);
  const T x = a.x / m, y = a.y / m, z = a.z / m;
  return m * sqrt(x * x + y * y + z * z);
}

template <class U, class T> inline vec3<U> cast(const vec3<T>& a) {
  return vec3<U>(U(a.x), U(a.y), U(a.z));
}

template <class T> inline bool finite(const vec3<T>& a) {
  return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}

/// sin(x) / x, exact to rounding at every x (a Taylor branch where the
/// quotient would lose digits or divide by zero).
template <class T> inline T sinc(T x) {
  const T x2 = x * x;
  // Below this the series' next term (x^6 / 5040) is under half an ulp.
  if (x2 < T(std::sqrt(eps<T>()))) return T(1) - x2 / T(6) * (T(1) - x2 / T(20));
  return std::sin(x) / x;
}

}  // namespace detail
}  // namespace posetween
