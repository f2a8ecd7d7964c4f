// The whole job through the public API (posetween::scene::run) and the
// in-memory plan: the same frames, events, cancelling, errors by family.
#include <catch2/catch.hpp>

#include <atomic>
#include <fstream>
#include <iterator>
#include <filesystem>

#include <posetween/scene.hpp>

#include "stage_util.hpp"

using namespace posetween::scene;
using stage_test::temp_dir;

namespace {

/// An L-shaped 3D body (no symmetry), as OBJ text, moved by x.
std::string body_obj(const posetween::rigidd& x, std::vector<vec3d>* out = nullptr) {
  const std::vector<vec3d> p{{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 3, 0}, {0, 3, 0}, {0, 0, 0.5}, {2, 0, 0.7}};
  std::string s;
  char line[128];
  for (const auto& v : p) {
    const vec3d q = x.apply(v);
    if (out) out->push_back(q);
    std::snprintf(line, sizeof line, "v %.17g %.17g %.17g\n", q.x, q.y, q.z);
    s += line;
  }
  return s + "f 1 2 3 4\nf 1 4 5 6\nf 1 2 8 7\n";
}

const posetween::rigidd moved{posetween::quatd::from_axis_angle({0.2, 1, 0.3}, 2.0), {10, -3, 2}};

job two_poses(const temp_dir& d, const std::string& output, long frames) {
  job j;
  j.inputs = {d.file("a.obj", body_obj(posetween::rigidd::identity())), d.file("b.obj", body_obj(moved))};
  j.output = d / output;
  j.frames = frames;
  j.precision = 17;
  return j;
}

}  // namespace

TEST_CASE("run: files, report and events", "[job]") {
  temp_dir d;
  job j = two_poses(d, "f/f%02d.obj", 7);
  j.ease = parse_ease("in-out");
  std::vector<std::string> infos;
  long last_done = -1, last_total = -1;
  events e;
  e.info = [&](const std::string& m) { infos.push_back(m); };
  e.progress = [&](long done, long total) { last_done = done, last_total = total; };
  const report r = run(j, e);
  REQUIRE(r.done);
  CHECK(r.done->outputs.size() == 7);
  CHECK(r.done->ease == "in-out");
  CHECK(r.fit->rms < 1e-12);
  CHECK(last_done == 7);
  CHECK(last_total == 7);
  REQUIRE(infos.size() == 2);
  CHECK(infos.back().find("wrote 7 frames") == 0);
  for (long k = 0; k < 7; ++k) CHECK(std::filesystem::exists(d / ("f/f0" + std::to_string(k) + ".obj")));
  CHECK(r.to_json().find("\"frames\": 7") != std::string::npos);

  SECTION("the in-memory plan gives the job's frames, and any time between them") {
    std::vector<vec3d> a, b;
    body_obj(posetween::rigidd::identity(), &a);
    body_obj(moved, &b);
    motion_settings how;
    how.frames = 7;
    how.ease = j.ease;
    mesh m = read_scene(j.inputs[0]).geometry;
    const plan p(m, {}, {a, b}, how);
    std::vector<double> xyz(3 * p.vertex_count());
    for (long k = 0; k < 7; ++k) {
      p.positions(double(k), xyz.data());
      const scene_data frame = read_scene(r.done->outputs[std::size_t(k)]);
      for (std::size_t i = 0; i < a.size(); ++i) {
        CHECK(xyz[3 * i] == frame.geometry.positions[i].x);  // 17 digits: the same doubles
        CHECK(xyz[3 * i + 2] == frame.geometry.positions[i].z);
      }
    }
    p.positions(6, xyz.data());
    CHECK(xyz[3] == b[1].x);  // the last key is END's own vertices
    const posetween::rigidd mid = p.body_pose(0, 2.5);
    CHECK(mid.rotation.angle() > p.body_pose(0, 2).rotation.angle());
    CHECK(mid.rotation.angle() < p.body_pose(0, 3).rotation.angle());
  }
}

TEST_CASE("run: cancelled leaves nothing", "[job]") {
  temp_dir d;
  job j = two_poses(d, "c/f%02d.obj", 50);
  std::atomic<int> polls{0};
  events e;
  e.cancelled = [&] { return ++polls > 3; };
  CHECK_THROWS_AS(run(j, e), interrupted_error);
  CHECK(!std::filesystem::exists(d / "c"));
}

TEST_CASE("run: errors by family and exit status", "[job]") {
  temp_dir d;
  job j = two_poses(d, "e/f%d.obj", 1);
  try {
    run(j);
    FAIL("no error");
  } catch (const usage_error& e) {
    CHECK(e.exit_status() == 2);
    CHECK(std::string(e.what()).find("-n: need at least 2 frames") == 0);
  }
  j.frames = 3;
  j.inputs[1] = d.file("bent.obj", "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 3 0\nv 0 3 0\nv 0 0 0.5\nv 9 0 0.7\n"
                                   "f 1 2 3 4\nf 1 4 5 6\nf 1 2 8 7\n");
  report partial;
  try {
    run(j, {}, partial);
    FAIL("no error");
  } catch (const run_error& e) {
    CHECK(e.exit_status() == 1);
    CHECK(std::string(e.what()).find("not a rigid motion") != std::string::npos);
  }
  CHECK(partial.fit);  // the figures gathered before the failure
  CHECK(!partial.done);
  j.inputs[1] = d / "missing.obj";
  CHECK_THROWS_AS(run(j), io_error);
  CHECK(!std::filesystem::exists(d / "e"));
}

TEST_CASE("plan: bad meshes and settings are refused", "[job]") {
  mesh m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  motion_settings how;
  how.frames = 4;
  const std::vector<vec3d> a = m.positions;
  CHECK_THROWS_AS(plan(m, {}, {a}, how), usage_error);
  CHECK_THROWS_AS(plan(m, {}, {a, {{0, 0, 0}}}, how), io_error);
  std::vector<vec3d> nan = a;
  nan[2].y = std::nan("");
  CHECK_THROWS_AS(plan(m, {}, {a, nan}, how), io_error);
  std::vector<vec3d> bent = a;
  bent[3].z = 2;
  CHECK_THROWS_WITH(plan(m, {}, {a, bent}, how), Catch::Contains("pose 1: not a rigid motion of pose 0"));
  part p;
  p.name = "half";
  p.vertices = {0, 1};
  CHECK_THROWS_WITH(plan(m, {p}, {a, a}, how), Catch::Contains("vertex 2 is in no part"));
  how.frames = 1;
  CHECK_THROWS_AS(plan(m, {}, {a, a}, how), usage_error);
}

TEST_CASE("plan::from_scenes pairs parts as a job does", "[job]") {
  // two parts (a triangle and a tetrahedron), END lists them the other way round
  const auto scene_of = [](const posetween::rigidd& xa, const posetween::rigidd& xb, bool swapped) {
    const std::vector<vec3d> a{{0, 0, 0}, {1, 0, 0}, {0, 2, 0}}, b{{5, 0, 0}, {6, 0, 0}, {5, 1, 0}, {5, 0, 3}};
    scene_data s;
    std::vector<std::pair<std::string, std::vector<vec3d>>> parts{{"tri", {}}, {"tet", {}}};
    for (const auto& p : a) parts[0].second.push_back(xa.apply(p));
    for (const auto& p : b) parts[1].second.push_back(xb.apply(p));
    if (swapped) std::swap(parts[0], parts[1]);
    for (const auto& [name, points] : parts) {
      part pt;
      pt.name = name;
      for (const auto& p : points) {
        pt.vertices.push_back(std::uint32_t(s.geometry.positions.size()));
        s.geometry.positions.push_back(p);
      }
      s.parts.push_back(pt);
    }
    return s;
  };
  const posetween::rigidd id = posetween::rigidd::identity();
  const posetween::rigidd xa{posetween::quatd::from_axis_angle({0, 0, 1}, 0.5), {1, 2, 3}};
  const posetween::rigidd xb{posetween::quatd::from_axis_angle({1, 0, 0}, 1.0), {-4, 0, 0}};
  motion_settings how;
  how.frames = 5;
  matching_settings m;
  m.match_parts = part_matching::name;
  std::vector<std::string> notes;
  const plan p = plan::from_scenes({scene_of(id, id, false), scene_of(xa, xb, true)}, {"start", "end"}, how, m, &notes);
  CHECK(p.body_count() == 2);
  REQUIRE(p.part_count() == 2);
  CHECK(p.parts()[0].name == "tri");
  CHECK(p.body_pose(p.body_of(0), 4).rotation.angle() == Approx(0.5));
  CHECK(p.body_pose(p.body_of(1), 4).rotation.angle() == Approx(1.0));
  std::vector<double> xyz(3 * p.vertex_count());
  p.positions(4, xyz.data());
  const vec3d moved = xb.apply({5, 0, 3});
  CHECK(xyz[3 * 6] == moved.x);  // the tetrahedron's last vertex, in START's order, exactly END's
  REQUIRE(!notes.empty());
  CHECK(notes.back() == "2 parts, matched by name");
  m.match_parts = part_matching::order;  // by order the shapes differ: refused
  CHECK_THROWS_AS(plan::from_scenes({scene_of(id, id, false), scene_of(xa, xb, true)}, {"start", "end"}, how, m), io_error);
}

namespace {
std::string bytes_of(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// A GLB of `json` and no BIN chunk.
std::string glb_of(std::string json) {
  while (json.size() % 4) json += ' ';
  const auto u32 = [](std::size_t v) {
    std::string s(4, '\0');
    for (int i = 0; i < 4; ++i) s[std::size_t(i)] = char((v >> (8 * i)) & 0xFF);
    return s;
  };
  return "glTF" + u32(2) + u32(20 + json.size()) + u32(json.size()) + "JSON" + json;
}
}  // namespace

TEST_CASE("run: a page is the viewer around the animated GLB's bytes", "[job]") {
  temp_dir d;
  job j = two_poses(d, "anim.glb", 5);
  j.key_frames = {0, 4};
  run(j);
  j.output = d / "anim.html";
  const report r = run(j);
  REQUIRE(r.done);
  CHECK(r.done->outputs == std::vector<std::string>{d / "anim.html"});
  // Streamed as it is made, the page is the whole page made at once around
  // -o anim.glb's bytes (posetween/scene/viewer.hpp).
  const page_facts facts{"a.obj \xe2\x86\x92 b.obj", 5, 0, 4, 24, {0, 4}};
  const std::string page = bytes_of(d / "anim.html");
  CHECK(page == viewer_page(bytes_of(d / "anim.glb"), facts));
  CHECK(page.rfind("<!DOCTYPE html>", 0) == 0);
  CHECK(page.find("id=\"posetween-draco-wasm\"") == std::string::npos);
  // A frame pattern is refused before anything is read.
  j.output = d / "f%02d.html";
  CHECK_THROWS_AS(run(j), usage_error);
}

TEST_CASE("viewer: the Draco decoder only for a GLB that uses it", "[job]") {
  const std::string plain = glb_of(R"({"asset":{"version":"2.0"},"extensionsUsed":["KHR_materials_unlit"]})");
  const std::string draco = glb_of(R"({"asset":{"version":"2.0"},"extensionsUsed":["KHR_draco_mesh_compression"]})");
  CHECK_FALSE(glb_uses_draco(plain));
  CHECK(glb_uses_draco(draco));
  CHECK_FALSE(glb_uses_draco(draco.substr(0, draco.size() - 8)));  // the JSON cut short
  CHECK_FALSE(glb_uses_draco("not a glb at all, not even twenty bytes"));
  const page_facts facts{"t <b>&</b> {{META}}", 0, 0, 0, 0, {}};
  const std::string page = viewer_page(draco, facts);
  CHECK(page.find("id=\"posetween-draco-wasm\"") != std::string::npos);
  CHECK(page.find("<title>t &lt;b&gt;&amp;&lt;/b&gt; {{META}} - posetween</title>") != std::string::npos);
  CHECK(page.find(R"(id="posetween-meta">{"title":"t \u003cb>&\u003c/b> {{META}}"}</script>)") != std::string::npos);
  CHECK(viewer_page(plain, facts).find("id=\"posetween-draco-wasm\"") == std::string::npos);
}
