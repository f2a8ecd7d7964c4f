// match_rigid (include/posetween/match_rigid.hpp): the correspondence of a
// permuted point set, exactly; symmetric shapes counted with their groups'
// orders; mirror images, scaled copies and bad input told apart.
#include <catch2/catch.hpp>

#include <algorithm>
#include <numeric>

#include <posetween/match_rigid.hpp>

#include "test_util.hpp"

using namespace posetween;
using namespace pt_test;

namespace {

std::vector<std::uint32_t> shuffled(std::size_t n) {
  std::vector<std::uint32_t> p(n);
  std::iota(p.begin(), p.end(), 0u);
  std::shuffle(p.begin(), p.end(), rng());
  return p;
}

/// `to[k] = x(from[perm[k]])`, so from point i is to point inverse[i].
template <class T>
std::vector<vec3<T>> moved_permuted(const std::vector<vec3<double>>& from, const rigidd& x, const std::vector<std::uint32_t>& perm) {
  std::vector<vec3<T>> to(from.size());
  for (std::size_t k = 0; k < perm.size(); ++k) to[k] = pt_test::to<T>(x.apply(from[perm[k]]));
  return to;
}

std::vector<std::uint32_t> inverse_of(const std::vector<std::uint32_t>& perm) {
  std::vector<std::uint32_t> inv(perm.size());
  for (std::uint32_t k = 0; k < perm.size(); ++k) inv[perm[k]] = k;
  return inv;
}

std::vector<vec3<double>> ngon(int n, double z, double r = 1) {
  std::vector<vec3<double>> v;
  for (int i = 0; i < n; ++i) v.emplace_back(r * std::cos(2 * M_PI * i / n), r * std::sin(2 * M_PI * i / n), z);
  return v;
}

std::size_t symmetries_of(const std::vector<vec3<double>>& v) {
  const rigidd x{random_rotation(), random_vector(5)};
  const auto to = moved_permuted<double>(v, x, shuffled(v.size()));
  match_options<double> o;
  o.tolerance = 1e-9;
  const auto m = match_rigid(v, to, o);
  return m.status == match_status::symmetric || m.status == match_status::ok ? m.symmetries.size() : 0;
}

}  // namespace

TEMPLATE_TEST_CASE("match_rigid: a permuted, moved copy is matched one to one", "[match]", float, double) {
  for (std::size_t n : {3u, 4u, 10u, 1000u, 20000u}) {
    std::vector<vec3<double>> from(n);
    for (auto& p : from) p = pt_test::to<double>(to<TestType>(random_vector(2) + vec3<double>(1e3, 0, 0)));
    const rigidd x{random_rotation(), random_vector(100)};
    const auto perm = shuffled(n);
    const auto to = moved_permuted<TestType>(from, x, perm);
    std::vector<vec3<TestType>> from_t(n);
    for (std::size_t i = 0; i < n; ++i) from_t[i] = pt_test::to<TestType>(from[i]);
    match_options<TestType> o;
    // The precision the coordinates hold: a few ulps of their size (1e3).
    o.tolerance = TestType(sizeof(TestType) == 8 ? 1e-9 : 1e-3);
    const auto m = match_rigid(from_t, to, o);
    INFO("n " << n);
    REQUIRE(m.status == match_status::ok);
    CHECK(m.partner == inverse_of(perm));  // 100% of the correspondence
    CHECK(m.symmetries.size() == 1);
    // float: the rounding of coordinates of size 1e3 (6e-5) over a spread of 2.
    CHECK(rot_error(m.transform.rotation, x.rotation) <= tol<TestType>(1e-12, 1e-4));
    CHECK(double(m.max_error) <= double(o.tolerance));
  }
}

TEST_CASE("match_rigid: exact data in double recover the rotation to 1e-9 rad and better", "[match]") {
  std::vector<vec3<double>> from(5000);
  for (auto& p : from) p = random_vector(1);
  double worst = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const rigidd x{random_rotation(), random_vector(10)};
    const auto m = match_rigid(from, moved_permuted<double>(from, x, shuffled(from.size())), match_options<double>{1e-9});
    REQUIRE(m.status == match_status::ok);
    worst = std::max(worst, rot_error(m.transform.rotation, x.rotation));
  }
  INFO("worst rotation error " << worst);
  CHECK(worst <= 1e-14);
}

TEST_CASE("match_rigid: the symmetry groups' orders", "[match]") {
  std::vector<vec3<double>> cube;
  for (int i = 0; i < 8; ++i) cube.emplace_back(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
  CHECK(symmetries_of(cube) == 24);
  CHECK(symmetries_of({{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}}) == 12);  // regular tetrahedron
  std::vector<vec3<double>> box;
  for (int i = 0; i < 8; ++i) box.emplace_back(i & 1 ? 1 : -1, i & 2 ? 2 : -2, i & 4 ? 3 : -3);
  CHECK(symmetries_of(box) == 4);
  for (int n : {3, 5, 8}) {
    auto prism = ngon(n, -0.6);
    const auto top = ngon(n, 0.6);
    prism.insert(prism.end(), top.begin(), top.end());
    CHECK(symmetries_of(prism) == std::size_t(2 * n));
    auto pyramid = ngon(n, 0);
    pyramid.emplace_back(0, 0, 1.4);
    CHECK(symmetries_of(pyramid) == std::size_t(n));
  }
  // Symmetric: the result carries the motion that turns least.
  const rigidd x{quatd::from_axis_angle({0, 0, 1}, 0.1), {0, 0, 0}};
  const auto m = match_rigid(cube, moved_permuted<double>(cube, x, shuffled(8)), match_options<double>{1e-9});
  REQUIRE(m.status == match_status::symmetric);
  CHECK(m.transform.rotation.angle() == Approx(0.1).epsilon(1e-12));
}

TEST_CASE("match_rigid: mirror images, scaled copies and unrelated sets say what they are", "[match]") {
  std::vector<vec3<double>> from(300);
  for (auto& p : from) p = random_vector(1);
  const rigidd x{random_rotation(), random_vector(3)};
  auto to = moved_permuted<double>(from, x, shuffled(from.size()));
  std::vector<vec3<double>> mirrored = from, scaled = from, other = from;
  for (auto& p : mirrored) p.x = -p.x;
  for (auto& p : scaled) p *= 1.5;
  for (auto& p : other) p = random_vector(1);
  const match_options<double> o{1e-9};
  CHECK(match_rigid(from, moved_permuted<double>(mirrored, x, shuffled(300)), o).status == match_status::mirror_image);
  const auto s = match_rigid(from, moved_permuted<double>(scaled, x, shuffled(300)), o);
  CHECK(s.status == match_status::scaled);
  CHECK(double(s.scale) == Approx(1.5).epsilon(1e-12));
  const auto n = match_rigid(from, other, o);
  CHECK(n.status == match_status::no_match);
  CHECK(n.best_matched < 300);
  CHECK(n.best_rms > 1e-9);  // what the tolerance would need, from the closest frame
  CHECK(std::isfinite(n.best_rms));
  // Bad input.
  CHECK(match_rigid(from, std::vector<vec3<double>>(from.begin(), from.end() - 1), o).status == match_status::size_mismatch);
  CHECK(match_rigid(std::vector<vec3<double>>(2), std::vector<vec3<double>>(2), o).status == match_status::too_few_points);
  auto nan = to;
  nan[7].y = NAN;
  CHECK(match_rigid(from, nan, o).status == match_status::non_finite);
  CHECK(match_rigid(from, to, match_options<double>{0}).status == match_status::non_finite);
  std::vector<vec3<double>> line(20);
  for (std::size_t i = 0; i < line.size(); ++i) line[i] = vec3<double>(double(i), 2 * double(i), 0);
  CHECK(match_rigid(line, line, o).status == match_status::degenerate);
  CHECK(std::string(to_string(match_status::mirror_image)) == "mirror_image");
}

TEST_CASE("match_rigid: near-duplicates closer than the tolerance are settled, not refused", "[match]") {
  // Pairs of distinct points 1e-7 apart (a scan's near-duplicates), moved
  // with rounding noise of 1e-8 and a tolerance of 1e-6: the greedy pass
  // can take a pair crossed; the settling swaps it back.
  std::vector<vec3<double>> from;
  for (int i = 0; i < 2000; ++i) {
    const vec3<double> p = random_vector(1);
    from.push_back(p);
    if (i % 4 == 0) from.push_back(p + random_unit() * 1e-7);
    if (i % 50 == 0) from.push_back(p);  // an exact duplicate too
  }
  const rigidd x{random_rotation(), random_vector(3)};
  const auto perm = shuffled(from.size());
  auto to = moved_permuted<double>(from, x, perm);
  for (auto& p : to) p += random_unit() * 1e-8;
  const auto m = match_rigid(from, to, match_options<double>{1e-6});
  REQUIRE(m.status == match_status::ok);
  const auto inv = inverse_of(perm);
  std::size_t wrong = 0;
  for (std::size_t i = 0; i < from.size(); ++i)
    if (m.partner[i] != inv[i] && detail::norm(from[i] - from[perm[m.partner[i]]]) > 0) ++wrong;  // exact duplicates are either
  CHECK(wrong == 0);
  CHECK(rot_error(m.transform.rotation, x.rotation) <= 1e-7);
}
