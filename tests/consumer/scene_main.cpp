// A user of the scene library: writes two poses of a tetrahedron, runs the
// job on them, and checks the files and the report; then plans the same
// motion in memory. Exits non-zero on a wrong answer.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <posetween/scene.hpp>

namespace ps = posetween::scene;
using posetween::vec3;

int main(int argc, char** argv) {
  const std::filesystem::path dir = argc > 1 ? argv[1] : "scene_consumer_out";
  std::filesystem::create_directories(dir);
  const std::vector<vec3<double>> a{{0, 0, 0}, {1, 0, 0}, {0, 2, 0}, {0, 0, 3}};
  const posetween::rigidd x{posetween::quatd::from_axis_angle({0, 0, 1}, 1.0), {4, 5, 6}};
  for (const auto& [name, moved] : {std::pair{"a.obj", false}, std::pair{"b.obj", true}}) {
    std::ofstream f(dir / name);
    for (const auto& p : a) {
      const auto q = moved ? x.apply(p) : p;
      f.precision(17);
      f << "v " << q.x << ' ' << q.y << ' ' << q.z << '\n';
    }
    f << "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
  }
  ps::job job;
  job.inputs = {(dir / "a.obj").string(), (dir / "b.obj").string()};
  job.output = (dir / "f%d.obj").string();
  job.frames = 3;
  const ps::report r = ps::run(job);
  bool ok = r.done && r.done->outputs.size() == 3 && std::filesystem::exists(dir / "f2.obj") && r.fit->rms < 1e-9 &&
            std::abs(r.done->transform.rotation.angle() - 1.0) < 1e-9 &&
            r.to_json().find("\"status\": \"ok\"") != std::string::npos;
  bool refused = false;
  try {
    job.frames = 1;
    ps::run(job);
  } catch (const ps::usage_error& e) {
    refused = e.exit_status() == 2;
  }
  ps::mesh m;
  m.positions = a;
  std::vector<vec3<double>> b;
  for (const auto& p : a) b.push_back(x.apply(p));
  ps::motion_settings how;
  how.frames = 3;
  const ps::plan plan(m, {}, {a, b}, how);
  std::vector<double> end(12);
  plan.positions(2, end.data());
  ok = ok && refused && std::abs(end[3] - b[1].x) < 1e-12 && std::abs(plan.body_pose(0, 1).rotation.angle() - 0.5) < 1e-9;
  std::printf("posetween::scene: %s\n", ok ? "ok" : "WRONG");
  return ok ? 0 : 1;
}
