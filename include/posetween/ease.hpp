#pragma once
/// \file ease.hpp
/// Easing: monotone time warps of [0, 1] onto itself, as CSS defines them
/// (CSS Easing Functions Level 1: `cubic-bezier(x1, y1, x2, y2)` and its
/// keywords `ease`, `ease-in`, `ease-out`, `ease-in-out`, `linear`).

#include <cmath>

#include <posetween/types.hpp>

namespace posetween {

/// A cubic Bezier time warp from (0, 0) to (1, 1) with control points
/// (x1, y1) and (x2, y2): u -> y(s) where x(s) = u. An aggregate; prefer the
/// named factories.
/// Precondition: x1 and x2 in [0, 1] (then x(s) is monotone and the warp is
/// a function, as CSS requires); y1 and y2 are free (overshoot is allowed).
template <class T> struct easing {
  static_assert(std::is_floating_point<T>::value, "posetween::easing needs a floating-point scalar");
  T x1, y1, x2, y2;

  /// The identity warp (CSS `linear`): returns u itself, bit for bit.
  static constexpr easing linear() { return {T(0), T(0), T(1), T(1)}; }
  /// CSS `ease`: cubic-bezier(0.25, 0.1, 0.25, 1).
  static constexpr easing ease() { return {T(0.25), T(0.1), T(0.25), T(1)}; }
  /// CSS `ease-in`: cubic-bezier(0.42, 0, 1, 1); starts at rest.
  static constexpr easing ease_in() { return {T(0.42), T(0), T(1), T(1)}; }
  /// CSS `ease-out`: cubic-bezier(0, 0, 0.58, 1); ends at rest.
  static constexpr easing ease_out() { return {T(0), T(0), T(0.58), T(1)}; }
  /// CSS `ease-in-out`: cubic-bezier(0.42, 0, 0.58, 1); starts and ends at rest.
  static constexpr easing ease_in_out() { return {T(0.42), T(0), T(0.58), T(1)}; }
  /// CSS `cubic-bezier(x1, y1, x2, y2)`.
  static constexpr easing cubic_bezier(T ax1, T ay1, T ax2, T ay2) { return {ax1, ay1, ax2, ay2}; }

  /// True when the warp is the identity: both control points on the
  /// diagonal (x(s) = y(s) for every s).
  constexpr bool is_linear() const { return x1 == y1 && x2 == y2; }

  /// The warped time y at u in [0, 1] (u is clamped to it).
  /// Returns: exactly 0 at 0, 1 at 1, and u for the identity warp.
  /// Numerics: s solves x(s) = u by Newton's method inside a shrinking
  /// bracket (bisection where a step would leave it), until s moves by less
  /// than 4 ulp; the result is within 1e-12 of the exact warp wherever its
  /// slope is finite (measured: 2e-15 in double for the CSS keywords). Where
  /// x'(s) vanishes inside (x1 = 1, x2 = 0 at u = 1/2) the warp is vertical:
  /// y is then the exact warp of a u within rounding of the given one.
  T operator()(detail::scalar_of<T> u) const;
  /// dy/du at u (the warp's speed; 0 at an end that starts or stops at rest).
  T derivative(detail::scalar_of<T> u) const;
  /// d2y/du2 at u.
  T second_derivative(detail::scalar_of<T> u) const;

 private:
  using W = detail::wide<T>;
  /// The parameter s in [0, 1] with x(s) = u.
  W solve(W u) const;
  /// x'(s), x''(s), y'(s), y''(s) at s, nudged off a point where x' = 0.
  void slopes(W u, W& dx, W& ddx, W& dy, W& ddy) const;
};

using easingf = easing<float>;
using easingd = easing<double>;

namespace detail {

/// The cubic Bezier coordinate with control values p1, p2 (ends 0 and 1) and
/// its first two derivatives in s, in power form: ((a s + b) s + c) s.
template <class W> struct bezier_1d {
  W c, b, a;
  bezier_1d(W p1, W p2) : c(W(3) * p1), b(W(3) * p2 - W(6) * p1), a(W(1) + W(3) * (p1 - p2)) {}
  W at(W s) const { return ((a * s + b) * s + c) * s; }
  W d1(W s) const { return (W(3) * a * s + W(2) * b) * s + c; }
  W d2(W s) const { return W(6) * a * s + W(2) * b; }
};

}  // namespace detail

template <class T> typename easing<T>::W easing<T>::solve(W u) const {
  const detail::bezier_1d<W> bx{W(x1), W(x2)};
  W lo = 0, hi = 1, s = u;  // x(s) is close to s for gentle curves
  // Until s itself is known to the last bits: where x'(s) vanishes (x1 = 1,
  // x2 = 0 at s = 1/2) the warp has a vertical tangent, and a small residual
  // in x would still leave y far off.
  for (int i = 0; i < 400; ++i) {
    const W x = bx.at(s) - u;
    if (x == W(0)) break;
    if (x < W(0)) lo = s; else hi = s;
    const W d = bx.d1(s);
    W next = d > W(0) ? s - x / d : (lo + hi) / W(2);
    if (!(next > lo && next < hi)) next = (lo + hi) / W(2);
    if (std::abs(next - s) <= W(4) * detail::eps<W>() || hi - lo <= W(4) * detail::eps<W>()) {
      s = next;
      break;
    }
    s = next;
  }
  return s;
}

template <class T> T easing<T>::operator()(detail::scalar_of<T> u) const {
  if (!(u > T(0))) return T(0);
  if (!(u < T(1))) return T(1);
  if (is_linear()) return u;
  const detail::bezier_1d<W> by{W(y1), W(y2)};
  return T(by.at(solve(W(u))));
}

template <class T> void easing<T>::slopes(W u, W& dx, W& ddx, W& dy, W& ddy) const {
  const detail::bezier_1d<W> bx{W(x1), W(x2)}, by{W(y1), W(y2)};
  W s = solve(std::min(W(1), std::max(W(0), u)));
  // Where x'(s) vanishes (an end with x1 = 0 or x2 = 1, or x1 = 1, x2 = 0 at
  // s = 1/2) the speed is a limit: take it one part in 1e6 inside.
  if (std::abs(bx.d1(s)) < W(1e-9)) s = s < W(0.5) ? s + W(1e-6) : s - W(1e-6);
  dx = bx.d1(s), ddx = bx.d2(s), dy = by.d1(s), ddy = by.d2(s);
}

template <class T> T easing<T>::derivative(detail::scalar_of<T> u) const {
  if (is_linear()) return T(1);
  W dx, ddx, dy, ddy;
  slopes(W(u), dx, ddx, dy, ddy);
  return T(dy / dx);
}

template <class T> T easing<T>::second_derivative(detail::scalar_of<T> u) const {
  if (is_linear()) return T(0);
  W dx, ddx, dy, ddy;
  slopes(W(u), dx, ddx, dy, ddy);
  return T((ddy * dx - dy * ddx) / (dx * dx * dx));
}

}  // namespace posetween
