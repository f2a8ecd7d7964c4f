#include <catch2/catch.hpp>

#include "test_util.hpp"

using namespace posetween;
using namespace pt_test;

namespace {
template <class T> rigid<T> random_pose(double spread = 5) {
  return {to<T>(random_rotation()), to<T>(random_vector(spread))};
}
}  // namespace

TEMPLATE_TEST_CASE("rigid: apply, inverse, composition and matrix agree", "[rigid]", float, double) {
  using T = TestType;
  double worst = 0;
  for (int i = 0; i < 1000; ++i) {
    const rigid<T> a = random_pose<T>(), b = random_pose<T>();
    const vec3<T> p = to<T>(random_vector(3));
    const auto track = [&](double e) { worst = std::max(worst, e); return e; };
    // Inverse undoes apply.
    CHECK(track(dist(a.inverse().apply(a.apply(p)), p)) <= tol<T>(1e-13, 1e-5));
    // (a * b)(p) = a(b(p)).
    CHECK(track(dist((a * b).apply(p), a.apply(b.apply(p)))) <= tol<T>(1e-13, 1e-5));
    // The 4x4 matrix maps homogeneous points the same way.
    const glm::vec<4, T> h = a.matrix() * glm::vec<4, T>(p, T(1));
    CHECK(track(dist(vec3<T>(h), a.apply(p))) <= tol<T>(1e-13, 1e-5));
    CHECK(h.w == T(1));
    // Matrix of a composition is the product of matrices.
    const mat4<T> m = a.matrix() * b.matrix(), n = (a * b).matrix();
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) CHECK(track(std::abs(double(m[c][r] - n[c][r]))) <= tol<T>(1e-13, 1e-5));
    // Round trip through the matrix.
    const rigid<T> back = rigid<T>::from_matrix(a.matrix());
    CHECK(rot_error(back.rotation, a.rotation) <= tol<T>(1e-14, 1e-6));
    CHECK(track(dist(back.translation, a.translation)) <= tol<T>(1e-15, 1e-6));
  }
  INFO("worst disagreement " << worst);
}

TEMPLATE_TEST_CASE("rigid: identity, translation and rotation about a point", "[rigid]", float,
                   double) {
  using T = TestType;
  const vec3<T> p(1, 2, 3);
  CHECK(rigid<T>::identity().apply(p) == p);
  CHECK(rigid<T>::from_translation(vec3<T>(1, 0, 0)).apply(p) == vec3<T>(2, 2, 3));
  const vec3<T> c(T(10), T(-4), T(7));
  const rigid<T> r = rigid<T>::about(quat<T>::from_axis_angle({0, 0, 1}, T(1)), c);
  CHECK(dist(r.apply(c), c) <= tol<T>(1e-14, 4e-6));
  CHECK(dist(r.apply_vector(vec3<T>(0, 0, 1)), vec3<T>(0, 0, 1)) <= tol<T>(1e-16, 1e-7));
  const rigid<T> e = r * r.inverse();
  CHECK(rot_error(e.rotation, quatd::identity()) <= tol<T>(1e-15, 3e-7));
  CHECK(dist(e.translation, vec3<T>(0)) <= tol<T>(1e-14, 5e-6));
}

TEMPLATE_TEST_CASE("rigid: exp and log of se(3) are inverse", "[rigid]", float, double) {
  using T = TestType;
  for (double angle : {0.0, 1e-12, 1e-6, 0.05, 0.1, 0.5, 2.0, M_PI - 1e-6}) {
    for (int i = 0; i < 40; ++i) {
      const rigid<T> x{to<T>(quatd::from_axis_angle(random_unit(), angle)), to<T>(random_vector(4))};
      const rigid<T> back = exp(log(x));
      INFO("angle " << angle);
      CHECK(rot_error(back.rotation, x.rotation) <= tol<T>(4e-15, 1e-6));
      CHECK(dist(back.translation, x.translation) <= tol<T>(2e-14, 4e-6));
    }
  }
  // A pure translation is its own twist.
  const vec3<T> t(1, -2, 3);
  const twist<T> xi = log(rigid<T>::from_translation(t));
  CHECK(xi.omega == vec3<T>(0));
  CHECK(xi.v == t);
  CHECK(exp(xi).translation == t);
}

TEST_CASE("rigid: exp of a twist matches the matrix exponential (Eigen)", "[rigid]") {
  for (int i = 0; i < 100; ++i) {
    const vec3<double> w = random_vector(2), v = random_vector(3);
    Eigen::Matrix4d h = Eigen::Matrix4d::Zero();
    h << 0, -w.z, w.y, v.x, w.z, 0, -w.x, v.y, -w.y, w.x, 0, v.z, 0, 0, 0, 0;
    // Scaling and squaring of the Taylor series, as a reference.
    Eigen::Matrix4d s = h / 1024.0, term = Eigen::Matrix4d::Identity(), e = Eigen::Matrix4d::Identity();
    for (int k = 1; k < 30; ++k) {
      term = term * s / double(k);
      e += term;
    }
    for (int k = 0; k < 10; ++k) e = e * e;
    const rigidd x = exp(twist<double>{w, v});
    const mat4<double> m = x.matrix();
    double diff = 0;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) diff = std::max(diff, std::abs(m[c][r] - e(r, c)));
    CHECK(diff <= 1e-12);
  }
}

TEMPLATE_TEST_CASE("rigid: pow", "[rigid]", float, double) {
  using T = TestType;
  for (int i = 0; i < 200; ++i) {
    const rigid<T> x = random_pose<T>();
    const rigid<T> h = pow(x, T(0.5));
    const rigid<T> hh = h * h;
    CHECK(rot_error(hh.rotation, x.rotation) <= tol<T>(1e-14, 2e-6));
    CHECK(dist(hh.translation, x.translation) <= tol<T>(1e-13, 2e-5));
    const rigid<T> z = pow(x, T(0));
    CHECK(z.rotation == quat<T>::identity());
    CHECK(z.translation == vec3<T>(0));
  }
}
