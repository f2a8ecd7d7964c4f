#pragma once
/// \file detail/kernels.hpp
/// The arithmetic of slerp in double without a call into libm: atan on
/// [0, 1] and sin on [0, pi/2] as polynomials, and the half arc the slerp
/// weights are built on, written once for a scalar "lane" type V (double)
/// and for GCC and Clang's vector of two doubles, so that the compiler
/// keeps the whole computation in registers, branch-free, and the two forms
/// do the same arithmetic (the same bits unless the compiler contracts
/// multiply-adds differently).
///
/// The coefficients are printed by scripts/slerp_kernels.py (Chebyshev fits
/// at 60 digits); tests/slerp_test.cpp checks every kernel against long
/// double's libm (atan and sin to pi/4 within an ulp, sin to pi/2 within
/// three).

#include <cmath>
#include <cstddef>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace posetween {
namespace detail {
namespace kernel {

// atan_p: degree 10 on [0, tan(pi/8)^2], fit error 3.16e-17 (times x u <= 0.071 in atan).
constexpr double atan_p[11] = {-0.3333333333333333,  0.1999999999999552,   -0.14285714284666542,
                               0.11111111015256361,  -0.09090904578123903, 0.07692183190826087,
                               -0.06664511447381948, 0.0585814891280221,   -0.0508544973794026,
                               0.03923165829558719,  -0.01917688711906226};
// sin_s: degree 7 on [0, (pi/2)^2], fit error 3.37e-19 (times z v <= 3.9 in sin).
constexpr double sin_s[8] = {-0.16666666666666666,     0.008333333333333316,   -0.00019841269841254974,
                             2.7557319219163234e-06,   -2.5052107616996182e-08, 1.6058977312464087e-10,
                             -7.643970296798572e-13,   2.7314447669863995e-15};
constexpr double tan_pi_8 = 0.41421356237309503;  // tan(pi/8) rounded
constexpr double pi_4_hi = 0.78539816339744828;   // pi/4 = pi_4_hi + pi_4_lo
constexpr double pi_4_lo = 3.0616169978683830e-17;

/// Lane operations: a scalar double, or (GCC, Clang) two doubles at once.
inline double lane_sqrt(double v) { return std::sqrt(v); }
inline double lane_select(bool c, double a, double b) { return c ? a : b; }

#if defined(__GNUC__)
#define POSETWEEN_LANE_PAIRS 1
#define POSETWEEN_ALWAYS_INLINE __attribute__((always_inline))
typedef double lane_pair __attribute__((vector_size(16)));
inline lane_pair lane_sqrt(lane_pair v) {
#if defined(__SSE2__)
  return lane_pair(_mm_sqrt_pd(__m128d(v)));
#else
  return lane_pair{std::sqrt(v[0]), std::sqrt(v[1])};
#endif
}
/// c: the lanes' comparison (a vector of 64-bit integers, all ones where true).
template <class Mask> inline lane_pair lane_select(Mask c, lane_pair a, lane_pair b) { return c ? a : b; }
#endif

#ifndef POSETWEEN_ALWAYS_INLINE
#define POSETWEEN_ALWAYS_INLINE
#endif

/// P(u) = sum c[k] u^k by Estrin's scheme: pairs c[k] + c[k + 1] u, then
/// pairs of those with u^2, then u^4, ...: a dependency chain of about
/// log2(N) multiply-adds (Horner's is N - 1). Written out for the two
/// lengths used (GCC at -O2 keeps a loop's partial sums in memory).
template <class V> inline V poly(const double (&c)[8], V u) {
  const V u2 = u * u;
  const V p0 = c[0] + c[1] * u, p1 = c[2] + c[3] * u, p2 = c[4] + c[5] * u, p3 = c[6] + c[7] * u;
  return (p0 + p1 * u2) + (p2 + p3 * u2) * (u2 * u2);
}
template <class V> inline V poly(const double (&c)[11], V u) {
  const V u2 = u * u, u4 = u2 * u2;
  const V p0 = c[0] + c[1] * u, p1 = c[2] + c[3] * u, p2 = c[4] + c[5] * u;
  const V p3 = c[6] + c[7] * u, p4 = c[8] + c[9] * u;
  const V q0 = p0 + p1 * u2, q1 = p2 + p3 * u2, q2 = p4 + c[10] * u2;
  return (q0 + q1 * u4) + q2 * (u4 * u4);
}

/// atan(x) for |x| <= tan(pi/8) (plus rounding), to within an ulp.
template <class V> inline V atan_small(V x) {
  const V u = x * x;
  return x + (x * u) * poly(atan_p, u);
}

/// sin(z) for |z| <= pi/2 (plus rounding), within 2.5 ulps (1 below pi/4).
template <class V> inline V sin_small(V z) {
  const V v = z * z;
  return z + (z * v) * poly(sin_s, v);
}

/// Half the arc between two unit quaternions on the same side, h = phi / 2
/// = atan(d / s) in [0, pi/4], and 1 / sin(phi), from d^2 = |a - b|^2 > 0
/// and s^2 = |a + b|^2 (d <= s): for d / s > tan(pi/8) h is pi/4 +
/// atan((d - s) / (d + s)), one division either way; sin(phi) = 2 d s /
/// (d^2 + s^2), accurate to rounding at any small phi, its reciprocal taken
/// beside the first division, off the dependency chain.
/// The slerp weights are then w_b = sin(t phi) / sin(phi) and w_a =
/// sin((1 - t) phi) / sin(phi), both sines of angles in [0, pi/2] for t in
/// [0, 1] (sin_small, no reduction): each weight a ratio of sines accurate
/// to rounding (w_a as cos(t phi) - cos(phi) w_b would be a difference of
/// numbers near 1 where t nears 1).
template <class V> POSETWEEN_ALWAYS_INLINE inline void half_arc(V d2, V s2, V& h, V& inv_sin) {
  const auto beyond = d2 > s2 * (tan_pi_8 * tan_pi_8);
  const V d = lane_sqrt(d2), s = lane_sqrt(s2);
  const V zero{};
  const V x = lane_select(beyond, d - s, d) / lane_select(beyond, d + s, s);
  inv_sin = (s2 + d2) * (0.5 / (d * s));
  // pi/4 + atan(x) beyond tan(pi/8), else atan(x); the polynomial's part added last.
  const V u = x * x;
  h = (lane_select(beyond, zero + pi_4_hi, zero) + (x + lane_select(beyond, zero + pi_4_lo, zero))) +
      (x * u) * poly(atan_p, u);
}

}  // namespace kernel
}  // namespace detail
}  // namespace posetween
