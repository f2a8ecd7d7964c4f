#include <catch2/catch.hpp>

#include "test_util.hpp"

using namespace posetween;
using namespace pt_test;

TEMPLATE_TEST_CASE("interpolate: endpoints exact for both motions", "[interpolate]", float, double) {
  using T = TestType;
  for (motion m : {motion::decoupled, motion::screw}) {
    for (int i = 0; i < 100; ++i) {
      const rigid<T> a{to<T>(random_rotation()), to<T>(random_vector(5))};
      const rigid<T> b{to<T>(random_rotation()), to<T>(random_vector(5))};
      const vec3<T> c = to<T>(random_vector(2));
      const rigid<T> s = interpolate(a, b, T(0), m, c), e = interpolate(a, b, T(1), m, c);
      CHECK(s.rotation == a.rotation);
      CHECK(s.translation == a.translation);
      CHECK((e.rotation == b.rotation || e.rotation == -b.rotation));
      CHECK(e.translation == b.translation);
    }
  }
}

TEMPLATE_TEST_CASE("interpolate: decoupled follows the formula of DESIGN.md", "[interpolate]",
                   float, double) {
  using T = TestType;
  for (int i = 0; i < 300; ++i) {
    const rigid<T> x{to<T>(random_rotation()), to<T>(random_vector(5))};
    const vec3<double> c = random_vector(2), p = random_vector(2);
    const double t = uniform(0, 1);
    const rigid<T> f = interpolate(rigid<T>::identity(), x, T(t), motion::decoupled, to<T>(c));
    // p -> R(t)(p - c) + c + t (X(c) - c), in double from the same inputs.
    const rigidd xd{to_d(x.rotation), to_d(x.translation)};
    const quatd rt = slerp(quatd::identity(), xd.rotation, t);
    const vec3<double> want = rt.rotate(p - c) + c + (xd.apply(c) - c) * t;
    CHECK(dist(f.apply(to<T>(p)), want) <= tol<T>(1e-13, 4e-6));
    // The pivot moves on a straight line at constant speed.
    CHECK(dist(f.apply(to<T>(c)), c + (xd.apply(c) - c) * t) <= tol<T>(1e-13, 4e-6));
  }
}

TEMPLATE_TEST_CASE("interpolate: decoupled between two general poses", "[interpolate]", float,
                   double) {
  using T = TestType;
  for (int i = 0; i < 100; ++i) {
    const rigid<T> a{to<T>(random_rotation()), to<T>(random_vector(5))};
    const rigid<T> b{to<T>(random_rotation()), to<T>(random_vector(5))};
    const vec3<T> c = to<T>(random_vector(2));
    const T t = T(uniform(0, 1));
    const rigid<T> f = interpolate(a, b, t, motion::decoupled, c);
    CHECK(rot_error(f.rotation, slerp(a.rotation, b.rotation, t)) <= tol<T>(1e-15, 3e-7));
    const vec3<T> want = a.apply(c) + (b.apply(c) - a.apply(c)) * t;
    CHECK(dist(f.apply(c), want) <= tol<T>(1e-13, 4e-6));
  }
}

TEMPLATE_TEST_CASE("interpolate: screw halves compose to the whole", "[interpolate]", float, double) {
  using T = TestType;
  double worst = 0;
  for (int i = 0; i < 500; ++i) {
    const rigid<T> x{to<T>(random_rotation()), to<T>(random_vector(10))};
    const rigid<T> h = interpolate(rigid<T>::identity(), x, T(0.5), motion::screw);
    const rigid<T> hh = h * h;
    const double e = std::max(rot_error(hh.rotation, x.rotation), dist(hh.translation, x.translation));
    worst = std::max(worst, e);
  }
  INFO("worst |h*h - X| " << worst);
  CHECK(worst <= tol<T>(1e-11, 1e-4));
}

TEMPLATE_TEST_CASE("interpolate: screw keeps points on the axis fixed", "[interpolate]", float,
                   double) {
  using T = TestType;
  for (double angle : {1e-9, 0.3, 2.0, M_PI - 1e-6}) {
    for (int i = 0; i < 50; ++i) {
      const vec3<double> axis = random_unit(), c = random_vector(5);
      // A pure rotation about the line through c along axis.
      const rigid<T> x = rigid<T>::about(to<T>(quatd::from_axis_angle(axis, angle)), to<T>(c));
      for (double t : {0.1, 0.5, 0.77}) {
        const rigid<T> f = interpolate(rigid<T>::identity(), x, T(t), motion::screw);
        for (double s : {-2.0, 0.0, 3.0}) {
          const vec3<double> p = c + axis * s;
          INFO("angle " << angle << " t " << t);
          CHECK(dist(f.apply(to<T>(p)), p) <= tol<T>(1e-12, 2e-5));
        }
        CHECK(std::abs(rot_error(f.rotation, quatd::identity()) - t * angle) <= tol<T>(1e-14, 1e-6));
      }
    }
  }
}

TEMPLATE_TEST_CASE("interpolate: screw of a pure translation is linear", "[interpolate]", float,
                   double) {
  using T = TestType;
  const vec3<T> d(T(3), T(-1), T(0.5));
  const rigid<T> x = rigid<T>::from_translation(d);
  for (T t : {T(0.1), T(0.5), T(0.9)}) {
    const rigid<T> f = interpolate(rigid<T>::identity(), x, t, motion::screw);
    CHECK(f.rotation == quat<T>::identity());
    CHECK(dist(f.translation, d * t) <= tol<T>(1e-15, 1e-7));
  }
}

TEMPLATE_TEST_CASE("interpolate: screw slides along its axis proportionally", "[interpolate]",
                   float, double) {
  using T = TestType;
  // Rotation about z through (1, 2, 0) with a slide of 4 along z.
  const vec3<T> c(1, 2, 0);
  const rigid<T> x = rigid<T>::from_translation(vec3<T>(0, 0, 4)) *
                     rigid<T>::about(quat<T>::from_axis_angle({0, 0, 1}, T(2.5)), c);
  for (T t : {T(0.25), T(0.5), T(0.75)}) {
    const rigid<T> f = interpolate(rigid<T>::identity(), x, t, motion::screw);
    CHECK(dist(f.apply(c), c + vec3<T>(0, 0, 4) * t) <= tol<T>(1e-13, 5e-6));
    CHECK(std::abs(double(f.rotation.angle()) - 2.5 * double(t)) <= tol<T>(1e-14, 1e-6));
  }
}

TEST_CASE("interpolate: screw is continuous through tiny rotations", "[interpolate]") {
  // As the angle shrinks the screw tends to the straight translation.
  const vec3<double> d(2, 1, -1);
  for (double angle : {1e-4, 1e-8, 1e-12, 0.0}) {
    const rigidd x{quatd::from_axis_angle({1, 1, 0}, angle), d};
    const rigidd f = interpolate(rigidd::identity(), x, 0.5, motion::screw);
    const rigidd g = interpolate(rigidd::identity(), x, 0.5, motion::decoupled);
    INFO("angle " << angle);
    CHECK(dist(f.translation, g.translation) <= 3 * angle + 1e-15);
    CHECK(rot_error(f.rotation, g.rotation) <= 1e-16);
  }
}

TEST_CASE("interpolate: screw near and at a half turn", "[interpolate]") {
  for (double angle : {M_PI - 1e-9, M_PI}) {
    const rigidd x{quatd::from_axis_angle({0, 1, 0}, angle), {1, 2, 3}};
    const rigidd h = interpolate(rigidd::identity(), x, 0.5, motion::screw);
    const rigidd hh = h * h;
    CHECK(rot_error(hh.rotation, x.rotation) <= 1e-15);
    CHECK(dist(hh.translation, x.translation) <= 1e-13);
  }
}

TEMPLATE_TEST_CASE("interpolate: the rotation angle grows linearly with t", "[interpolate]", float,
                   double) {
  using T = TestType;
  for (motion m : {motion::decoupled, motion::screw}) {
    const rigid<T> x{to<T>(quatd::from_axis_angle(random_unit(), 2.0)), to<T>(random_vector(4))};
    for (int k = 1; k < 10; ++k) {
      const T t = T(k) / T(10);
      const rigid<T> f = interpolate(rigid<T>::identity(), x, t, m, vec3<T>(1, 0, 0));
      CHECK(std::abs(double(f.rotation.angle()) - 2.0 * double(t)) <= tol<T>(1e-14, 1e-6));
    }
  }
}
