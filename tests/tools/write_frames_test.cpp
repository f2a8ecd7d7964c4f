// The writing stage on its own: a plan in, files out (read back by hand).
#include <catch2/catch.hpp>

#include <atomic>
#include <fstream>
#include <sstream>

#include "write/encode_mesh.hpp"
#include "write/gltf_file.hpp"
#include "stage_util.hpp"
#include "write/write_frames.hpp"

using namespace posetween::scene;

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
  write_frames(plan, scene_data{m, {}, {}, {}}, "start.ply", spec, outputs, interrupted);  // not an OBJ: plain frames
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
    CHECK_THROWS_AS(write_frames(plan, scene_data{m, {}, {}, {}}, "a.obj", spec, outputs, interrupted), run_error);
  }
  CHECK(std::filesystem::is_empty(d.path));
}

TEST_CASE("gltf_file: the GLB container, byte by byte, and its 4 GiB limit", "[stages][write]") {
  around_buffer out = glb_around("a.glb", "{\"a\":1}", 5);  // 7 bytes of JSON: one space of padding
  const auto u32 = [&](std::size_t at) {
    std::uint32_t v = 0;
    for (int b = 0; b < 4; ++b) v |= std::uint32_t(static_cast<unsigned char>(out.before[at + std::size_t(b)])) << (8 * b);
    return v;
  };
  REQUIRE(out.before.size() == 12 + 8 + 8 + 8);
  CHECK(out.before.substr(0, 4) == "glTF");
  CHECK(u32(4) == 2);
  CHECK(u32(8) == 12 + 8 + 8 + 8 + 5 + 3);  // the whole file, BIN padded to 8
  CHECK(u32(12) == 8);
  CHECK(out.before.substr(16, 4) == "JSON");
  CHECK(out.before.substr(20, 8) == "{\"a\":1} ");
  CHECK(u32(28) == 8);
  CHECK(out.before.substr(32, 4) == std::string("BIN\0", 4));
  CHECK(out.after == std::string(3, '\0'));
  out = glb_around("b.glb", "{}  ", 0);  // no data: no BIN chunk
  CHECK(out.before.size() == 24);
  CHECK(u32(8) == 24);
  CHECK(out.after.empty());
  // 4 GiB, GLB's limit, counted before anything is written.
  CHECK_THROWS_WITH(glb_around("big.glb", "{}  ", std::size_t(0xFFFFFFFFu) - 31),
                    Catch::Contains("big.glb: the GLB would take 4294967296 bytes, past the format's 4 GiB limit"));
  CHECK_NOTHROW(glb_around("fits.glb", "{}  ", std::size_t(0xFFFFFFFFu) - 35));
}

TEST_CASE("gltf_file: base64 written in pieces is RFC 4648's of the whole", "[stages][write]") {
  // RFC 4648, section 10.
  CHECK(base64("") == "");
  CHECK(base64("f") == "Zg==");
  CHECK(base64("fo") == "Zm8=");
  CHECK(base64("foo") == "Zm9v");
  CHECK(base64("foob") == "Zm9vYg==");
  CHECK(base64("fooba") == "Zm9vYmE=");
  CHECK(base64("foobar") == "Zm9vYmFy");
  CHECK_THROWS_WITH(data_uri_around("a.gltf", "{\"buffers\":[{}]}"), Catch::Contains("a.gltf: the glTF document has no data URI"));
  const around_buffer a = data_uri_around("a.gltf", "{\"uri\":\"data:application/octet-stream;base64,\"}\n");
  CHECK(a.before == "{\"uri\":\"data:application/octet-stream;base64,");
  CHECK(a.after == "\"}\n");
  // Pieces of 1, 2, 4, 5 ... bytes, and one past the 3 MiB the stream
  // encodes at a time, and not a multiple of 3: the text is the whole's.
  std::string bytes(7 * 1024 * 1024 + 2, '\0');
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = char((i * 2654435761u) >> 13);
  std::string text;
  std::size_t calls = 0, largest = 0;
  const byte_sink put = [&](std::string_view piece) {
    text += piece;
    ++calls;
    largest = std::max(largest, piece.size());
  };
  base64_stream b64(put);
  std::size_t at = 0;
  for (std::size_t n = 1; at < 40; at += n, ++n) b64.write(std::string_view(bytes).substr(at, n));
  b64.write(std::string_view(bytes).substr(at, 5 << 20));
  b64.write(std::string_view(bytes).substr(at + (5 << 20)));
  b64.finish();
  CHECK(text == base64(bytes));
  CHECK(calls >= 2);  // handed on in pieces of at most 8 MiB, never whole
  CHECK(largest < std::size_t(8) << 20);
}
