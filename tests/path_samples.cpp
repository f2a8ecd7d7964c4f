// Samples a smooth posetween path for tests/path_scipy.py: reads the keys
// from stdin ("ends chord|natural", then "key t qx qy qz qw" lines, then
// "sample t" lines) and prints "rotation t qx qy qz qw wx wy wz" for each
// sample, omega being the angular velocity in the body frame (scipy's).
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>

#include <posetween/path.hpp>

int main() {
  using namespace posetween;
  std::vector<rigidd> keys;
  std::vector<double> times, samples;
  path_options<double> o;
  o.kind = path_kind::smooth;
  std::string line;
  while (std::getline(std::cin, line)) {
    std::istringstream in(line);
    std::string what;
    in >> what;
    if (what == "ends") {
      std::string e;
      in >> e;
      o.ends = e == "natural" ? end_condition::natural : end_condition::chord;
    } else if (what == "key") {
      double t;
      quatd q;
      in >> t >> q.x >> q.y >> q.z >> q.w;
      times.push_back(t);
      keys.push_back({q, vec3<double>(0)});
    } else if (what == "sample") {
      double t;
      in >> t;
      samples.push_back(t);
    }
  }
  const auto p = make_path(keys, times, o);
  if (!p) {
    std::fprintf(stderr, "path_samples: %s\n", to_string(p.status()));
    return 1;
  }
  std::printf("iterations %d\n", p.iterations());
  for (const double t : samples) {
    const rigidd x = p.at(t);
    const vec3<double> w = x.rotation.conjugate().rotate(p.angular_velocity(t));
    std::printf("rotation %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", t, x.rotation.x, x.rotation.y,
                x.rotation.z, x.rotation.w, w.x, w.y, w.z);
  }
  return 0;
}
