// Prints the worst errors of the core maths over random inputs (fixed seed):
// the accuracy figures quoted in the closing notes and the README. Not a
// timing, and not a test (the tests assert the bounds); run by hand:
//   build-rel/bench/accuracy_report
#include <cstdio>

#include <Eigen/Geometry>

#include "test_util.hpp"

using namespace posetween;
using namespace pt_test;

namespace {

std::vector<vec3<double>> cloud(std::size_t n, double size, const vec3<double>& offset) {
  std::vector<vec3<double>> p;
  for (std::size_t i = 0; i < n; ++i) p.push_back(offset + random_vector(size));
  return p;
}

std::vector<vec3<double>> moved(const std::vector<vec3<double>>& p, const rigidd& x) {
  std::vector<vec3<double>> q;
  for (const auto& v : p) q.push_back(x.apply(v));
  return q;
}

void report_slerp() {
  double norm = 0, speed = 0, relative = 0, in_float = 0;
  for (int i = 0; i < 5000; ++i) {
    const quatd a = random_rotation(), b = random_rotation();
    const double total = rot_error(a, b);
    for (int k = 0; k <= 16; ++k) {
      const double t = k / 16.0;
      const quatd q = slerp(a, b, t);
      norm = std::max(norm, std::abs(q.norm() - 1));
      speed = std::max(speed, std::abs(rot_error(a, q) - t * total));
    }
  }
  for (double total : {1e-4, 1e-3, 1e-2})
    for (int i = 0; i < 500; ++i) {
      const quatd a = random_rotation();
      const quatd b = a * quatd::from_axis_angle(random_unit(), total);
      const double m = rot_error(a, b);
      for (int k = 1; k < 10; ++k) {
        const double t = k / 10.0;
        relative = std::max(relative, std::abs(rot_error(a, slerp(a, b, t)) - t * m) / (t * m));
      }
    }
  for (int i = 0; i < 500; ++i) {
    const quatf b = quatf::from_axis_angle(to<float>(random_unit()), 1e-3f);
    const double total = rot_error(quatf::identity(), b);
    for (int k = 1; k < 8; ++k) {
      const float t = float(k) / 8.f;
      in_float = std::max(in_float, std::abs(rot_error(quatf::identity(), slerp(quatf::identity(), b, t)) - t * total));
    }
  }
  std::printf("slerp: max ||q|-1| %.2g; max deviation from constant speed %.2g rad; relative, total 1e-4..1e-2: %.2g;"
              " float at 1e-3 rad: %.2g rad\n", norm, speed, relative, in_float);
}

void report_matrix_and_rigid() {
  double round_trip = 0, polar = 0, rigid_err = 0, screw = 0;
  for (double angle : {0.0, 1e-12, 1e-8, M_PI / 2, M_PI - 1e-8, M_PI})
    for (int i = 0; i < 500; ++i) {
      const quatd q = quatd::from_axis_angle(random_unit(), angle);
      round_trip = std::max(round_trip, rot_error(q, quatd::from_matrix(q.matrix())));
    }
  for (int i = 0; i < 1000; ++i) {
    mat3<double> m = random_rotation().matrix();
    for (int c = 0; c < 3; ++c)
      for (int r = 0; r < 3; ++r) m[c][r] += 1e-3 * uniform();
    polar = std::max(polar, (to_eigen(quatd::from_matrix(m).matrix()) - svd_rotation(to_eigen(m))).norm());
  }
  for (int i = 0; i < 2000; ++i) {
    const rigidd a{random_rotation(), random_vector(5)}, b{random_rotation(), random_vector(5)};
    const vec3<double> p = random_vector(3);
    rigid_err = std::max({rigid_err, dist(a.inverse().apply(a.apply(p)), p), dist((a * b).apply(p), a.apply(b.apply(p))),
                          dist(vec3<double>(a.matrix() * glm::dvec4(p, 1)), a.apply(p))});
    const rigidd h = interpolate(rigidd::identity(), a, 0.5, motion::screw), hh = h * h;
    screw = std::max({screw, rot_error(hh.rotation, a.rotation), dist(hh.translation, a.translation)});
  }
  std::printf("quat-matrix round trip %.2g rad; polar factor distance %.2g; rigid apply/inverse/compose/matrix %.2g;"
              " screw half^2 vs X %.2g\n", round_trip, polar, rigid_err, screw);
}

void report_fit() {
  double unit = 0, scales = 0, far = 0;
  for (int i = 0; i < 200; ++i) {
    const rigidd x{random_rotation(), random_vector(3)};
    const auto a = cloud(100, 1, vec3<double>(0));
    unit = std::max(unit, rot_error(fit_rigid(a, moved(a, x)).transform.rotation, x.rotation));
  }
  for (double s : {1e-6, 1e-3, 1e3, 1e8})
    for (int i = 0; i < 100; ++i) {
      const rigidd x{random_rotation(), random_vector(3 * s)};
      const auto a = cloud(50, s, vec3<double>(0));
      scales = std::max(scales, rot_error(fit_rigid(a, moved(a, x)).transform.rotation, x.rotation));
    }
  for (int i = 0; i < 200; ++i) {
    const rigidd x{random_rotation(), random_vector(3)};
    const auto a = cloud(200, 1, random_unit() * 1e6);
    far = std::max(far, rot_error(fit_rigid(a, moved(a, x)).transform.rotation, x.rotation));
  }
  double rms = 0, rotation = 0, in_float = 0;
  for (int i = 0; i < 200; ++i) {
    const rigidd x{random_rotation(), random_vector(3)};
    const auto a = cloud(500, 1, vec3<double>(0));
    auto b = moved(a, x);
    for (auto& v : b) v += random_vector(0.05);
    const auto f = fit_rigid(a, b);
    Eigen::Matrix3Xd ea(3, a.size()), eb(3, a.size());
    for (std::size_t j = 0; j < a.size(); ++j) {
      ea.col(Eigen::Index(j)) << a[j].x, a[j].y, a[j].z;
      eb.col(Eigen::Index(j)) << b[j].x, b[j].y, b[j].z;
    }
    const Eigen::Matrix4d u = Eigen::umeyama(ea, eb, false);
    const rigidd ux{quatd::from_matrix(from_eigen(u.topLeftCorner<3, 3>())), {u(0, 3), u(1, 3), u(2, 3)}};
    double se = 0;
    for (std::size_t j = 0; j < a.size(); ++j) {
      const auto d = ux.apply(a[j]) - b[j];
      se += detail::dot(d, d);
    }
    const double eigen_rms = std::sqrt(se / double(a.size()));
    rms = std::max(rms, std::abs(f.rms - eigen_rms) / eigen_rms);
    rotation = std::max(rotation, rot_error(f.transform.rotation, ux.rotation));
  }
  for (int i = 0; i < 200; ++i) {
    const rigidd x{random_rotation(), random_vector(3)};
    const auto a = cloud(500, 1, random_unit() * 1e4);
    std::vector<vec3<float>> fa, fb;
    std::vector<vec3<double>> da, db;
    for (const auto& p : a) {
      fa.push_back(to<float>(p));
      fb.push_back(to<float>(x.apply(p)));
      da.push_back(to_d(fa.back()));
      db.push_back(to_d(fb.back()));
    }
    in_float = std::max(in_float, rot_error(fit_rigid(fa, fb).transform.rotation, fit_rigid(da, db).transform.rotation));
  }
  std::printf("fit_rigid exact data: unit size %.2g rad, sizes 1e-6..1e8 %.2g rad, 1e6 from the origin %.2g rad\n",
              unit, scales, far);
  std::printf("fit_rigid noisy vs Eigen::umeyama: rms %.2g relative, rotation %.2g rad;"
              " float 1e4 from the origin vs the double fit of the same data: %.2g rad\n", rms, rotation, in_float);
}

}  // namespace

int main() {
  report_slerp();
  report_matrix_and_rigid();
  report_fit();
}
