#include <catch2/catch.hpp>

#include <glm/gtc/quaternion.hpp>

#include "test_util.hpp"

using namespace posetween;
using namespace pt_test;

namespace {
const double hard_angles[] = {0.0, 1e-12, 1e-8, 1e-3, 0.5, M_PI / 2, 2.0, M_PI - 1e-8, M_PI};
}

TEMPLATE_TEST_CASE("quat: identity, factories and storage order", "[quat]", float, double) {
  using T = TestType;
  const auto id = quat<T>::identity();
  CHECK(id.x == 0);
  CHECK(id.y == 0);
  CHECK(id.z == 0);
  CHECK(id.w == 1);
  const auto a = quat<T>::from_xyzw(1, 2, 3, 4);
  const auto b = quat<T>::from_wxyz(4, 1, 2, 3);
  CHECK(a == b);
  // Storage order is x, y, z, w (glTF's and GLM's).
  const T* raw = &a.x;
  CHECK(raw[0] == 1);
  CHECK(raw[3] == 4);
  static_assert(sizeof(quat<T>) == 4 * sizeof(T), "packed");
}

TEMPLATE_TEST_CASE("quat: from_axis_angle normalises the axis and matches Eigen", "[quat]", float,
                   double) {
  using T = TestType;
  for (int i = 0; i < 200; ++i) {
    const vec3<double> axis = random_vector(uniform(0.1, 50));
    const double angle = uniform(-2 * M_PI, 2 * M_PI);
    const quat<T> q = quat<T>::from_axis_angle(to<T>(axis), T(angle));
    const Eigen::Quaterniond e(Eigen::AngleAxisd(angle, Eigen::Vector3d(axis.x, axis.y, axis.z).normalized()));
    CHECK(std::abs(double(q.norm()) - 1) <= tol<T>(4.5e-16, 1.2e-7));
    CHECK(rot_error(q, from_eigen(e)) <= tol<T>(1e-15, 4e-7));
  }
  CHECK(quat<T>::from_axis_angle(vec3<T>(0), T(0)) == quat<T>::identity());
}

TEMPLATE_TEST_CASE("quat: angle and axis at the hard angles", "[quat]", float, double) {
  using T = TestType;
  for (double angle : hard_angles) {
    const vec3<double> axis = random_unit();
    const quat<T> q = quat<T>::from_axis_angle(to<T>(axis), T(angle));
    const double got = double(q.angle());
    INFO("angle " << angle << " got " << got);
    // float: relative accuracy for tiny angles, absolute near pi.
    CHECK(std::abs(got - double(T(angle))) <= tol<T>(4e-16, 2e-7) * std::max(angle, 1e-300) + tol<T>(0, 0));
    // -q is the same rotation: same angle, same oriented axis.
    CHECK((-q).angle() == q.angle());
    if (angle > 0 && double(T(angle)) < M_PI) {
      CHECK(dist(q.axis(), axis) <= tol<T>(1e-15, 2e-7));
      CHECK(dist((-q).axis(), axis) <= tol<T>(1e-15, 2e-7));
    }
  }
  CHECK(quat<T>::identity().axis() == vec3<T>(0));
}

TEST_CASE("quat: angle of a tiny rotation in float is relative-accurate", "[quat]") {
  // acos(w) would return 0 (or 2.4e-4) here; atan2 keeps every digit.
  for (float angle : {1e-3f, 1e-5f, 1e-7f, 1e-20f}) {
    const quatf q = quatf::from_axis_angle({0.f, 0.f, 1.f}, angle);
    CHECK(std::abs(q.angle() - angle) <= 2e-7f * angle);
  }
}

TEMPLATE_TEST_CASE("quat: product, conjugate and inverse", "[quat]", float, double) {
  using T = TestType;
  for (int i = 0; i < 500; ++i) {
    const quatd a = random_rotation(), b = random_rotation();
    const quat<T> ab = to<T>(a) * to<T>(b);
    // Against Eigen's Hamilton product.
    CHECK(rot_error(ab, from_eigen(to_eigen(a) * to_eigen(b))) <= tol<T>(1e-15, 5e-7));
    // a * b rotates by b, then by a.
    const vec3<double> p = random_vector(3);
    CHECK(dist(ab.rotate(to<T>(p)), to<T>(a).rotate(to<T>(b).rotate(to<T>(p)))) <= tol<T>(4e-15, 4e-6));
    // q * conj(q) is the identity.
    const quat<T> qi = to<T>(a) * to<T>(a).conjugate();
    CHECK(rot_error(qi, quatd::identity()) <= tol<T>(1e-15, 5e-7));
    // inverse of a non-unit quaternion.
    const quat<T> s{T(2 * a.x), T(2 * a.y), T(2 * a.z), T(2 * a.w)};
    const quat<T> one = s * s.inverse();
    CHECK(std::abs(double(one.w) - 1) <= tol<T>(1e-15, 3e-7));
    CHECK(std::abs(double(one.x)) + std::abs(double(one.y)) + std::abs(double(one.z)) <= tol<T>(1e-15, 5e-7));
  }
}

TEMPLATE_TEST_CASE("quat: rotate and matrix agree with Eigen", "[quat]", float, double) {
  using T = TestType;
  for (int i = 0; i < 500; ++i) {
    const quatd q = random_rotation();
    const vec3<double> p = random_vector(10);
    const Eigen::Vector3d e = to_eigen(q) * Eigen::Vector3d(p.x, p.y, p.z);
    const vec3<double> ref(e.x(), e.y(), e.z());
    CHECK(dist(to<T>(q).rotate(to<T>(p)), ref) <= tol<T>(1e-14, 1e-5));
    CHECK(dist(to<T>(q).matrix() * to<T>(p), ref) <= tol<T>(1e-14, 1e-5));
    const Eigen::Matrix3d em = to_eigen(q).toRotationMatrix();
    CHECK((to_eigen(to_d<T>(to<T>(q)).matrix()) - em).norm() <= tol<T>(1e-15, 1e-6));
  }
}

TEST_CASE("quat: matrix of q and -q are equal, rotation is active and right-handed", "[quat]") {
  // A quarter turn about z takes x to y.
  const quatd q = quatd::from_axis_angle({0, 0, 1}, M_PI / 2);
  const vec3<double> y = q.rotate({1, 0, 0});
  CHECK(dist(y, vec3<double>(0, 1, 0)) <= 3e-16);
  const mat3<double> m = q.matrix(), n = (-q).matrix();
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) CHECK(m[c][r] == n[c][r]);
}

TEMPLATE_TEST_CASE("quat: matrix round trip at every angle", "[quat]", float, double) {
  using T = TestType;
  double worst = 0;
  for (double angle : hard_angles) {
    for (int i = 0; i < 50; ++i) {
      const vec3<double> axis = random_unit();
      const quat<T> q = quat<T>::from_axis_angle(to<T>(axis), T(angle));
      const quat<T> back = quat<T>::from_matrix(q.matrix());
      const double err = rot_error(q, back);
      worst = std::max(worst, err);
      INFO("angle " << angle << " error " << err);
      CHECK(err <= tol<T>(2e-14, 1e-6));
      CHECK(back.w >= 0);
    }
  }
  INFO("worst round trip " << worst);
  CHECK(worst <= tol<T>(2e-14, 1e-6));
}

TEST_CASE("quat: from_matrix of a tiny rotation keeps its relative digits", "[quat]") {
  for (double angle : {1e-12, 1e-8}) {
    const quatd q = quatd::from_axis_angle({1, 2, 3}, angle);
    const quatd back = quatd::from_matrix(q.matrix());
    INFO("angle " << angle);
    CHECK(std::abs(back.angle() - angle) <= 1e-15);
  }
}

TEST_CASE("quat: from_matrix of a noisy matrix is its SVD polar factor", "[quat]") {
  double worst = 0;
  for (int i = 0; i < 300; ++i) {
    const quatd q = random_rotation();
    mat3<double> m = q.matrix();
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) m[c][r] += 1e-3 * uniform();
    const Eigen::Matrix3d ref = svd_rotation(to_eigen(m));
    const quatd got = quatd::from_matrix(m);
    const double err = (to_eigen(got.matrix()) - ref).norm();
    worst = std::max(worst, err);
    CHECK(err <= 1e-9);
  }
  INFO("worst polar-factor distance " << worst);
  CHECK(worst <= 1e-12);
}

TEST_CASE("quat: from_matrix of arbitrary and mirrored matrices gives the best proper rotation",
          "[quat]") {
  for (int i = 0; i < 200; ++i) {
    mat3<double> m;
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) m[c][r] = uniform();
    if (i % 2) m[0] = -m[0];  // flip the determinant's sign half the time
    const Eigen::Matrix3d ref = svd_rotation(to_eigen(m));
    const quatd got = quatd::from_matrix(m);
    // Compare by the objective trace(R^T m): a tie would make R itself ambiguous.
    const double want = (ref.transpose() * to_eigen(m)).trace();
    const double have = (to_eigen(got.matrix()).transpose() * to_eigen(m)).trace();
    CHECK(have >= want - 1e-12);
    CHECK(std::abs(got.norm() - 1) <= 1e-15);
  }
}

TEMPLATE_TEST_CASE("quat: exp and log are inverse, also near 0 and pi", "[quat]", float, double) {
  using T = TestType;
  for (double angle : hard_angles) {
    for (int i = 0; i < 30; ++i) {
      const vec3<double> axis = random_unit();
      const quat<T> q = quat<T>::from_axis_angle(to<T>(axis), T(angle));
      const vec3<T> v = log(q);
      // |log q| is q's angle and points along its axis.
      CHECK(std::abs(double(detail::norm(v)) - double(q.angle())) <=
            tol<T>(4e-16, 2e-7) * std::max(1.0, angle));
      CHECK(rot_error(exp(v), q) <= tol<T>(2e-15, 5e-7));
      // log(-q) == log(q) except at exactly pi.
      if (angle < M_PI - 1e-3) CHECK(dist(log(-q), v) <= tol<T>(1e-15, 1e-7) * std::max(1.0, angle));
    }
  }
  CHECK(exp(vec3<T>(0)) == quat<T>::identity());
  CHECK(log(quat<T>::identity()) == vec3<T>(0));
  const vec3<T> tiny(T(1e-30), T(-2e-30), T(3e-30));
  const vec3<T> back = log(exp(tiny));
  CHECK(dist(back, tiny) <= 1e-45);
}

TEMPLATE_TEST_CASE("quat: pow scales the angle", "[quat]", float, double) {
  using T = TestType;
  for (int i = 0; i < 300; ++i) {
    const quat<T> q = to<T>(random_rotation());
    const T t = T(uniform(-2, 2));
    const quat<T> p = pow(q, t);
    // The angle of pow(q, t) is |t| angle(q), modulo the [0, pi] wrap.
    double want = std::abs(double(t) * double(q.angle()));
    want = std::fmod(want, 2 * M_PI);
    if (want > M_PI) want = 2 * M_PI - want;
    CHECK(std::abs(double(p.angle()) - want) <= tol<T>(2e-15, 1e-6));
    const quat<T> h = pow(q, T(0.5));
    CHECK(rot_error(h * h, q) <= tol<T>(2e-15, 1e-6));
  }
  const quat<T> q = to<T>(random_rotation());
  CHECK(pow(q, T(0)) == quat<T>::identity());
  CHECK(rot_error(pow(q, T(1)), q) <= tol<T>(1e-15, 3e-7));
}

TEMPLATE_TEST_CASE("quat: from_to is the smallest rotation between directions", "[quat]", float,
                   double) {
  using T = TestType;
  for (int i = 0; i < 300; ++i) {
    const vec3<double> u = random_unit(), v = random_unit();
    const quat<T> q = quat<T>::from_to(to<T>(u * 3.0), to<T>(v * 0.5));
    CHECK(dist(q.rotate(to<T>(u)), v) <= tol<T>(2e-15, 5e-7) * (1 + 1 / detail::norm(u + v)));
    // Smallest: the angle equals the angle between the directions.
    const double want = std::atan2(detail::norm(detail::cross(u, v)), detail::dot(u, v));
    CHECK(std::abs(double(q.angle()) - want) <= tol<T>(1e-14, 1e-6));
  }
  // Equal and opposite directions.
  const vec3<T> x(1, 0, 0);
  CHECK(quat<T>::from_to(x, x * T(2)) == quat<T>::identity());
  const quat<T> flip = quat<T>::from_to(vec3<T>(1, 2, 3), vec3<T>(-1, -2, -3));
  CHECK(std::abs(double(flip.angle()) - M_PI) <= tol<T>(1e-15, 3e-7));
  CHECK(dist(flip.rotate(vec3<T>(1, 2, 3)), vec3<T>(-1, -2, -3)) <= tol<T>(1e-14, 2e-6));
  CHECK(flip == quat<T>::from_to(vec3<T>(1, 2, 3), vec3<T>(-1, -2, -3)));  // deterministic
}

TEMPLATE_TEST_CASE("quat: GLM conversions in one call", "[quat]", float, double) {
  using T = TestType;
  const quat<T> q = to<T>(random_rotation());
  const glm::qua<T> g = q.to_glm();
  CHECK(g.x == q.x);
  CHECK(g.y == q.y);
  CHECK(g.z == q.z);
  CHECK(g.w == q.w);
  CHECK(quat<T>::from_glm(g) == q);
  const vec3<T> p(T(0.3), T(-1.2), T(2.5));
  CHECK(dist(g * p, q.rotate(p)) <= tol<T>(1e-15, 1e-6));
  const mat3<T> gm = glm::mat3_cast(g), m = q.matrix();
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) CHECK(std::abs(double(gm[c][r] - m[c][r])) <= tol<T>(1e-15, 1e-6));
}

TEST_CASE("quat: long double compiles and is at least as accurate", "[quat]") {
  using L = long double;
  const quat<L> q = quat<L>::from_axis_angle({1, 2, 3}, L(1.25));
  const quat<L> back = quat<L>::from_matrix(q.matrix());
  CHECK(double(angle_between(q, back)) <= 1e-17);
  CHECK(double(std::abs(log(q).x - log(back).x)) <= 1e-17);
}
