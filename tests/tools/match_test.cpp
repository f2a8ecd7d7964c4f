// The matching stage on its own: scenes in, poses in START's vertex order out.
#include <catch2/catch.hpp>

#include "match.hpp"

using namespace tween;

namespace {
scene triangle_fan(std::size_t n, double dx) {
  scene s;
  for (std::size_t i = 0; i < n; ++i) s.geometry.positions.emplace_back(double(i) + dx, double(i * i % 7), 0.5);
  for (std::uint32_t i = 1; i + 1 < n; ++i) {
    s.geometry.face_sizes.push_back(3);
    s.geometry.face_indices.insert(s.geometry.face_indices.end(), {0, i, i + 1});
  }
  return s;
}
}  // namespace

TEST_CASE("match: by index keeps the pose's own vertices in order", "[stages][match]") {
  const scene a = triangle_fan(6, 0);
  scene b = triangle_fan(6, 3);
  b.geometry.normals.assign(6, vec3d(0, 0, 1));
  const matched_pose m = match_by_index(a, "a.obj", std::move(b), "b.obj");
  CHECK(m.path == "b.obj");
  REQUIRE(m.positions.size() == 6);
  CHECK(m.positions[5].x == 8.0);
  CHECK(m.normals.size() == 6);
  const matched_pose s = match_start(a, "a.obj");
  CHECK(s.positions == a.geometry.positions);
}

TEST_CASE("match: a different vertex count or different faces is refused, naming both files", "[stages][match]") {
  const scene a = triangle_fan(6, 0);
  try {
    match_by_index(a, "a.obj", triangle_fan(7, 0), "b.obj");
    FAIL("no error");
  } catch (const io_error& e) {
    CHECK(std::string(e.what()) == "b.obj: has 7 vertices, a.obj has 6: the poses must be the same mesh");
  }
  scene c = triangle_fan(6, 0);
  std::swap(c.geometry.face_indices[7], c.geometry.face_indices[8]);  // face 2 turned over
  try {
    match_by_index(a, "a.obj", std::move(c), "c.obj");
    FAIL("no error");
  } catch (const io_error& e) {
    CHECK_THAT(e.what(), Catch::Contains("c.obj: its faces differ from a.obj's (4 vs 4 faces, first difference at face 2)"));
  }
}
