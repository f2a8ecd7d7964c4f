// quat basics: build rotations, compose them, convert to matrices and back.
#include <posetween/quat.hpp>

#include <cstdio>

int main() {
  using namespace posetween;
  // A quarter turn about z, then a half turn about x. Composition reads
  // right to left: b * a rotates by a first.
  const quatd a = quatd::from_axis_angle({0, 0, 1}, 1.5707963267948966);
  const quatd b = quatd::from_axis_angle({1, 0, 0}, 3.141592653589793);
  const quatd ba = b * a;

  const vec3<double> p = ba.rotate({1, 0, 0});  // x -> y (by a) -> -y (by b)
  std::printf("rotated x axis: (%.3f, %.3f, %.3f)\n", p.x, p.y, p.z);
  std::printf("angle %.6f rad, axis (%.3f, %.3f, %.3f)\n", ba.angle(), ba.axis().x, ba.axis().y,
              ba.axis().z);

  // Matrix round trip: from_matrix is exact at every angle, also at pi.
  const quatd back = quatd::from_matrix(ba.matrix());
  std::printf("round trip through the matrix: |dot| = %.17f\n", std::abs(dot(back, ba)));

  // The rotation vector (log) and back (exp).
  const vec3<double> v = log(ba);
  std::printf("rotation vector (%.6f, %.6f, %.6f)\n", v.x, v.y, v.z);
  return std::abs(p.y + 1) < 1e-15 && std::abs(std::abs(dot(back, ba)) - 1) < 1e-15 ? 0 : 1;
}
