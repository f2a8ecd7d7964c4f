// fit_rigid: recover the motion between two poses of a mesh from all its
// vertices, and read the diagnostics.
#include <posetween/fit.hpp>
#include <posetween/slerp.hpp>

#include <cstdio>
#include <vector>

int main() {
  using namespace posetween;
  // The eight corners of a box, and the same box moved (plus a little noise,
  // as after a round trip through a file format with few digits).
  std::vector<vec3<double>> start, end;
  const rigidd truth{quatd::from_axis_angle({1, 2, 2}, 0.8), {5, -1, 2}};
  for (int i = 0; i < 8; ++i) {
    const vec3<double> p(i & 1 ? 2.0 : 0.0, i & 2 ? 1.0 : 0.0, i & 4 ? 0.5 : 0.0);
    start.push_back(p);
    end.push_back(truth.apply(p) + vec3<double>(1e-5 * ((i * 7) % 3 - 1), 0, 0));
  }

  const fit_result<double> f = fit_rigid(start, end);
  if (!f) {
    std::printf("fit failed: %s\n", to_string(f.status));
    return 1;
  }
  const quatd& q = f.transform.rotation;
  std::printf("rotation (x y z w) = (%.6f, %.6f, %.6f, %.6f), %.6f rad\n", q.x, q.y, q.z, q.w, q.angle());
  std::printf("translation = (%.6f, %.6f, %.6f)\n", f.transform.translation.x,
              f.transform.translation.y, f.transform.translation.z);
  std::printf("rms %.3g, max error %.3g, rank %d, uniqueness %.3f\n", f.rms, f.max_error, f.rank,
              f.uniqueness);

  // Collinear vertices cannot fix the roll about their line: the fit says
  // so and still returns the smallest rotation that fits.
  const std::vector<vec3<double>> line{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  std::vector<vec3<double>> moved;
  for (const auto& p : line) moved.push_back(truth.apply(p));
  const fit_result<double> g = fit_rigid(line, moved);
  std::printf("collinear: status %s, rms %.3g\n", to_string(g.status), g.rms);
  return angle_between(q, truth.rotation) < 1e-4 && g.status == fit_status::degenerate ? 0 : 1;
}
