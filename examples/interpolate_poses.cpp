// interpolate: the two motions between two poses of one object.
#include <posetween/interpolate.hpp>

#include <cstdio>

int main() {
  using namespace posetween;
  // End pose: a half-turn-and-a-bit about z around the point (2, 0, 0),
  // plus a lift along z.
  const rigidd end = rigidd::from_translation({0, 0, 3}) *
                     rigidd::about(quatd::from_axis_angle({0, 0, 1}, 2.5), {2, 0, 0});
  const vec3<double> centroid(1, 1, 0);  // the pivot of the decoupled motion

  for (int k = 0; k <= 4; ++k) {
    const double t = k / 4.0;
    const rigidd d = interpolate(rigidd::identity(), end, t, motion::decoupled, centroid);
    const rigidd s = interpolate(rigidd::identity(), end, t, motion::screw);
    const vec3<double> pd = d.apply(centroid), ps = s.apply(centroid);
    // decoupled: the centroid glides on a straight line.
    // screw: it spirals about the fixed axis through (2, 0, z).
    std::printf("t = %.2f  decoupled centroid (%6.3f, %6.3f, %6.3f)   screw (%6.3f, %6.3f, %6.3f)\n",
                t, pd.x, pd.y, pd.z, ps.x, ps.y, ps.z);
  }
  // The screw axis does not move sideways: (2, 0, 0) only slides up.
  const vec3<double> on_axis = interpolate(rigidd::identity(), end, 0.5, motion::screw).apply({2, 0, 0});
  std::printf("axis point at t = 0.5: (%.3f, %.3f, %.3f)\n", on_axis.x, on_axis.y, on_axis.z);
  return std::abs(on_axis.x - 2) + std::abs(on_axis.y) + std::abs(on_axis.z - 1.5) < 1e-12 ? 0 : 1;
}
