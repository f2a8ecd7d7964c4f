// The assignment solver and --match-parts nearest on problems given on
// standard input, for tests/assignment_scipy.py (the reference is scipy's
// linear_sum_assignment). Input, one problem:
//
//   dense N PER_ROW          then N lines of N costs ("inf" forbids a pair)
//   parts N TOLERANCE        then N lines of START's triangles, N of the
//                            pose's (9 numbers each: three vertices)
//
// Output: "columns c0 c1 ..." (the partner of each row or START part), or
// "none" (no complete pairing; for parts, the error's message follows).
#include <iostream>
#include <string>

#include "match/assignment.hpp"
#include "match/match.hpp"

using namespace posetween::scene;

namespace {

void print(const std::vector<std::size_t>& columns) {
  std::cout << "columns";
  for (const std::size_t c : columns) std::cout << ' ' << c;
  std::cout << '\n';
}

scene_data triangles(std::size_t n) {
  scene_data s;
  for (std::size_t k = 0; k < n; ++k) {
    part p;
    p.name = "t" + std::to_string(k);
    for (std::uint32_t i = 0; i < 3; ++i) {
      vec3d v;
      std::cin >> v.x >> v.y >> v.z;
      p.vertices.push_back(std::uint32_t(s.geometry.positions.size()));
      s.geometry.positions.push_back(v);
    }
    p.faces.push_back(std::uint32_t(s.geometry.face_sizes.size()));
    s.geometry.face_sizes.push_back(3);
    s.geometry.face_indices.insert(s.geometry.face_indices.end(), p.vertices.begin(), p.vertices.end());
    s.parts.push_back(p);
  }
  return s;
}

}  // namespace

int main() {
  std::string kind;
  std::size_t n = 0;
  std::cin >> kind >> n;
  if (kind == "dense") {
    std::size_t per_row = 16;
    std::cin >> per_row;
    std::vector<double> cost(n * n);
    for (auto& c : cost) {
      std::string t;
      std::cin >> t;
      c = t == "inf" ? assignment_forbidden : std::stod(t);
    }
    // A small per_row makes the solver choose candidates again and again.
    const auto columns = solve_assignment(cost, n, per_row);
    if (columns.empty()) std::cout << "none\n";
    else print(columns);
    return 0;
  }
  if (kind == "parts") {
    double tolerance = 0;
    std::cin >> tolerance;
    const scene_data a = triangles(n), b = triangles(n);
    const std::string pa = "start.gltf", pb = "pose.gltf";
    std::string used;
    try {
      print(pair_parts({a, a.parts, pa}, {b, b.parts, pb}, part_matching::nearest, tolerance, used));
    } catch (const io_error& e) {
      std::cout << "none " << e.what() << '\n';
    }
    return 0;
  }
  std::cerr << "unknown problem kind: " << kind << '\n';
  return 2;
}
