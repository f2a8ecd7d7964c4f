// Uses only the public names that DESIGN.md fixes; exits non-zero if the
// library gives a wrong answer.
#include <posetween/posetween.hpp>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

int main() {
  using namespace posetween;
  const quat<double> q = quat<double>::from_axis_angle(vec3<double>(0, 0, 1), 1.0);
  const rigid<double> x{q, vec3<double>(1, 2, 3)};
  std::vector<vec3<double>> a{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, b;
  for (const auto& p : a) b.push_back(x.apply(p));
  const fit_result<double> f = fit_rigid(a, b);
  const rigid<double> half = interpolate(rigid<double>::identity(), f.transform, 0.5, motion::screw);
  const quat<double> s = slerp(quat<double>::identity(), q, 0.5);
  const bool ok = bool(f) && f.rms < 1e-12 && std::abs((half * half).rotation.angle() - 1.0) < 1e-12 &&
                  std::abs(s.angle() - 0.5) < 1e-12 && x.inverse().apply(x.apply(a[1])).x > 0.999 &&
                  std::string(to_string(f.status)) == "ok" && x.matrix()[3][0] == 1.0 &&
                  q.matrix()[0][0] == q.rotate(vec3<double>(1, 0, 0)).x &&
                  (q * quat<double>::identity()).w == q.w && rigid<double>::identity().apply(a[1]).x == 1.0;
  std::printf("posetween %s: fit rms %g, %s\n", version_string(), f.rms, ok ? "ok" : "WRONG");
  return ok ? 0 : 1;
}
