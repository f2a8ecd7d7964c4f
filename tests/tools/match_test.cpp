// The matching stage on its own: scenes in, poses in START's vertex order out.
#include <catch2/catch.hpp>

#include "match/match.hpp"
#include "match/nearest.hpp"

#include <posetween/quat.hpp>

using namespace posetween::scene;

namespace {
scene_data triangle_fan(std::size_t n, double dx) {
  scene_data s;
  for (std::size_t i = 0; i < n; ++i) s.geometry.positions.emplace_back(double(i) + dx, double(i * i % 7), 0.5);
  for (std::uint32_t i = 1; i + 1 < n; ++i) {
    s.geometry.face_sizes.push_back(3);
    s.geometry.face_indices.insert(s.geometry.face_indices.end(), {0, i, i + 1});
  }
  return s;
}
}  // namespace

TEST_CASE("match: by index keeps the pose's own vertices in order", "[stages][match]") {
  const scene_data a = triangle_fan(6, 0);
  scene_data b = triangle_fan(6, 3);
  b.geometry.normals.assign(6, vec3d(0, 0, 1));
  const matched_pose m = match_by_index(a, "a.obj", std::move(b), "b.obj");
  CHECK(m.path == "b.obj");
  REQUIRE(m.positions.size() == 6);
  CHECK(m.positions[5].x == 8.0);
  CHECK(m.normals.size() == 6);
  const matched_pose s = match_start(a, "a.obj");
  CHECK(s.path == "a.obj");
  CHECK(s.positions.empty());  // START's own, without a copy
}

TEST_CASE("match: a different vertex count or different faces is refused, naming both files", "[stages][match]") {
  const scene_data a = triangle_fan(6, 0);
  try {
    match_by_index(a, "a.obj", triangle_fan(7, 0), "b.obj");
    FAIL("no error");
  } catch (const io_error& e) {
    CHECK(std::string(e.what()) == "b.obj: has 7 vertices, a.obj has 6: the poses must be the same mesh");
  }
  scene_data c = triangle_fan(6, 0);
  std::swap(c.geometry.face_indices[7], c.geometry.face_indices[8]);  // face 2 turned over
  try {
    match_by_index(a, "a.obj", std::move(c), "c.obj");
    FAIL("no error");
  } catch (const io_error& e) {
    CHECK_THAT(e.what(), Catch::Contains("c.obj: its faces differ from a.obj's (4 vs 4 faces, first difference at face 2)"));
  }
}

TEST_CASE("match: parts paired by name, order and least travel", "[stages][match]") {
  // Three triangles; the pose lists them in another order, each moved a little.
  scene_data a, b;
  const std::vector<std::string> names{"x", "y", "z"};
  const std::vector<std::size_t> order{2, 0, 1};  // b's part q is a's part order[q]
  for (std::size_t q = 0; q < 3; ++q) {
    for (scene_data* s : {&a, &b}) {
      const std::size_t src = s == &a ? q : order[q];
      part p;
      p.name = names[src];
      const std::uint32_t base = std::uint32_t(s->geometry.positions.size());
      for (std::uint32_t i = 0; i < 3; ++i) {
        s->geometry.positions.push_back(vec3d(10.0 * double(src) + i, double(i * i), s == &b ? 0.1 : 0.0));
        p.vertices.push_back(base + i);
      }
      p.faces.push_back(std::uint32_t(s->geometry.face_sizes.size()));
      s->geometry.face_sizes.push_back(3);
      s->geometry.face_indices.insert(s->geometry.face_indices.end(), {base, base + 1, base + 2});
      s->parts.push_back(p);
    }
  }
  const std::string pa = "a.gltf", pb = "b.gltf";
  const scene_parts sa{a, a.parts, pa}, sb{b, b.parts, pb};
  std::string used;
  const auto by_name = pair_parts(sa, sb, part_matching::automatic, 1e-3, used);
  CHECK(used == "name");
  CHECK(by_name == std::vector<std::size_t>{1, 2, 0});
  CHECK(pair_parts(sa, sb, part_matching::nearest, 1e-3, used) == by_name);
  CHECK(pair_parts(sa, sb, part_matching::order, 1e-3, used) == std::vector<std::size_t>{0, 1, 2});
  const matched_pose m = match_parts(sa, sb, by_name);
  CHECK(m.positions[0] == vec3d(0, 0, 0.1));  // a's part x, vertex 0, as b moved it
  // Names that do not agree: listed on both sides.
  b.parts[0].name = "w";
  try {
    pair_parts(sa, sb, part_matching::name, 1e-3, used);
    FAIL("no error");
  } catch (const io_error& e) {
    CHECK_THAT(e.what(), Catch::Contains("missing here: z") && Catch::Contains("not in a.gltf: w"));
  }
}

TEST_CASE("match: nearest fits each part once when all are congruent, and finds a shuffle", "[stages][match]") {
  // 300 copies of one triangle, each turned its own way; the pose lists them
  // shuffled, each moved by less than half their spacing: the least travel
  // pairs every part with its own copy.
  const std::size_t n = 300;
  scene_data a, b;
  std::vector<std::size_t> shuffle(n);
  for (std::size_t q = 0; q < n; ++q) shuffle[q] = (q * 7 + 3) % n;  // b's part q is a's part shuffle[q]
  auto add = [](scene_data& s, std::size_t k, double dx) {
    part p;
    p.name = "t" + std::to_string(s.parts.size());
    const posetween::quatd r = posetween::quatd::from_axis_angle({1.0, double(k % 5), 2.0}, 0.01 * double(k));
    const vec3d at(10.0 * double(k % 20) + dx, 10.0 * double(k / 20), 0.0);
    for (const vec3d& c : {vec3d(0, 0, 0), vec3d(2, 0, 0), vec3d(0, 1, 0)}) {
      p.vertices.push_back(std::uint32_t(s.geometry.positions.size()));
      s.geometry.positions.push_back(r.rotate(c) + at);
    }
    p.faces.push_back(std::uint32_t(s.geometry.face_sizes.size()));
    s.geometry.face_sizes.push_back(3);
    s.geometry.face_indices.insert(s.geometry.face_indices.end(), p.vertices.begin(), p.vertices.end());
    s.parts.push_back(p);
  };
  for (std::size_t k = 0; k < n; ++k) add(a, k, 0.0);
  for (std::size_t q = 0; q < n; ++q) add(b, shuffle[q], 1.5);
  const std::string pa = "a.gltf", pb = "b.gltf";
  nearest_stats stats;
  const auto pairs = pair_nearest({a, a.parts, pa}, {b, b.parts, pb}, 1e-6, &stats);
  CHECK(stats.classes == 1);
  CHECK(stats.clusters == 1);
  CHECK(stats.fits == 2 * n - 1);  // each part against the cluster's first, nothing pairwise
  for (std::size_t q = 0; q < n; ++q) CHECK(pairs[shuffle[q]] == q);
  // A part bent out of shape has no partner of its shape: refused.
  b.geometry.positions[b.parts[0].vertices[1]].z += 0.5;
  CHECK_THROWS_AS(pair_nearest({a, a.parts, pa}, {b, b.parts, pb}, 1e-6), io_error);
}
