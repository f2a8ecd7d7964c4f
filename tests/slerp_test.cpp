#include <catch2/catch.hpp>

#include "test_util.hpp"

using namespace posetween;
using namespace pt_test;

TEMPLATE_TEST_CASE("slerp: endpoints are exact", "[slerp]", float, double) {
  using T = TestType;
  for (int i = 0; i < 300; ++i) {
    const quat<T> a = to<T>(random_rotation()), b = to<T>(random_rotation());
    CHECK(slerp(a, b, T(0)) == a);
    const quat<T> end = slerp(a, b, T(1));
    CHECK((end == b || end == -b));
    CHECK(dot(end, a) >= T(0));  // the end continues the short path
  }
}

TEMPLATE_TEST_CASE("slerp: unit norm and constant angular speed over random pairs", "[slerp]",
                   float, double) {
  using T = TestType;
  double worst_norm = 0, worst_speed = 0;
  for (int i = 0; i < 2000; ++i) {
    const quat<T> a = to<T>(random_rotation()), b = to<T>(random_rotation());
    const double total = rot_error(a, b);
    for (int k = 0; k <= 16; ++k) {
      const T t = T(k) / T(16);
      const quat<T> q = slerp(a, b, t);
      worst_norm = std::max(worst_norm, std::abs(double(q.norm()) - 1));
      // Angles measured in long double from the start and to the end.
      worst_speed = std::max(worst_speed, std::abs(rot_error(a, q) - double(t) * total));
      worst_speed = std::max(worst_speed, std::abs(rot_error(q, b) - (1 - double(t)) * total));
    }
  }
  INFO("worst |q|-1 " << worst_norm << ", worst angle deviation " << worst_speed);
  CHECK(worst_norm <= tol<T>(1e-15, 1.2e-7));
  CHECK(worst_speed <= tol<T>(1e-14, 6e-7));
}

TEST_CASE("slerp: relative speed accuracy for small total angles (double)", "[slerp]") {
  double worst = 0;
  for (double total : {1e-4, 3e-4, 1e-3, 3e-3, 1e-2}) {
    for (int i = 0; i < 200; ++i) {
      const quatd a = random_rotation();
      const quatd b = a * quatd::from_axis_angle(random_unit(), total);
      const double measured_total = rot_error(a, b);
      for (int k = 1; k < 10; ++k) {
        const double t = k / 10.0;
        const double got = rot_error(a, slerp(a, b, t));
        worst = std::max(worst, std::abs(got - t * measured_total) / (t * measured_total));
      }
    }
  }
  INFO("worst relative angle error " << worst);
  CHECK(worst <= 1e-9);
}

TEST_CASE("slerp: float small angles are exact to 1e-8 rad", "[slerp]") {
  // From an axis-aligned start a 1e-3 rad turn is representable in float to
  // better than 1e-10 rad; slerp must not lose it (a cosine-threshold lerp
  // or acos of a float dot product would).
  double worst = 0;
  for (int i = 0; i < 300; ++i) {
    const vec3<double> axis = random_unit();
    const quatf a = quatf::identity();
    const quatf b = quatf::from_axis_angle(to<float>(axis), 1e-3f);
    const double total = rot_error(a, b);
    for (int k = 1; k < 8; ++k) {
      const float t = float(k) / 8.f;
      worst = std::max(worst, std::abs(rot_error(a, slerp(a, b, t)) - double(t) * total));
    }
  }
  INFO("worst float error " << worst);
  CHECK(worst <= 1e-8);
}

TEMPLATE_TEST_CASE("slerp: identical, nearly identical and opposite inputs", "[slerp]", float,
                   double) {
  using T = TestType;
  const quat<T> a = to<T>(random_rotation());
  for (T t : {T(0.25), T(0.5), T(0.9)}) {
    // Identical: stays put, no NaN.
    const quat<T> same = slerp(a, a, t);
    CHECK(rot_error(same, a) <= tol<T>(3e-16, 2e-7));
    // -a is the same rotation: the path is constant.
    const quat<T> neg = slerp(a, -a, t);
    CHECK(std::isfinite(double(neg.w)));
    CHECK(rot_error(neg, a) <= tol<T>(3e-16, 2e-7));
    // One ulp apart.
    quat<T> b = a;
    b.x = std::nextafter(b.x, T(2));
    const quat<T> near = slerp(a, b, t);
    CHECK(std::isfinite(double(near.w)));
    CHECK(rot_error(near, a) <= tol<T>(1e-15, 3e-7));
  }
}

TEMPLATE_TEST_CASE("slerp: q and -q give the same path", "[slerp]", float, double) {
  using T = TestType;
  for (int i = 0; i < 200; ++i) {
    const quat<T> a = to<T>(random_rotation()), b = to<T>(random_rotation());
    const T t = T(uniform(0, 1));
    CHECK(rot_error(slerp(a, b, t), slerp(a, -b, t)) <= tol<T>(1e-15, 5e-7));
    CHECK(rot_error(slerp(a, b, t), slerp(-a, b, t)) <= tol<T>(1e-15, 5e-7));
  }
}

TEST_CASE("slerp: half turn apart takes the documented, deterministic way", "[slerp]") {
  // dot(a, b) == 0 exactly: a rotation of pi between them.
  const quatd a = quatd::identity();
  const quatd b = quatd::from_xyzw(0, 0, 1, 0);  // pi about z
  const quatd h = slerp(a, b, 0.5);
  // Toward b as given: +pi/2 about +z.
  CHECK(rot_error(h, quatd::from_axis_angle({0, 0, 1}, M_PI / 2)) <= 4e-16);
  const quatd h2 = slerp(a, -b, 0.5);
  CHECK(rot_error(h2, quatd::from_axis_angle({0, 0, 1}, -M_PI / 2)) <= 4e-16);
  CHECK(slerp(a, b, 0.5) == h);
}

TEST_CASE("slerp: agrees with Eigen's slerp", "[slerp]") {
  for (int i = 0; i < 500; ++i) {
    const quatd a = random_rotation(), b = random_rotation();
    const double t = uniform(0, 1);
    const quatd ref = from_eigen(to_eigen(a).slerp(t, to_eigen(b)));
    CHECK(rot_error(slerp(a, b, t), ref) <= 1e-13);
  }
}

TEMPLATE_TEST_CASE("slerp: extrapolation stays on the arc", "[slerp]", float, double) {
  using T = TestType;
  const quat<T> a = quat<T>::identity();
  const quat<T> b = quat<T>::from_axis_angle({0, 1, 0}, T(0.5));
  CHECK(std::abs(double(slerp(a, b, T(2)).angle()) - 1.0) <= tol<T>(1e-15, 3e-7));
  CHECK(std::abs(double(slerp(a, b, T(-1)).angle()) - 0.5) <= tol<T>(1e-15, 3e-7));
}

TEMPLATE_TEST_CASE("nlerp: endpoints and path", "[slerp]", float, double) {
  using T = TestType;
  for (int i = 0; i < 100; ++i) {
    const quat<T> a = to<T>(random_rotation()), b = to<T>(random_rotation());
    CHECK(nlerp(a, b, T(0)) == a);
    CHECK(rot_error(nlerp(a, b, T(1)), b) <= tol<T>(1e-15, 3e-7));
    // On the same great arc as slerp: the midpoints coincide.
    CHECK(rot_error(nlerp(a, b, T(0.5)), slerp(a, b, T(0.5))) <= tol<T>(1e-15, 5e-7));
  }
}

TEMPLATE_TEST_CASE("angle_between: treats q and -q as the same rotation", "[slerp]", float, double) {
  using T = TestType;
  const quat<T> a = to<T>(random_rotation());
  CHECK(angle_between(a, -a) == T(0));
  CHECK(angle_between(a, a) == T(0));
  for (double angle : {1e-12, 1e-6, 0.1, 3.0, M_PI}) {
    const quat<T> b = a * quat<T>::from_axis_angle(to<T>(random_unit()), T(angle));
    const double got = double(angle_between(a, b));
    CHECK(std::abs(got - rot_error(a, b)) <= tol<T>(1e-15, 1e-7) * std::max(1.0, got));
    // Away from a half turn the sign choice is exact; at pi both choices
    // measure pi to rounding.
    if (angle < 3) CHECK(angle_between(a, -b) == angle_between(a, b));
    else CHECK(std::abs(double(angle_between(a, -b) - angle_between(a, b))) <= tol<T>(1e-15, 1e-6));
  }
}

TEST_CASE("slerp: t takes a plain literal for float quaternions", "[slerp]") {
  // T is deduced from the quaternions only: slerp(qf, qf, 0.5) compiles.
  const quatf a = quatf::identity(), b = quatf::from_axis_angle({0, 0, 1}, 1.0f);
  CHECK(std::abs(slerp(a, b, 0.5).angle() - 0.5f) <= 1e-6f);
  CHECK(std::abs(nlerp(a, b, 1).angle() - 1.0f) <= 1e-6f);
  CHECK(std::abs(pow(b, 2).angle() - 2.0f) <= 2e-6f);
  const rigidf x{b, {1, 2, 3}};
  CHECK(std::abs(interpolate(rigidf::identity(), x, 0.5).rotation.angle() - 0.5f) <= 1e-6f);
  CHECK(std::abs(pow(x, 0.5).rotation.angle() - 0.5f) <= 1e-6f);
}

namespace {
// Distance from `got` to `ref` in units of the double ulp at |ref|.
double ulps(double got, long double ref) {
  const double r = double(ref);
  const double ulp = std::nextafter(std::abs(r), 2.0 * std::abs(r) + 1.0) - std::abs(r);
  return double(std::abs((long double)got - ref)) / ulp;
}
}  // namespace

TEST_CASE("slerp kernels: atan and sin against long double libm", "[slerp]") {
  // The polynomials of detail/kernels.hpp over their whole ranges, including
  // the ends and the smallest arguments.
  double worst_atan = 0, worst_sin_low = 0, worst_sin = 0;
  const double tan_pi_8 = 0.41421356237309503, pi_2 = 1.5707963267948966;
  for (int i = 0; i <= 200000; ++i) {
    const double f = i / 200000.0;
    for (double x : {f * tan_pi_8, -f * tan_pi_8, f * 1e-9})
      worst_atan = std::max(worst_atan, ulps(detail::kernel::atan_small(x), std::atan((long double)x)));
    const double z = f * pi_2;
    const double e = ulps(detail::kernel::sin_small(z), std::sin((long double)z));
    double& worst_here = z <= pi_2 / 2 ? worst_sin_low : worst_sin;
    worst_here = std::max(worst_here, e);
    worst_sin_low = std::max(worst_sin_low, ulps(detail::kernel::sin_small(f * 1e-9), std::sin((long double)(f * 1e-9))));
  }
  INFO("atan " << worst_atan << " ulp, sin to pi/4 " << worst_sin_low << " ulp, sin to pi/2 " << worst_sin << " ulp");
  CHECK(worst_atan <= 1.0);
  CHECK(worst_sin_low <= 1.0);
  CHECK(worst_sin <= 3.0);
  CHECK(detail::kernel::atan_small(0.0) == 0.0);
  CHECK(detail::kernel::sin_small(0.0) == 0.0);
}

TEMPLATE_TEST_CASE("slerp over arrays: the same as slerp one by one", "[slerp]", float, double) {
  using T = TestType;
  // Random pairs with t in [0, 1], the ends 0 and 1, extrapolation, equal
  // and opposite quaternions, an odd count (the last one alone), in place.
  const std::size_t n = 1001;
  std::vector<quat<T>> a(n), b(n), out(n);
  std::vector<T> t(n);
  for (std::size_t i = 0; i < n; ++i) {
    a[i] = to<T>(random_rotation());
    b[i] = to<T>(random_rotation());
    t[i] = T(uniform(0, 1));
  }
  t[1] = T(0), t[2] = T(1), t[5] = T(-0.5), t[6] = T(1.5), t[9] = T(1), t[10] = T(0);
  b[3] = a[3], b[4] = -a[4], b[7] = -b[7];
  slerp(a.data(), b.data(), t.data(), out.data(), n);
  double worst = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const quat<T> one = slerp(a[i], b[i], t[i]);
    for (int c = 0; c < 4; ++c) worst = std::max(worst, std::abs(double((&out[i].x)[c]) - double((&one.x)[c])));
  }
  INFO("worst component difference " << worst);
  CHECK(worst <= tol<T>(4.5e-16, 1.2e-7));  // the same arithmetic; contraction may differ
  CHECK(out[1] == a[1]);                      // exactly a at t = 0
  CHECK((out[2] == b[2] || out[2] == -b[2]));  // exactly b's side at t = 1
  CHECK(out[10] == a[10]);
  // In place: out is a.
  std::vector<quat<T>> in_place = a;
  slerp(in_place.data(), b.data(), t.data(), in_place.data(), n);
  CHECK(in_place == out);
  const std::vector<quat<T>> before = out;
  slerp(a.data(), b.data(), t.data(), out.data(), 0);  // nothing to do: out untouched
  CHECK(out == before);
}

TEST_CASE("slerp: t spread over [0, 1] agrees with long double to rounding", "[slerp]") {
  // The polynomial kernels against the formula in long double libm.
  double worst = 0;
  for (int i = 0; i < 20000; ++i) {
    const quatd a = random_rotation(), b = random_rotation();
    const double t = uniform(0, 1);
    const quatd q = slerp(a, b, t);
    using L = long double;
    const L sgn = (L(a.x) * b.x + L(a.y) * b.y + L(a.z) * b.z + L(a.w) * b.w) < 0 ? -1 : 1;
    const L c = sgn * (L(a.x) * b.x + L(a.y) * b.y + L(a.z) * b.z + L(a.w) * b.w);
    const L phi = std::acos(std::min(L(1), c)), sp = std::sin(phi);
    const L wa = std::sin((1 - t) * phi) / sp, wb = sgn * std::sin(t * phi) / sp;
    const L ref[4] = {wa * a.x + wb * b.x, wa * a.y + wb * b.y, wa * a.z + wb * b.z, wa * a.w + wb * b.w};
    for (int k = 0; k < 4; ++k) worst = std::max(worst, double(std::abs((&q.x)[k] - ref[k])));
  }
  INFO("worst component error " << worst);
  CHECK(worst <= 1e-15);
}
