// The writing stage on its own: a plan in, files out (read back by hand).
#include <catch2/catch.hpp>

#include <atomic>
#include <fstream>
#include <sstream>

#include "encode_mesh.hpp"
#include "gltf_file.hpp"
#include "output_files.hpp"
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

TEST_CASE("gltf_file: the GLB container, byte by byte, and its 4 GiB limit", "[stages][write]") {
  gltf_bytes out;
  out.bin = {1, 2, 3, 4, 5};
  frame_glb("a.glb", "{\"a\":1}", out.bin.size(), out);  // 7 bytes of JSON: one space of padding
  const auto u32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (int b = 0; b < 4; ++b) v |= std::uint32_t(static_cast<unsigned char>(out.head[at + std::size_t(b)])) << (8 * b);
    return v;
  };
  REQUIRE(out.head.size() == 12 + 8 + 8 + 8);
  CHECK(out.head.substr(0, 4) == "glTF");
  CHECK(u32(4) == 2);
  CHECK(u32(8) == 12 + 8 + 8 + 8 + 5 + 3);  // the whole file, BIN padded to 8
  CHECK(u32(12) == 8);
  CHECK(out.head.substr(16, 4) == "JSON");
  CHECK(out.head.substr(20, 8) == "{\"a\":1} ");
  CHECK(u32(28) == 8);
  CHECK(out.head.substr(32, 4) == std::string("BIN\0", 4));
  CHECK(out.tail == std::string(3, '\0'));
  CHECK_FALSE(out.bin_base64);
  frame_glb("b.glb", "{}  ", 0, out);  // no data: no BIN chunk
  CHECK(out.head.size() == 24);
  CHECK(u32(8) == 24);
  CHECK(out.tail.empty());
  // 4 GiB, GLB's limit, counted before anything is written.
  CHECK_THROWS_WITH(frame_glb("big.glb", "{}  ", std::size_t(0xFFFFFFFFu) - 31, out),
                    Catch::Contains("big.glb: the GLB would take 4294967296 bytes, past the format's 4 GiB limit"));
  CHECK_NOTHROW(frame_glb("fits.glb", "{}  ", std::size_t(0xFFFFFFFFu) - 35, out));
}

TEST_CASE("gltf_file: a data URI's base64 written in pieces is RFC 4648's", "[stages][write]") {
  // RFC 4648, section 10.
  CHECK(base64("") == "");
  CHECK(base64("f") == "Zg==");
  CHECK(base64("fo") == "Zm8=");
  CHECK(base64("foo") == "Zm9v");
  CHECK(base64("foob") == "Zm9vYg==");
  CHECK(base64("fooba") == "Zm9vYmE=");
  CHECK(base64("foobar") == "Zm9vYmFy");
  gltf_bytes out;
  CHECK_THROWS_WITH(frame_gltf_data_uri("a.gltf", "{\"buffers\":[{}]}", out), Catch::Contains("a.gltf: the glTF document has no data URI"));
  frame_gltf_data_uri("a.gltf", "{\"uri\":\"data:application/octet-stream;base64,\"}\n", out);
  CHECK(out.head == "{\"uri\":\"data:application/octet-stream;base64,");
  CHECK(out.tail == "\"}\n");
  // Past the 3 MiB a piece is encoded in, and not a multiple of 3: the
  // file holds the base64 of the whole.
  stage_test::temp_dir d;
  std::string bytes(7 * 1024 * 1024 + 2, '\0');
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = char((i * 2654435761u) >> 13);
  out.bin.assign(bytes.begin(), bytes.end());
  output_set outputs({});
  outputs.plan({d / "x.gltf"});
  write_gltf(outputs, 0, out);
  outputs.commit();
  CHECK(slurp(d / "x.gltf") == out.head + base64(bytes) + out.tail);
}
