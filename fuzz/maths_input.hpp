#pragma once
// What the maths targets share: a precondition that throws instead of
// aborting (the library's documented POSETWEEN_ASSERT hook, so that a
// non-unit quaternion handed in on purpose is a refusal, not a finding),
// and scalars drawn from the fuzzer's bytes, adversarial or tame.
//
// Include before any posetween header.

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include <fuzzer/FuzzedDataProvider.h>

namespace posetween::scene::fuzz {
struct precondition {};
}  // namespace posetween::scene::fuzz

#define POSETWEEN_ASSERT(condition, message)             \
  do {                                                   \
    if (!(condition)) throw ::posetween::scene::fuzz::precondition{}; \
  } while (0)

#include <posetween/posetween.hpp>

#include "fuzz_check.hpp"

namespace posetween::scene::fuzz {

/// Any double at all: raw bits (NaN, infinities, denormals), a value from a
/// list of hard ones, or a tame one; `previous` lets a value repeat.
inline double adversarial(FuzzedDataProvider& in, double previous) {
  static const double hard[] = {0.0, -0.0, 1.0, -1.0, 1e-300, -1e-300, 1e300, -1e300,
                                std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::min(),
                                std::numeric_limits<double>::max(), std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN(),
                                1e8, 1e-8, 3.141592653589793, 1.0 + 1e-15};
  switch (in.ConsumeIntegralInRange<int>(0, 3)) {
    case 0: {
      std::uint64_t bits = in.ConsumeIntegral<std::uint64_t>();
      double d;
      std::memcpy(&d, &bits, sizeof d);
      return d;
    }
    case 1: return hard[in.ConsumeIntegralInRange<std::size_t>(0, sizeof hard / sizeof hard[0] - 1)];
    case 2: return previous;
    default: return in.ConsumeFloatingPointInRange<double>(-1e3, 1e3);
  }
}

/// Adversarial values one after the other (each may repeat the last).
struct any_values {
  FuzzedDataProvider& in;
  double last = 0;
  double operator()() { return last = adversarial(in, last); }
  template <class T> posetween::quat<T> quat() {
    posetween::quat<T> q;
    q.x = T((*this)());
    q.y = T((*this)());
    q.z = T((*this)());
    q.w = T((*this)());
    return q;
  }
  template <class T> posetween::vec3<T> vec() {
    posetween::vec3<T> v;
    for (int c = 0; c < 3; ++c) v[c] = T((*this)());
    return v;
  }
};

/// A value in [lo, hi] (tame).
inline double tame(FuzzedDataProvider& in, double lo, double hi) { return in.ConsumeFloatingPointInRange<double>(lo, hi); }

/// A unit quaternion in T: four tame components normalised in double (the
/// identity when they are all tiny), sometimes snapped to an axis, a half
/// turn or -q, the hard cases of slerp.
template <class T> posetween::quat<T> unit_quat(FuzzedDataProvider& in) {
  double c[4];
  for (double& v : c) v = tame(in, -1, 1);
  switch (in.ConsumeIntegralInRange<int>(0, 3)) {
    case 0: c[in.ConsumeIntegralInRange<int>(0, 3)] = 0; break;           // on a coordinate plane
    case 1: c[3] = 0; break;                                              // a half turn
    case 2: c[0] = c[1] = c[2] = in.ConsumeFloatingPointInRange<double>(-1e-9, 1e-9); break;  // near identity
    default: break;
  }
  const double n = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2] + c[3] * c[3]);
  if (!(n > 1e-3)) return posetween::quat<T>::identity();
  return {T(c[0] / n), T(c[1] / n), T(c[2] / n), T(c[3] / n)};
}

template <class T> posetween::vec3<T> tame_vec(FuzzedDataProvider& in, double extent) {
  return {T(tame(in, -extent, extent)), T(tame(in, -extent, extent)), T(tame(in, -extent, extent))};
}

template <class T> posetween::quat<double> wide(const posetween::quat<T>& q) {
  return {double(q.x), double(q.y), double(q.z), double(q.w)};
}

template <class T> bool unit(const posetween::quat<T>& q, double tolerance) {
  return std::abs(double(q.norm()) - 1.0) <= tolerance;
}

/// The body of a maths target: the first byte picks one of four modes (the
/// contract and robustness checks, each in double and float); a refused
/// precondition ends the input.
using mode = void (*)(FuzzedDataProvider&);
inline int run_modes(const std::uint8_t* data, std::size_t size, mode a, mode b, mode c, mode d) {
  FuzzedDataProvider in(data, size);
  const mode modes[] = {a, b, c, d};
  try {
    modes[in.ConsumeIntegralInRange<int>(0, 3)](in);
  } catch (const precondition&) {
  }
  return 0;
}

}  // namespace posetween::scene::fuzz
