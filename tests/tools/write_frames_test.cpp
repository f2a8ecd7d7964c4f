// The writing stage on its own: a plan in, files out (read back by hand).
#include <catch2/catch.hpp>

#include <atomic>
#include <fstream>
#include <sstream>

#include "encode_mesh.hpp"
#include "stage_util.hpp"
#include "write_frames.hpp"

using namespace tween;

namespace {
mesh square() {
  mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0.25}};
  m.face_sizes = {4};
  m.face_indices = {0, 1, 2, 3};
  return m;
}
std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST_CASE("encode_mesh: OBJ and OFF text, the shortest float by default", "[stages][write]") {
  const mesh m = square();
  std::string out;
  encode_mesh(out, mesh_format::obj, m, m.positions, {}, number_format{});
  CHECK(out == "# posetween frame\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0.25\nf 1 2 3 4\n");
  encode_mesh(out, mesh_format::off, m, {{0.1, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, {}, number_format{3});
  CHECK(out == "OFF\n4 1 0\n0.1 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
  encode_mesh(out, mesh_format::stl, m, m.positions, {}, number_format{});
  CHECK(out.size() == 84 + 2 * 50);  // one quad, two triangles
}

TEST_CASE("output spec: -o decides the output; bad values are usage errors", "[stages][write]") {
  const output_spec seq = make_output_spec("f/frame_%03d.ply");
  CHECK(seq.format == mesh_format::ply);
  REQUIRE(seq.pattern);
  output_spec s = seq;
  s.first = 2;
  s.last = 4;
  s.start_number = 10;
  CHECK(output_paths(s) == std::vector<std::string>{"f/frame_012.ply", "f/frame_013.ply", "f/frame_014.ply"});
  CHECK_FALSE(make_output_spec("anim.glb").pattern);
  CHECK_THROWS_AS(make_output_spec("frames.obj"), usage_error);
  CHECK_THROWS_AS(make_output_spec("f_%d.xyz"), usage_error);
  CHECK_THROWS_AS(make_output_spec("f_%d_%d.obj"), usage_error);
}

TEST_CASE("write_frames: a sequence through an output set, committed together", "[stages][write]") {
  stage_test::temp_dir d;
  const mesh m = square();
  matched_pose end{"end.obj", {}, {}};
  for (const auto& p : m.positions) end.positions.push_back(p + vec3d(2, 0, 0));
  plan_settings ps;
  ps.frames = 5;
  ps.key_frames = {0, 4};
  std::vector<std::string> warnings;
  const motion_plan plan(m, {whole_part(m, "m")}, {{"start.obj", m.positions, {}}, end}, ps, warnings);
  output_spec spec = make_output_spec(d / "f_%d.obj");
  spec.last = 4;
  spec.threads = 2;
  output_set outputs({});
  outputs.plan(output_paths(spec));
  const std::atomic<bool> interrupted{false};
  write_frames(plan, scene{m, {}, {}, {}}, "start.ply", spec, outputs, interrupted);  // not an OBJ: plain frames
  CHECK_FALSE(std::filesystem::exists(d / "f_2.obj"));  // not before commit
  outputs.commit();
  CHECK(slurp(d / "f_2.obj") == "# posetween frame\nv 1 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0.25\nf 1 2 3 4\n");
}

TEST_CASE("write_frames: an interrupt leaves nothing behind", "[stages][write]") {
  stage_test::temp_dir d;
  const mesh m = square();
  plan_settings ps;
  ps.frames = 3;
  ps.key_frames = {0, 2};
  std::vector<std::string> warnings;
  const motion_plan plan(m, {whole_part(m, "m")}, {{"a.obj", m.positions, {}}, {"b.obj", m.positions, {}}}, ps, warnings);
  output_spec spec = make_output_spec(d / "anim.glb");
  spec.last = 2;
  {
    output_set outputs({});
    outputs.plan(output_paths(spec));
    const std::atomic<bool> interrupted{true};
    CHECK_THROWS_AS(write_frames(plan, scene{m, {}, {}, {}}, "a.obj", spec, outputs, interrupted), run_error);
  }
  CHECK(std::filesystem::is_empty(d.path));
}
