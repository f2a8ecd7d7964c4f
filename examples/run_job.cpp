// The whole job through the scene library (posetween::scene), as tween_cli
// runs it: two pose files in, a frame sequence out, the report back; then
// the same motion planned from meshes in memory.
//
//   example_run_job START.obj END.obj OUT_FOLDER
//
// Links posetween::scene (find_package(posetween REQUIRED COMPONENTS scene)).

#include <cstdio>
#include <string>
#include <vector>

#include <posetween/scene.hpp>

namespace ps = posetween::scene;

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s START END OUT_FOLDER\n", argv[0]);
    return 2;
  }
  ps::job job;
  job.inputs = {argv[1], argv[2]};
  job.output = std::string(argv[3]) + "/frame_%02d.obj";
  job.frames = 5;
  job.ease = ps::parse_ease("in-out");
  ps::events events;
  events.info = [](const std::string& m) { std::printf("info: %s\n", m.c_str()); };
  events.warning = [](const std::string& m) { std::printf("warning: %s\n", m.c_str()); };
  try {
    const ps::report report = ps::run(job, events);
    std::printf("%zu files, rms %.3g, status %s\n", report.done->outputs.size(), report.fit->rms,
                report.done->status.c_str());

    // The same motion from meshes in memory: START as read, and END's
    // vertices (in START's order).
    ps::scene_data start = ps::read_scene(argv[1]);
    const ps::scene_data end = ps::read_scene(argv[2]);
    ps::motion_settings how;
    how.frames = 5;
    how.ease = job.ease;
    const ps::plan plan(start.geometry, {}, {start.geometry.positions, end.geometry.positions}, how);
    std::vector<double> xyz(3 * plan.vertex_count());
    plan.positions(2, xyz.data());  // the middle frame, as frame_02.obj holds it
    const posetween::rigidd half = plan.body_pose(0, 2);
    std::printf("frame 2: vertex 0 at (%.6g, %.6g, %.6g); body turned %.6g rad\n", xyz[0], xyz[1], xyz[2],
                half.rotation.angle());
  } catch (const ps::error& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return e.exit_status();
  }
  return 0;
}
