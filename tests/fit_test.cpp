#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include "test_util.hpp"

using namespace posetween;
using namespace pt_test;

namespace {

std::vector<vec3<double>> random_cloud(std::size_t n, double size = 1, vec3<double> offset = vec3<double>(0)) {
  std::vector<vec3<double>> p(n);
  for (auto& v : p) v = offset + random_vector(size);
  return p;
}

std::vector<vec3<double>> moved(const std::vector<vec3<double>>& p, const rigidd& x) {
  std::vector<vec3<double>> q;
  for (const auto& v : p) q.push_back(x.apply(v));
  return q;
}

template <class T> std::vector<vec3<T>> as(const std::vector<vec3<double>>& p) {
  std::vector<vec3<T>> q;
  for (const auto& v : p) q.push_back(to<T>(v));
  return q;
}

/// Kabsch by SVD with the determinant fix, in long double-free Eigen double:
/// the independent reference for noisy data.
struct kabsch_ref {
  Eigen::Matrix3d r;
  Eigen::Vector3d t;
  double rms;
};
kabsch_ref kabsch(const std::vector<vec3<double>>& a, const std::vector<vec3<double>>& b) {
  const std::size_t n = a.size();
  Eigen::Vector3d ma = Eigen::Vector3d::Zero(), mb = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    ma += Eigen::Vector3d(a[i].x, a[i].y, a[i].z);
    mb += Eigen::Vector3d(b[i].x, b[i].y, b[i].z);
  }
  ma /= double(n);
  mb /= double(n);
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < n; ++i)
    h += (Eigen::Vector3d(b[i].x, b[i].y, b[i].z) - mb) * (Eigen::Vector3d(a[i].x, a[i].y, a[i].z) - ma).transpose();
  kabsch_ref k;
  k.r = svd_rotation(h);
  k.t = mb - k.r * ma;
  double se = 0;
  for (std::size_t i = 0; i < n; ++i)
    se += (k.r * Eigen::Vector3d(a[i].x, a[i].y, a[i].z) + k.t - Eigen::Vector3d(b[i].x, b[i].y, b[i].z)).squaredNorm();
  k.rms = std::sqrt(se / double(n));
  return k;
}

}  // namespace

TEMPLATE_TEST_CASE("fit_rigid: recovers a random pose from exact data", "[fit]", float, double) {
  using T = TestType;
  double worst = 0;
  for (std::size_t n : {3u, 4u, 8u, 100u, 1000u}) {
    for (int i = 0; i < 40; ++i) {
      const rigidd x{random_rotation(), random_vector(3)};
      const auto a = random_cloud(n);
      const auto fa = as<T>(a), fb = as<T>(moved(a, x));
      const fit_result<T> f = fit_rigid(fa, fb);
      REQUIRE(f.status == fit_status::ok);
      CHECK(bool(f));
      CHECK(f.rank == (n == 3 ? 2 : 3));
      CHECK(f.scale == T(1));
      const double e = rot_error(f.transform.rotation, x.rotation);
      worst = std::max(worst, e);
      CHECK(e <= tol<T>(1e-13, 3e-6));
      CHECK(dist(f.transform.translation, x.translation) <= tol<T>(1e-13, 1e-5));
      CHECK(double(f.rms) <= tol<T>(1e-14, 1e-6));
      CHECK(double(f.max_error) >= double(f.rms));
      CHECK(f.uniqueness > T(0));
    }
  }
  INFO("worst rotation error " << worst);
}

TEST_CASE("fit_rigid: relative precision does not depend on the units", "[fit]") {
  for (double size : {1e-6, 1e-3, 1.0, 1e3, 1e6, 1e8}) {
    double worst = 0, worst_t = 0;
    for (int i = 0; i < 50; ++i) {
      const rigidd x{random_rotation(), random_vector(3 * size)};
      const auto a = random_cloud(50, size);
      const auto f = fit_rigid(a, moved(a, x));
      REQUIRE(f.status == fit_status::ok);
      worst = std::max(worst, rot_error(f.transform.rotation, x.rotation));
      worst_t = std::max(worst_t, dist(f.transform.translation, x.translation) / size);
      CHECK(double(f.rms) <= 1e-13 * size);
    }
    INFO("size " << size << ": worst rotation error " << worst << ", translation/size " << worst_t);
    CHECK(worst <= 1e-12);
    CHECK(worst_t <= 1e-12);
  }
}

TEST_CASE("fit_rigid: coordinates too large to square, and very heavy weights, still fit", "[fit]") {
  // Found by the fuzzer (fuzz/regressions/fit): finite points whose moments
  // overflow were called non_finite. They are fitted scaled by a power of
  // two, exactly, so the relative precision is that of any other size.
  for (double size : {1e155, 1e200, 1e300}) {
    const rigidd x{random_rotation(), random_vector(size)};
    const auto a = random_cloud(50, size);
    const auto f = fit_rigid(a, moved(a, x));
    INFO("size " << size);
    REQUIRE(f.status == fit_status::ok);
    CHECK(rot_error(f.transform.rotation, x.rotation) <= 1e-12);
    CHECK(dist(f.transform.translation, x.translation) <= 1e-12 * size);
    CHECK(double(f.rms) <= 1e-13 * size);
    CHECK(std::isfinite(f.max_error));
  }
  const rigidd x{random_rotation(), random_vector(3)};
  const auto a = random_cloud(20);
  std::vector<double> w(a.size(), 1e307);
  w[3] = 1.7e308;
  fit_options<double> o;
  o.weights = w.data();
  o.weight_count = w.size();
  const auto f = fit_rigid(a, moved(a, x), o);
  REQUIRE(f.status == fit_status::ok);
  CHECK(rot_error(f.transform.rotation, x.rotation) <= 1e-12);
  // Corners at the largest double need a translation past it: non_finite,
  // not an infinite answer (fuzz/regressions/fit).
  const double big = std::numeric_limits<double>::max();
  const std::vector<vec3<double>> c0{{0, big, big}, {big, big, big}, {big, 1, 1}};
  const std::vector<vec3<double>> c1{{big, big, big}, {big, big, big}, {1, 1, 1}};
  CHECK(fit_rigid(c0, c1).status == fit_status::non_finite);
  // Weights 1e308 apart with a scale: one point carries all the weight, so
  // the source has no spread and no scale (was infinite; fuzz/regressions/fit).
  {
    const std::vector<vec3<double>> p0{{1e-8, 1e-8, 1e-8}, {1e-8, 1e-8, 1e-300}, {-1, 1000, 1e-8}, {994.3, 1e8, 1e-8}};
    const std::vector<vec3<double>> p1{{1e-8, 1e-8, 1e-8}, {1e-8, 1e-8, 1e-8}, {1000, 1e8, -1}, {0, 1e-8, 1e-8}};
    std::vector<double> heavy{42.5, 1000, std::numeric_limits<double>::max(), std::numeric_limits<double>::min()};
    fit_options<double> ho;
    ho.weights = heavy.data();
    ho.weight_count = heavy.size();
    ho.with_scale = true;
    const auto hf = fit_rigid(p0, p1, ho);
    CHECK(hf.status == fit_status::degenerate);
    CHECK(hf.scale == 1.0);
    CHECK(detail::finite(hf.transform.translation));
  }
  // Truly non-finite input is still refused.
  auto b = a;
  b[2].y = 1e308 * 10;
  CHECK(fit_rigid(b, moved(a, x)).status == fit_status::non_finite);
}

TEST_CASE("fit_rigid: a unit object far from the origin", "[fit]") {
  for (double far : {1e3, 1e6}) {
    double worst = 0;
    for (int i = 0; i < 50; ++i) {
      const vec3<double> offset = random_unit() * far;
      const rigidd x{random_rotation(), random_vector(3)};
      const auto a = random_cloud(200, 1, offset);
      const auto f = fit_rigid(a, moved(a, x));
      REQUIRE(f.status == fit_status::ok);
      worst = std::max(worst, rot_error(f.transform.rotation, x.rotation));
    }
    INFO(far << " away: worst rotation error " << worst);
    CHECK(worst <= 1e-8);
  }
}

TEST_CASE("fit_rigid: noisy data matches SVD Kabsch and Eigen::umeyama", "[fit]") {
  double worst_rms = 0, worst_rot = 0;
  for (std::size_t n : {4u, 10u, 100u, 2000u}) {
    for (int i = 0; i < 30; ++i) {
      const rigidd x{random_rotation(), random_vector(3)};
      const auto a = random_cloud(n);
      auto b = moved(a, x);
      for (auto& v : b) v += random_vector(0.05);
      const auto f = fit_rigid(a, b);
      REQUIRE(f.status == fit_status::ok);
      const kabsch_ref k = kabsch(a, b);
      const double rel = std::abs(f.rms - k.rms) / k.rms;
      const quatd kq = quatd::from_matrix(from_eigen(k.r));
      worst_rms = std::max(worst_rms, rel);
      worst_rot = std::max(worst_rot, rot_error(f.transform.rotation, kq));
      CHECK(rel <= 1e-10);
      CHECK(rot_error(f.transform.rotation, kq) <= 1e-8);
      // Eigen's Umeyama (without scale) on the same data.
      Eigen::Matrix3Xd ea(3, n), eb(3, n);
      for (std::size_t j = 0; j < n; ++j) {
        ea.col(j) << a[j].x, a[j].y, a[j].z;
        eb.col(j) << b[j].x, b[j].y, b[j].z;
      }
      const Eigen::Matrix4d u = Eigen::umeyama(ea, eb, false);
      CHECK(rot_error(f.transform.rotation, quatd::from_matrix(from_eigen(u.topLeftCorner<3, 3>()))) <= 1e-8);
      CHECK(dist(f.transform.translation, vec3<double>(u(0, 3), u(1, 3), u(2, 3))) <= 1e-8);
      // The max error is the largest residual.
      double emax = 0;
      for (std::size_t j = 0; j < n; ++j) emax = std::max(emax, dist(f.apply(a[j]), b[j]));
      CHECK(std::abs(f.max_error - emax) <= 1e-14);
    }
  }
  INFO("worst rms relative difference " << worst_rms << ", rotation " << worst_rot);
}

TEST_CASE("fit_rigid: float input far from the origin matches the double fit of the same data",
          "[fit]") {
  double worst = 0;
  for (int i = 0; i < 50; ++i) {
    const vec3<double> offset = random_unit() * 1e4;
    const rigidd x{random_rotation(), random_vector(3)};
    const auto a = random_cloud(500, 1, offset);
    const auto fa = as<float>(a), fb = as<float>(moved(a, x));
    std::vector<vec3<double>> da, db;  // the same float data, in double
    for (std::size_t j = 0; j < fa.size(); ++j) {
      da.push_back(to_d(fa[j]));
      db.push_back(to_d(fb[j]));
    }
    const auto ff = fit_rigid(fa, fb);
    const auto fd = fit_rigid(da, db);
    REQUIRE(ff.status == fit_status::ok);
    worst = std::max(worst, rot_error(ff.transform.rotation, fd.transform.rotation));
  }
  INFO("worst float-vs-double rotation difference " << worst);
  CHECK(worst <= 2e-6);
}

TEMPLATE_TEST_CASE("fit_rigid: Umeyama's flat example is a rotation, not a mirror", "[fit]", float,
                   double) {
  using T = TestType;
  // Umeyama 1991, section III: in 2-D the best map is a reflection; in 3-D
  // it is exactly a half turn about the y axis.
  const std::vector<vec3<T>> a{{0, 0, 0}, {1, 0, 0}, {0, 2, 0}};
  const std::vector<vec3<T>> b{{0, 0, 0}, {-1, 0, 0}, {0, 2, 0}};
  const auto f = fit_rigid(a, b);
  CHECK(f.status == fit_status::ok);
  CHECK(f.rank == 2);
  CHECK(double(f.rms) <= tol<T>(1e-15, 1e-7));
  for (std::size_t i = 0; i < 3; ++i) CHECK(dist(f.apply(a[i]), b[i]) <= tol<T>(1e-15, 1e-6));
  CHECK(std::abs(double(f.transform.rotation.angle()) - M_PI) <= tol<T>(1e-15, 1e-6));
}

TEMPLATE_TEST_CASE("fit_rigid: square and triangle are exact", "[fit]", float, double) {
  using T = TestType;
  const rigidd x{random_rotation(), random_vector(3)};
  for (const auto& shape : {std::vector<vec3<double>>{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}},
                            std::vector<vec3<double>>{{0, 0, 0}, {1, 0, 0}, {0.3, 0.8, 0}}}) {
    const auto f = fit_rigid(as<T>(shape), as<T>(moved(shape, x)));
    CHECK(f.status == fit_status::ok);
    CHECK(f.rank == 2);
    CHECK(rot_error(f.transform.rotation, x.rotation) <= tol<T>(1e-14, 2e-6));
    CHECK(double(f.rms) <= tol<T>(1e-15, 1e-6));
  }
}

TEMPLATE_TEST_CASE("fit_rigid: collinear points are degenerate and get the minimal rotation",
                   "[fit]", float, double) {
  using T = TestType;
  for (int i = 0; i < 50; ++i) {
    const vec3<double> u = random_unit(), o = random_vector(2);
    std::vector<vec3<double>> a;
    for (double s : {-1.0, -0.2, 0.0, 0.5, 1.5}) a.push_back(o + u * s);
    const rigidd x{random_rotation(), random_vector(3)};
    const auto f = fit_rigid(as<T>(a), as<T>(moved(a, x)));
    CHECK(f.status == fit_status::degenerate);
    CHECK_FALSE(bool(f));
    CHECK(f.rank == 1);
    CHECK(f.uniqueness == T(0));
    CHECK(double(f.rms) <= tol<T>(1e-14, 2e-6));
    // Minimal: the angle is the angle between the lines' directions.
    const vec3<double> v = x.rotation.rotate(u);
    const double want = std::atan2(detail::norm(detail::cross(u, v)), detail::dot(u, v));
    CHECK(std::abs(double(f.transform.rotation.angle()) - want) <= tol<T>(1e-12, 2e-5));
  }
}

TEMPLATE_TEST_CASE("fit_rigid: one point, coincident points, collapsed target", "[fit]", float,
                   double) {
  using T = TestType;
  const std::vector<vec3<T>> one{{T(1), T(2), T(3)}}, there{{T(-4), T(5), T(0.5)}};
  auto f = fit_rigid(one, there);
  CHECK(f.status == fit_status::degenerate);
  CHECK(f.rank == 0);
  CHECK(f.transform.rotation == quat<T>::identity());
  CHECK(dist(f.apply(one[0]), there[0]) <= tol<T>(1e-15, 1e-6));

  const std::vector<vec3<T>> same(5, vec3<T>(T(7), T(7), T(7)));
  const std::vector<vec3<T>> other(5, vec3<T>(T(1), T(0), T(0)));
  f = fit_rigid(same, other);
  CHECK(f.status == fit_status::degenerate);
  CHECK(f.rank == 0);
  CHECK(double(f.rms) <= tol<T>(1e-15, 1e-6));

  const std::vector<vec3<T>> tri{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  f = fit_rigid(tri, std::vector<vec3<T>>(3, vec3<T>(1, 1, 1)));
  CHECK(f.status == fit_status::degenerate);
  CHECK(f.transform.rotation == quat<T>::identity());
}

TEMPLATE_TEST_CASE("fit_rigid: bad input comes back as a status", "[fit]", float, double) {
  using T = TestType;
  const std::vector<vec3<T>> a{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  CHECK(fit_rigid(std::vector<vec3<T>>{}, std::vector<vec3<T>>{}).status == fit_status::too_few_points);
  CHECK(fit_rigid(a, std::vector<vec3<T>>(3)).status == fit_status::size_mismatch);
  for (T bad : {std::numeric_limits<T>::quiet_NaN(), std::numeric_limits<T>::infinity()}) {
    for (std::size_t i = 0; i < a.size(); ++i) {
      for (int c = 0; c < 3; ++c) {
        auto b = a;
        b[i][c] = bad;
        CHECK(fit_rigid(a, b).status == fit_status::non_finite);
        CHECK(fit_rigid(b, a).status == fit_status::non_finite);
      }
    }
  }
  std::vector<T> w{1, 1, -1, 1};
  fit_options<T> o;
  o.weights = w.data();
  o.weight_count = w.size();
  CHECK(fit_rigid(a, a, o).status == fit_status::non_finite);
  w[2] = std::numeric_limits<T>::quiet_NaN();
  CHECK(fit_rigid(a, a, o).status == fit_status::non_finite);
  w.assign(4, T(0));
  CHECK(fit_rigid(a, a, o).status == fit_status::too_few_points);
  o.weight_count = 3;
  CHECK(fit_rigid(a, a, o).status == fit_status::size_mismatch);
  CHECK(std::string(to_string(fit_status::degenerate)) == "degenerate");
  CHECK(std::string(to_string(fit_status::non_finite)) == "non_finite");
}

TEST_CASE("fit_rigid: a weight of 2 is a duplicated point", "[fit]") {
  const rigidd x{random_rotation(), random_vector(3)};
  const auto a = random_cloud(20);
  auto b = moved(a, x);
  for (auto& v : b) v += random_vector(0.1);
  std::vector<double> w(a.size(), 1.0);
  auto a2 = a, b2 = b;
  for (std::size_t i = 0; i < 5; ++i) {
    w[i] = 2;
    a2.push_back(a[i]);
    b2.push_back(b[i]);
  }
  fit_options<double> o;
  o.weights = w.data();
  o.weight_count = w.size();
  const auto fw = fit_rigid(a, b, o);
  const auto fd = fit_rigid(a2, b2);
  CHECK(rot_error(fw.transform.rotation, fd.transform.rotation) <= 1e-13);
  CHECK(dist(fw.transform.translation, fd.transform.translation) <= 1e-13);
  CHECK(std::abs(fw.rms - fd.rms) <= 1e-13);
}

TEST_CASE("fit_rigid: with_scale matches Eigen::umeyama with scaling", "[fit]") {
  for (int i = 0; i < 50; ++i) {
    const double s = std::exp(uniform(-3, 3));
    const rigidd x{random_rotation(), random_vector(3)};
    const auto a = random_cloud(30);
    std::vector<vec3<double>> b;
    for (const auto& p : a) b.push_back(x.rotation.rotate(p) * s + x.translation + random_vector(0.01));
    fit_options<double> o;
    o.with_scale = true;
    const auto f = fit_rigid(a, b, o);
    REQUIRE(f.status == fit_status::ok);
    Eigen::Matrix3Xd ea(3, a.size()), eb(3, a.size());
    for (std::size_t j = 0; j < a.size(); ++j) {
      ea.col(j) << a[j].x, a[j].y, a[j].z;
      eb.col(j) << b[j].x, b[j].y, b[j].z;
    }
    const Eigen::Matrix4d u = Eigen::umeyama(ea, eb, true);
    const double es = u.topLeftCorner<3, 3>().col(0).norm();
    CHECK(std::abs(f.scale - es) <= 1e-12 * es);
    CHECK(rot_error(f.transform.rotation, quatd::from_matrix(from_eigen(u.topLeftCorner<3, 3>() / es))) <= 1e-9);
    CHECK(dist(f.transform.translation, vec3<double>(u(0, 3), u(1, 3), u(2, 3))) <= 1e-9 * (1 + s));
  }
  // Exact similarity data.
  const auto a = random_cloud(10);
  std::vector<vec3<double>> b;
  const quatd q = random_rotation();
  for (const auto& p : a) b.push_back(q.rotate(p) * 3.5 + vec3<double>(1, 2, 3));
  fit_options<double> o;
  o.with_scale = true;
  const auto f = fit_rigid(a, b, o);
  CHECK(std::abs(f.scale - 3.5) <= 1e-14);
  CHECK(f.rms <= 1e-14);
}

TEST_CASE("fit_rigid: mirrored input gets the best proper rotation", "[fit]") {
  for (int i = 0; i < 50; ++i) {
    const auto a = random_cloud(40);
    auto b = moved(a, rigidd{random_rotation(), random_vector(2)});
    for (auto& v : b) v.x = -v.x;  // a reflection: no rotation fits exactly
    const auto f = fit_rigid(a, b);
    const kabsch_ref k = kabsch(a, b);
    CHECK(std::abs(f.rms - k.rms) <= 1e-10 * k.rms);
    // A proper rotation: it is a unit quaternion, so its matrix has det +1.
    CHECK(std::abs(to_eigen(f.transform.rotation.matrix()).determinant() - 1) <= 1e-14);
  }
}

TEST_CASE("fit_rigid: strided views fit interleaved buffers without copying", "[fit]") {
  const rigidd x{random_rotation(), random_vector(3)};
  const auto a = random_cloud(64);
  const auto b = moved(a, x);
  // x y z nx ny nz u v per vertex, as in a typical vertex buffer.
  std::vector<double> ia(a.size() * 8, 9.0), ib(b.size() * 8, -9.0);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      ia[i * 8 + c] = a[i][c];
      ib[i * 8 + c] = b[i][c];
    }
  const auto f = fit_rigid(point_view<double>{ia.data(), a.size(), 8}, point_view<double>{ib.data(), b.size(), 8});
  const auto g = fit_rigid(a, b);
  CHECK(f.transform.rotation == g.transform.rotation);
  CHECK(f.transform.translation == g.transform.translation);
  CHECK(f.rms == g.rms);
  const auto h = fit_rigid(a.data(), b.data(), a.size());
  CHECK(h.transform.rotation == g.transform.rotation);
}

TEST_CASE("fit_rigid: without residuals the rms comes from the eigenvalue", "[fit]") {
  const auto a = random_cloud(100);
  auto b = moved(a, rigidd{random_rotation(), random_vector(3)});
  for (auto& v : b) v += random_vector(0.1);
  fit_options<double> o;
  o.residuals = false;
  const auto f = fit_rigid(a, b, o), g = fit_rigid(a, b);
  CHECK(f.transform.rotation == g.transform.rotation);
  CHECK(std::abs(f.rms - g.rms) <= 1e-10 * g.rms);
  CHECK(std::isnan(f.max_error));
}

TEST_CASE("fit_rigid: uniqueness separates well and barely determined rotations", "[fit]") {
  const rigidd x{random_rotation(), random_vector(3)};
  // A box: well determined.
  const auto box = random_cloud(50);
  const auto fb = fit_rigid(box, moved(box, x));
  // A needle 1e-4 wide: the roll about its axis is barely determined.
  std::vector<vec3<double>> needle;
  for (int i = 0; i < 50; ++i) needle.push_back(vec3<double>(uniform(), 1e-4 * uniform(), 1e-4 * uniform()));
  const auto fn = fit_rigid(needle, moved(needle, x));
  CHECK(fb.status == fit_status::ok);
  CHECK(fn.status == fit_status::ok);
  CHECK(fn.rank == 3);
  CHECK(fb.uniqueness > 0.1);
  CHECK(fn.uniqueness < 1e-6);
  CHECK(fn.uniqueness > 0);
  // Exact data still recovers the roll, to about eps / uniqueness (the
  // covariance squares the needle's width: its roll lives in entries 1e-8
  // of the largest).
  const double err = rot_error(fn.transform.rotation, x.rotation);
  INFO("needle: uniqueness " << fn.uniqueness << ", rotation error " << err);
  CHECK(err <= 16 * std::numeric_limits<double>::epsilon() / fn.uniqueness);
  CHECK(rot_error(fb.transform.rotation, x.rotation) <= 4e-15);
}

TEST_CASE("fit_rigid: float collinear points far from the origin are still collinear", "[fit]") {
  std::vector<vec3<float>> a, b;
  const quatd q = random_rotation();
  for (int i = 0; i < 10; ++i) {
    const vec3<double> p(1e4 + 0.1 * i, 2e4 + 0.2 * i, -3e4 + 0.3 * i);
    a.push_back(to<float>(p));
    b.push_back(to<float>(q.rotate(p)));
  }
  const auto f = fit_rigid(a, b);
  CHECK(f.rank == 1);
  CHECK(f.status == fit_status::degenerate);
}

TEST_CASE("horn_top: the QCP path agrees with the full Jacobi decomposition", "[fit][detail]") {
  // Random covariances from well separated to nearly degenerate spectra.
  double worst = 0;
  int jacobi_like = 0;
  for (int i = 0; i < 3000; ++i) {
    // S = U diag(1, d2, d3) V^T: the gap of Horn's matrix is 2 (d2 + d3).
    const double d2 = std::pow(10.0, -uniform(0, 9)), d3 = d2 * uniform(-1, 1);
    const Eigen::Matrix3d u = to_eigen(random_rotation().matrix()), v = to_eigen(random_rotation().matrix());
    const Eigen::Matrix3d m = u * Eigen::Vector3d(1, d2, d3).asDiagonal() * v.transpose();
    detail::cross_covariance<double> s{};
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) s[r][c] = m(r, c);
    const auto fast = detail::horn_top(s, std::sqrt(3.0) * 3.0);
    const auto ref = detail::horn_top_jacobi(detail::horn_matrix(s));
    const double gap = ref.lambda1 - ref.lambda2;
    const quatd a = quatd::from_wxyz(fast.q[0], fast.q[1], fast.q[2], fast.q[3]);
    const quatd b = quatd::from_wxyz(ref.q[0], ref.q[1], ref.q[2], ref.q[3]);
    const double err = rot_error(a, b);
    INFO("gap " << gap << " error " << err);
    CHECK(err <= 1e-14 / std::min(1.0, gap));
    CHECK(std::abs(fast.lambda1 - ref.lambda1) <= 1e-14);
    CHECK(std::abs(fast.lambda2 - ref.lambda2) <= 1e-6 + 1e-6 * std::abs(ref.lambda2));
    worst = std::max(worst, err * std::min(1.0, gap));
    jacobi_like += gap < 1e-3;
  }
  INFO("worst error x gap " << worst << " (" << jacobi_like << " nearly degenerate cases)");
  CHECK(jacobi_like > 10);
}
