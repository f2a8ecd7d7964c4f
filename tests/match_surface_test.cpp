// match_surfaces (include/posetween/match_surface.hpp): two triangulations
// of one surface, their vertices different, registered from the surfaces.
#include <catch2/catch.hpp>

#include <posetween/match_surface.hpp>

#include "test_util.hpp"

using namespace posetween;
using namespace pt_test;

namespace {

/// A bumpy torus as a grid of quads; `split` 0: each quad as two triangles;
/// 1: each quad as four about a centre vertex (a re-meshed export whose
/// vertices are START's plus the centres).
struct grid {
  std::vector<vec3<double>> v;
  std::vector<std::uint32_t> tri;
};

vec3<double> torus_point(double u, double w) {
  const double r = 1 + 0.35 * std::cos(w) + 0.04 * std::sin(3 * u + 1) * std::cos(2 * w);
  return {r * std::cos(u), 0.8 * r * std::sin(u), 0.35 * std::sin(w) + 0.05 * std::cos(u)};
}

grid torus(int nu, int nw, int split) {
  grid g;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nw; ++j) g.v.push_back(torus_point(2 * M_PI * i / nu, 2 * M_PI * j / nw));
  auto id = [&](int i, int j) { return std::uint32_t((i % nu) * nw + (j % nw)); };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nw; ++j) {
      const std::uint32_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if (split == 0) {
        g.tri.insert(g.tri.end(), {a, b, c, a, c, d});
      } else {
        const std::uint32_t m = std::uint32_t(g.v.size());
        g.v.push_back((g.v[a] + g.v[b] + g.v[c] + g.v[d]) / 4.0);
        g.tri.insert(g.tri.end(), {a, b, m, b, c, m, c, d, m, d, a, m});
      }
    }
  return g;
}

}  // namespace

TEST_CASE("match_surfaces: a re-meshed copy, moved, is registered from the surfaces", "[match]") {
  const grid a = torus(48, 24, 0), b = torus(48, 24, 1);
  const rigidd x{random_rotation(), random_vector(5)};
  std::vector<vec3<double>> moved;
  for (const auto& p : b.v) moved.push_back(x.apply(p));
  const auto m = match_surfaces(a.v, a.tri, moved, b.tri, 1e-4);
  INFO("status " << to_string(m.status) << ", rms " << m.rms << ", rotation error " << rot_error(m.transform.rotation, x.rotation));
  REQUIRE(m.status == match_status::ok);
  // START's vertices are on END's surface (END keeps them and adds centres).
  CHECK(m.rms <= 1e-9);
  CHECK(rot_error(m.transform.rotation, x.rotation) <= 1e-8);
  CHECK(dist(m.transform.translation, x.translation) <= 1e-8);
}

TEST_CASE("match_surfaces: scaled, flat and unrelated surfaces say so", "[match]") {
  const grid a = torus(32, 16, 0);
  std::vector<vec3<double>> big;
  for (const auto& p : a.v) big.push_back(p * 1.2);
  CHECK(match_surfaces(a.v, a.tri, big, a.tri, 1e-4).status == match_status::scaled);
  const std::vector<vec3<double>> square{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const std::vector<std::uint32_t> two{0, 1, 2, 0, 2, 3};
  CHECK(match_surfaces(square, two, square, two, 1e-4).status != match_status::ok);  // principal moments equal in the plane... and a flat axis
  std::vector<vec3<double>> bent = a.v;
  for (auto& p : bent) p.z += 0.3 * p.x * p.x;
  const auto m = match_surfaces(a.v, a.tri, bent, a.tri, 1e-4);
  CHECK((m.status == match_status::no_match || m.status == match_status::scaled));
  CHECK(match_surfaces(std::vector<vec3<double>>{}, {}, a.v, a.tri, 1e-4).status == match_status::too_few_points);
}
