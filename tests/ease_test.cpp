#include <catch2/catch.hpp>

#include "test_util.hpp"

using namespace posetween;
using namespace pt_test;

namespace {

/// An independent reference: the CSS curve's y at x by plain bisection on
/// the Bernstein form, in long double.
long double reference(long double x1, long double y1, long double x2, long double y2, long double u) {
  auto bez = [](long double p1, long double p2, long double s) {
    const long double r = 1 - s;
    return 3 * r * r * s * p1 + 3 * r * s * s * p2 + s * s * s;
  };
  long double lo = 0, hi = 1;
  for (int i = 0; i < 200; ++i) {
    const long double mid = (lo + hi) / 2;
    (bez(x1, x2, mid) < u ? lo : hi) = mid;
  }
  return bez(y1, y2, (lo + hi) / 2);
}

}  // namespace

TEMPLATE_TEST_CASE("ease: CSS keywords and cubic-bezier against bisection", "[ease]", float, double) {
  using T = TestType;
  const std::vector<easing<T>> curves{easing<T>::ease(), easing<T>::ease_in(), easing<T>::ease_out(),
                                      easing<T>::ease_in_out(), easing<T>::cubic_bezier(T(0.1), T(0.9), T(0.2), T(1.5)),
                                      easing<T>::cubic_bezier(T(0.95), T(0), T(0.05), T(1))};
  for (const auto& e : curves) {
    double worst = 0;
    for (int i = 0; i <= 1000; ++i) {
      const T u = T(i / 1000.0);
      const long double want = reference(e.x1, e.y1, e.x2, e.y2, u);
      worst = std::max(worst, double(std::abs(e(u) - want)));
    }
    CHECK(worst <= tol<T>(1e-12, 1e-7));
    CHECK(e(T(0)) == T(0));
    CHECK(e(T(1)) == T(1));
  }
}

TEST_CASE("ease: linear is the identity bit for bit; the curves are monotone", "[ease]") {
  for (int i = 0; i < 1000; ++i) {
    const double u = i / 1000.0 + 1e-17 * i;
    CHECK(easingd::linear()(u) == u);
  }
  for (const auto& e : {easingd::ease(), easingd::ease_in(), easingd::ease_out(), easingd::ease_in_out()}) {
    double last = -1;
    for (int i = 0; i <= 4000; ++i) {
      const double y = e(i / 4000.0);
      CHECK(y >= last);
      last = y;
    }
  }
  // A vertical tangent (x'(1/2) = 0): still monotone, and 1/2 by symmetry.
  const auto v = easingd::cubic_bezier(1, 0, 0, 1);
  CHECK(std::abs(v(0.5) - 0.5) <= 1e-5);
  double last = -1;
  for (int i = 0; i <= 4000; ++i) {
    CHECK(v(i / 4000.0) >= last);
    last = v(i / 4000.0);
  }
  // u outside [0, 1] is clamped.
  CHECK(easingd::ease()(-0.5) == 0);
  CHECK(easingd::ease()(1.5) == 1);
}

TEST_CASE("ease: derivatives against finite differences; ease-in-out is at rest at both ends", "[ease]") {
  for (const auto& e : {easingd::ease(), easingd::ease_in(), easingd::ease_out(), easingd::ease_in_out(),
                        easingd::cubic_bezier(0.3, -0.4, 0.7, 1.4)}) {
    for (int i = 1; i < 100; ++i) {
      const double u = i / 100.0, h = 1e-5;
      const double d1 = (e(u + h) - e(u - h)) / (2 * h);
      const double d2 = (e(u + h) - 2 * e(u) + e(u - h)) / (h * h);
      CHECK(std::abs(e.derivative(u) - d1) <= 1e-6 * (1 + std::abs(d1)));
      CHECK(std::abs(e.second_derivative(u) - d2) <= 2e-3 * (1 + std::abs(d2)));
    }
  }
  const auto io = easingd::ease_in_out();
  CHECK(std::abs(io.derivative(0)) < 1e-12);
  CHECK(std::abs(io.derivative(1)) < 1e-12);
  CHECK(std::abs(easingd::ease_in().derivative(0)) < 1e-12);
  CHECK(std::abs(easingd::ease_out().derivative(1)) < 1e-12);
  CHECK(easingd::linear().derivative(0.3) == 1);
  CHECK(easingd::linear().second_derivative(0.3) == 0);
}
