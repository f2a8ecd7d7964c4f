// The reading stage on its own: files in, scenes or refusals out.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstring>

#include <posetween/scene/read.hpp>
#include "stage_util.hpp"

using namespace posetween::scene;
using stage_test::temp_dir;

namespace {
std::string error_of(const std::string& path) {
  try {
    read_scene(path);
  } catch (const io_error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST_CASE("read_scene: OBJ in file order, in double, one part named after the file", "[stages][read]") {
  temp_dir d;
  const std::string p = d.file("box.obj", stage_test::cube_obj() + "v 0.1234567890123 0 0\n");
  const scene_data s = read_scene(p);
  REQUIRE(s.geometry.positions.size() == 9);
  CHECK(s.geometry.positions[8].x == 0.1234567890123);  // OpenMesh alone would round to float
  CHECK(s.geometry.face_sizes.size() == 6);
  CHECK(s.geometry.face_sizes[0] == 4);
  REQUIRE(s.parts.size() == 1);
  CHECK(s.parts[0].name == "box");
  CHECK(s.parts[0].vertices.size() == 9);
  CHECK(s.parts[0].faces.size() == 6);
}

TEST_CASE("read_scene: PLY and OFF headers are checked before OpenMesh reads", "[stages][read]") {
  temp_dir d;
  const std::string truncated = d.file("t.ply",
                                       "ply\nformat binary_little_endian 1.0\nelement vertex 1000\n"
                                       "property float x\nproperty float y\nproperty float z\nend_header\n");
  CHECK_THAT(error_of(truncated), Catch::Contains("t.ply: truncated or corrupt: the header declares 1000 vertices"));
  const std::string absurd = d.file("a.ply", "ply\nformat ascii 1.0\nelement vertex 99999999999999999\n"
                                             "property float x\nend_header\n");
  CHECK_THAT(error_of(absurd), Catch::Contains("an absurd count"));
  const std::string bad_count = d.file("c.ply", "ply\nformat ascii 1.0\nelement vertex x12\nend_header\n");
  CHECK_THAT(error_of(bad_count), Catch::Contains("bad PLY element count 'x12'"));
  const std::string off = d.file("o.off", "OFF\n100 1 0\n0 0 0\n");
  CHECK_THAT(error_of(off), Catch::Contains("o.off: truncated or corrupt"));
  const std::string stl = d.file("s.stl", std::string(80, ' ') + std::string("\x05\0\0\0", 4) + std::string(50, '\0'));
  CHECK_THAT(error_of(stl), Catch::Contains("truncated or corrupt binary STL: the header declares 5 triangles"));
}

TEST_CASE("read_scene: refusals name the file and the reason", "[stages][read]") {
  temp_dir d;
  CHECK(error_of(d / "missing.obj") == d / "missing.obj" + ": no such file");
  CHECK_THAT(error_of(d.path.string()), Catch::Contains("is a directory"));
  CHECK_THAT(error_of(d.file("e.obj", "")), Catch::Contains("e.obj: empty file"));
  CHECK_THAT(error_of(d.file("x.xyz", "1 2 3")), Catch::Contains("unsupported format '.xyz'"));
  CHECK_THAT(error_of(d.file("g.obj", "garbage\n")), Catch::Contains("g.obj: no vertices"));
  CHECK_THAT(error_of(d.file("n.obj", "v 0 0 nan\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")),
             Catch::Contains("vertex 0 has a non-finite or unreadable coordinate"));
  CHECK_THAT(error_of(d.file("bad.gltf", "{\"asset\": {\"version\": \"2.0\"}, \"scenes\": [{\"nodes\": [3]}]}")),
             Catch::Contains("bad.gltf: a scene refers to a missing node"));
  CHECK_THAT(error_of(d.file("nojson.gltf", "{{{")), Catch::Contains("not a valid glTF file"));
}

namespace {
std::string base64(const std::string& bytes) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string b64;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    unsigned v = unsigned(static_cast<unsigned char>(bytes[i])) << 16;
    if (i + 1 < bytes.size()) v |= unsigned(static_cast<unsigned char>(bytes[i + 1])) << 8;
    if (i + 2 < bytes.size()) v |= unsigned(static_cast<unsigned char>(bytes[i + 2]));
    b64 += t[(v >> 18) & 63];
    b64 += t[(v >> 12) & 63];
    b64 += i + 1 < bytes.size() ? t[(v >> 6) & 63] : '=';
    b64 += i + 2 < bytes.size() ? t[v & 63] : '=';
  }
  return b64;
}
}  // namespace

TEST_CASE("read_scene: glTF mesh nodes are parts, world transforms applied", "[stages][read]") {
  temp_dir d;
  // One triangle (3 float positions = 36 bytes), used by two nodes: the
  // second translated by (10, 0, 0), as a child of a node named "arm".
  const float tri[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  std::string bytes(reinterpret_cast<const char*>(tri), sizeof tri);
  const std::string b64 = base64(bytes);
  const std::string doc =
      R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],)"
      R"("nodes":[{"name":"base","mesh":0,"children":[1]},{"name":"arm","translation":[10,0,0],"mesh":0}],)"
      R"("meshes":[{"name":"tri","primitives":[{"attributes":{"POSITION":0}}]}],)"
      R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}],)"
      R"("bufferViews":[{"buffer":0,"byteLength":36}],)"
      R"("buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,)" + b64 + R"("}]})";
  const scene_data s = read_scene(d.file("two.gltf", doc));
  REQUIRE(s.parts.size() == 2);
  CHECK(s.parts[0].name == "base");
  CHECK(s.parts[1].name == "arm");
  CHECK(s.parts[1].vertices == std::vector<std::uint32_t>{3, 4, 5});
  CHECK(s.parts[1].faces == std::vector<std::uint32_t>{1});
  CHECK(s.parts[1].node == 1);
  REQUIRE(s.nodes.size() == 2);
  CHECK(s.nodes[1].parent == 0);
  CHECK(s.nodes[1].world[3][0] == 10.0);
  CHECK(s.geometry.positions[4].x == 11.0);
  CHECK(s.geometry.face_indices == std::vector<std::uint32_t>{0, 1, 2, 3, 4, 5});
}

TEST_CASE("read_scene: OBJ 'o' blocks (else 'g' groups) are parts", "[stages][read]") {
  temp_dir d;
  const std::string two = "o left\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl red\nf 1 2 3\n"
                          "o right\nv 5 0 0\nv 6 0 0\nv 5 1 0\nv 5 0 1\ng sub\nf 4 5 6\nf 4 6 7\n";
  const scene_data s = read_scene(d.file("two.obj", two));
  REQUIRE(s.parts.size() == 2);
  CHECK(s.parts[0].name == "left");
  CHECK(s.parts[1].name == "right");
  CHECK(s.parts[1].vertices == std::vector<std::uint32_t>{3, 4, 5, 6});
  CHECK(s.parts[1].faces == std::vector<std::uint32_t>{1, 2});
  // Groups when there are no objects.
  const scene_data g = read_scene(d.file("g.obj", "g a\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\ng b\nv 3 0 0\nv 4 0 0\nv 3 1 0\nf 4 5 6\n"));
  REQUIRE(g.parts.size() == 2);
  CHECK(g.parts[1].name == "b");
  // A face across blocks: one part, with a warning.
  const scene_data x = read_scene(d.file("x.obj", "o a\nv 0 0 0\nv 1 0 0\no b\nv 0 1 0\nf 1 2 3\n"));
  CHECK(x.parts.size() == 1);
  CHECK(x.warnings.size() == 1);
}

namespace {
template <class V> void put(std::string& s, V v, bool big) {
  char b[sizeof(V)];
  std::memcpy(b, &v, sizeof(V));
  if (big) std::reverse(b, b + sizeof(V));
  s.append(b, sizeof(V));
}

/// A triangle and a quad as binary PLY, with an extra vertex property, a
/// 'uint' list count, and an element the reader must skip.
std::string binary_ply(bool big) {
  std::string s = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                  " 1.0\ncomment test\nelement vertex 5\nproperty double x\nproperty float y\nproperty float z\n"
                  "property uchar red\nproperty float nx\nproperty float ny\nproperty float nz\n"
                  "element face 2\nproperty list uint int vertex_indices\nproperty uchar flags\n"
                  "element edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n";
  for (int i = 0; i < 5; ++i) {
    put(s, 0.1 * i, big);
    put(s, float(i * i), big);
    put(s, float(-i), big);
    put(s, std::uint8_t(200), big);
    put(s, 0.0f, big);
    put(s, 0.0f, big);
    put(s, 1.0f, big);
  }
  put(s, std::uint32_t(3), big);
  for (int v : {0, 1, 2}) put(s, std::int32_t(v), big);
  put(s, std::uint8_t(7), big);
  put(s, std::uint32_t(4), big);
  for (int v : {1, 2, 3, 4}) put(s, std::int32_t(v), big);
  put(s, std::uint8_t(7), big);
  put(s, std::int32_t(0), big);
  put(s, std::int32_t(1), big);
  return s;
}
}  // namespace

TEST_CASE("read_scene: PLY read by the project's own reader, ASCII and binary", "[stages][read]") {
  temp_dir d;
  for (bool big : {false, true}) {
    const scene_data s = read_scene(d.file(big ? "be.ply" : "le.ply", binary_ply(big)));
    REQUIRE(s.geometry.positions.size() == 5);
    CHECK(s.geometry.positions[3] == vec3d(0.1 * 3, 9, -3));  // the double x kept whole
    CHECK(s.geometry.normals.size() == 5);
    CHECK(s.geometry.face_sizes == std::vector<std::uint32_t>{3, 4});
    CHECK(s.geometry.face_indices == std::vector<std::uint32_t>{0, 1, 2, 1, 2, 3, 4});
  }
  // ASCII: a float property reads as the float it names.
  const scene_data a = read_scene(d.file("a.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                             "property float z\nproperty float u\nproperty float v\nelement face 1\n"
                                             "property list uchar int vertex_indices\nend_header\n"
                                             "0.1 0 0 0 0\n1 0 0 1 0\n0 1 0 0 1\n3 0 1 2\n"));
  CHECK(a.geometry.positions[0].x == double(0.1f));
  CHECK(a.geometry.texcoords[2] == glm::dvec2(0, 1));
}

TEST_CASE("read_scene: malformed PLY bodies are refused with the reason", "[stages][read]") {
  temp_dir d;
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                           "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  CHECK_THAT(error_of(d.file("short.ply", head + "0 0 0\n1 0 0\n0 1 0\n3 0 1\n" + std::string(20, ' '))),
             Catch::Contains("short.ply: truncated or corrupt"));
  CHECK_THAT(error_of(d.file("word.ply", head + "0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n")), Catch::Contains("'x' is not a number"));
  CHECK_THAT(error_of(d.file("past.ply", head + "0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n")), Catch::Contains("past the last vertex"));
  CHECK_THAT(error_of(d.file("nan.ply", head + "0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n")), Catch::Contains("non-finite"));
  // Integer properties read as integers of their type; indices of a float
  // list must be whole and are never converted to an integer type unchecked
  // (the fuzzer's 4.44444e+28, fuzz/regressions/read_ply).
  CHECK_THAT(error_of(d.file("big.ply", head + "0 0 0\n1 0 0\n0 1 0\n3 0 1 4.4e28\n")),
             Catch::Contains("'4.4e28' is not an integer from -2147483648 to 2147483647"));
  CHECK_THAT(error_of(d.file("corners.ply", head + "0 0 0\n1 0 0\n0 1 0\n256 0 1 2\n")),
             Catch::Contains("'256' is not an integer from 0 to 255"));
  CHECK_THAT(error_of(d.file("neg.ply", head + "0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n")), Catch::Contains("vertex -1, a negative index"));
  const std::string float_list = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                 "property float z\nelement face 1\nproperty list float float vertex_indices\nend_header\n"
                                 "0 0 0\n1 0 0\n0 1 0\n";
  CHECK_THAT(error_of(d.file("fbig.ply", float_list + "3 0 1 4.44444e28\n")),
             Catch::Contains("face 0 refers to vertex 4.44444e+28, past the last vertex (3 vertices)"));
  CHECK_THAT(error_of(d.file("fhalf.ply", float_list + "3 0 1 1.5\n")), Catch::Contains("vertex 1.5, which is not a whole number"));
  CHECK_THAT(error_of(d.file("fnan.ply", float_list + "3 0 1 nan\n")), Catch::Contains("vertex nan, which is not a whole number"));
  CHECK_THAT(error_of(d.file("fcount.ply", float_list + "2.5 0 1 2\n")), Catch::Contains("impossible corner count (2.5)"));
  const scene_data whole = read_scene(d.file("fok.ply", float_list + "3 0 1 2\n"));
  CHECK(whole.geometry.face_indices == std::vector<std::uint32_t>{0, 1, 2});
  CHECK_THAT(error_of(d.file("type.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty quaternion x\nend_header\n0\n")),
             Catch::Contains("unknown PLY property type 'quaternion'"));
  CHECK_THAT(error_of(d.file("order.ply", "ply\nproperty float x\nformat ascii 1.0\nelement vertex 1\nend_header\n0\n")),
             Catch::Contains("a PLY property before any element"));
  CHECK_THAT(error_of(d.file("noxyz.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float q\nend_header\n0\n")),
             Catch::Contains("no x, y and z"));
}

TEST_CASE("read_scene: glTF strips and fans become triangles, points and lines vertices", "[stages][read]") {
  temp_dir d;
  const float quad[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
  const std::string b64 = base64(std::string(reinterpret_cast<const char*>(quad), sizeof quad));
  std::string prims;
  for (const int mode : {5, 6, 0, 3, 1, 2}) prims += std::string(prims.empty() ? "" : ",") + R"({"attributes":{"POSITION":0},"mode":)" + std::to_string(mode) + "}";
  const std::string doc =
      R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"name":"q","mesh":0}],)"
      R"("meshes":[{"primitives":[)" + prims + R"(]}],)"
      R"("accessors":[{"bufferView":0,"componentType":5126,"count":4,"type":"VEC3","min":[0,0,0],"max":[1,1,0]}],)"
      R"("bufferViews":[{"buffer":0,"byteLength":48}],)"
      R"("buffers":[{"byteLength":48,"uri":"data:application/octet-stream;base64,)" + b64 + R"("}]})";
  const scene_data s = read_scene(d.file("modes.gltf", doc));
  CHECK(s.geometry.positions.size() == 24);  // six primitives of four vertices
  // the strip: (0 1 2) and (2 1 3) (every other triangle turned); the fan: (4 5 6), (4 6 7)
  CHECK(s.geometry.face_indices == std::vector<std::uint32_t>{0, 1, 2, 2, 1, 3, 4, 5, 6, 4, 6, 7});
  // points 8 to 11; a strip 12 to 15; two lines (16 17) (18 19); a loop 20 to 23 and back to 20
  CHECK(s.geometry.point_indices == std::vector<std::uint32_t>{8, 9, 10, 11});
  CHECK(s.geometry.line_sizes == std::vector<std::uint32_t>{4, 2, 2, 5});
  CHECK(s.geometry.line_indices == std::vector<std::uint32_t>{12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 20});
  CHECK(s.warnings.empty());
}

TEST_CASE("read_scene: old exporters' PLY header lines and OBJ numbers with '+'", "[stages][read]") {
  temp_dir d;
  const scene_data ply = read_scene(d.file("old.ply", "ply\nformat ascii 1.0\nCreated by Blender3D 247 - www.blender.org\n"
                                                      "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                                                      "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
                                                      "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"));
  REQUIRE(ply.warnings.size() == 1);
  CHECK_THAT(ply.warnings[0], Catch::Contains("skipped a PLY header line of no known kind: 'Created by Blender3D 247"));
  CHECK(ply.geometry.face_sizes.size() == 1);
  const scene_data obj = read_scene(d.file("plus.obj", "v +1 +2. +3.0\nv .5 -2.e1 3.1e+2\nv 0 1 0\nf 1 2 3\n"));
  CHECK(obj.geometry.positions[0] == vec3d(1, 2, 3));
  CHECK(obj.geometry.positions[1] == vec3d(0.5, -20, 310));
  CHECK_THAT(error_of(d.file("pm.obj", "v +-1 0 0\nv 1 0 0\nv 0 1 0\n")), Catch::Contains("vertex 0"));
}

TEST_CASE("read_scene: OFF comments anywhere, the keyword's prefixes", "[stages][read]") {
  temp_dir d;
  const scene_data s = read_scene(d.file("cgal.off", "# Output of a CGAL tool\n#CBP\n\nOFF\n4 2 0\n\n# 4 vertices\n"
                                                    "0 0 0\n1 0 0 # a comment after a vertex\n0 1 0\n0 0 1\n\n"
                                                    "# 2 facets\n3 0 1 2\n3 0 1 3\n"));
  CHECK(s.geometry.positions.size() == 4);
  CHECK(s.geometry.positions[1] == vec3d(1, 0, 0));
  CHECK(s.geometry.face_indices == std::vector<std::uint32_t>{0, 1, 2, 0, 1, 3});
  CHECK_THAT(error_of(d.file("four.off", "4OFF\n3 1 0\n0 0 0 1\n1 0 0 1\n0 1 0 1\n3 0 1 2\n")),
             Catch::Contains("'4OFF': OFF with four- or n-dimensional vertices is not supported"));
  CHECK_THAT(error_of(d.file("bin.off", "OFF BINARY\n")), Catch::Contains("binary OFF is not supported"));
}

TEST_CASE("read_scene: OFF face colours, as floats or integers, do not cost the later faces", "[stages][read]") {
  // CGAL's quint_tris.off and mesh_with_colors.off write "3 0 1 10 .7 0 0";
  // OpenMesh read such a colour as the next face's numbers (1 face of 4).
  temp_dir d;
  const char* faces = "3 0 1 2 .7 0 0\n4 0 1 3 2   0.9 0 0 1 # red\n3 1 3 2 255 0 0\n3 0 2 3\n";
  for (const char* header : {"OFF\n4 4 0\n", "COFF 4 4 0\n"}) {
    const std::string colour = std::string(header).rfind("COFF", 0) == 0 ? " 0.5 0.5 0.5 1" : "";
    const std::string vertices = "0 0 0" + colour + "\n1 0 0" + colour + "\n0 1 0" + colour + "\n1 1 0.5" + colour + "\n";
    const scene_data s = read_scene(d.file("colours.off", std::string(header) + vertices + faces));
    CHECK(s.geometry.face_sizes == std::vector<std::uint32_t>{3, 4, 3, 3});
    CHECK(s.geometry.face_indices == std::vector<std::uint32_t>{0, 1, 2, 0, 1, 3, 2, 1, 3, 2, 0, 2, 3});
    CHECK(s.geometry.positions[3] == vec3d(1, 1, 0.5));
  }
  // a face line that is short of its indices is still refused
  CHECK_THAT(error_of(d.file("short.off", "OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2 .7 0 0\n3 0 1\n")),
             Catch::Contains("short.off: line 7: a face of 3 corners lists 2 vertex indices"));
}

TEST_CASE("read_scene: OBJ in UTF-16 (either byte order) or with a UTF-8 mark", "[stages][read]") {
  // assimp's box_UTF16BE.obj; "o W\u00fcrfel" comes out as UTF-8, and a
  // character past U+FFFF (a surrogate pair) too.
  temp_dir d;
  const std::u16string text = u"o W\u00fcrfel \U0001F4E6\nv 1 2 3\nv +4 5 6\nv 7 8 9.5\nf 1 2 3\n";
  for (const bool big : {true, false}) {
    std::string bytes = big ? "\xFE\xFF" : "\xFF\xFE";
    for (const char16_t c : text) {
      const char hi = char(c >> 8), lo = char(c & 0xFF);
      bytes += big ? std::string{hi, lo} : std::string{lo, hi};
    }
    const scene_data s = read_scene(d.file(big ? "be.obj" : "le.obj", bytes));
    REQUIRE(s.geometry.positions.size() == 3);
    CHECK(s.geometry.positions[1] == vec3d(4, 5, 6));
    CHECK(s.geometry.positions[2] == vec3d(7, 8, 9.5));
    CHECK(s.geometry.face_indices == std::vector<std::uint32_t>{0, 1, 2});
    REQUIRE(s.parts.size() == 1);
    CHECK(s.parts[0].name == "W\xC3\xBCrfel \xF0\x9F\x93\xA6");
    CHECK_THAT(error_of(d.file("odd.obj", bytes + "x")), Catch::Contains("odd.obj: UTF-16 text"));
  }
  // a UTF-8 mark before the first vertex no longer hides it
  const scene_data u8 = read_scene(d.file("bom.obj", "\xEF\xBB\xBFv 1 2 3\nv 4 5 6\nv 7 8 9\nf 1 2 3\n"));
  CHECK(u8.geometry.positions.size() == 3);
  CHECK(u8.geometry.positions[0] == vec3d(1, 2, 3));
}

TEST_CASE("read_scene: glTF 1.0 is refused by name", "[stages][read]") {
  temp_dir d;
  CHECK_THAT(error_of(d.file("v1.gltf", R"({"asset":{"version":"1.0"},"scene":"s","scenes":{"s":{"nodes":[]}}})")),
             Catch::Contains("v1.gltf: a glTF 1.0 document: only glTF 2.0 is read"));
  CHECK_THAT(error_of(d.file("v1b.gltf", R"({"meshes":{"m":{}},"nodes":{}})")),
             Catch::Contains("a glTF 1.0 document"));
}
