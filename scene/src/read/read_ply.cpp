// PLY, ASCII and binary (either byte order), read by the project itself:
// the header is parsed and checked against the file's size first
// (header_checks.cpp), then the body in one pass. OpenMesh's PLY reader
// keeps its state in a shared singleton (no two files at once), parses
// ASCII slowly, and trusts malformed headers; this one reads the vertex
// positions, normals and UVs and the face lists and skips everything else.

#include <algorithm>
#include <array>
#include <filesystem>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include "common/files.hpp"
#include "read/header_checks.hpp"
#include "read/readers.hpp"

namespace posetween::scene::readers {
namespace {

enum class ply_type { i8, u8, i16, u16, i32, u32, f32, f64 };

bool type_of(const std::string& name, ply_type& t) {
  static const std::array<std::pair<const char*, ply_type>, 16> names{{
      {"char", ply_type::i8}, {"int8", ply_type::i8}, {"uchar", ply_type::u8}, {"uint8", ply_type::u8},
      {"short", ply_type::i16}, {"int16", ply_type::i16}, {"ushort", ply_type::u16}, {"uint16", ply_type::u16},
      {"int", ply_type::i32}, {"int32", ply_type::i32}, {"uint", ply_type::u32}, {"uint32", ply_type::u32},
      {"float", ply_type::f32}, {"float32", ply_type::f32}, {"double", ply_type::f64}, {"float64", ply_type::f64}}};
  for (const auto& [n, v] : names)
    if (name == n) {
      t = v;
      return true;
    }
  return false;
}

std::size_t size_of(ply_type t) {
  switch (t) {
    case ply_type::i8: case ply_type::u8: return 1;
    case ply_type::i16: case ply_type::u16: return 2;
    case ply_type::i32: case ply_type::u32: case ply_type::f32: return 4;
    case ply_type::f64: return 8;
  }
  return 1;
}

struct property {
  std::string name;
  ply_type type = ply_type::f32;
  bool list = false;
  ply_type count_type = ply_type::u8;
};

struct element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<property> properties;
};

struct header {
  enum { ascii, little, big } format = ascii;
  std::vector<element> elements;
  std::size_t body = 0;  // offset of the first byte after end_header's line
  std::vector<std::string> skipped;  // header lines of no known kind (old exporters' notes)
};

/// The rest of a 'property' line: TYPE NAME or list COUNT_TYPE TYPE NAME.
property parse_property(const std::string& path, std::istringstream& w) {
  property p;
  std::string type;
  w >> type;
  if (type == "list") {
    std::string ct, it;
    w >> ct >> it;
    p.list = true;
    if (!type_of(ct, p.count_type) || !type_of(it, p.type)) fail(path, "unknown PLY list type '" + ct + " " + it + "'");
  } else if (!type_of(type, p.type)) {
    fail(path, "unknown PLY property type '" + type + "'");
  }
  w >> p.name;
  return p;
}

header parse_header(const std::string& path, const std::string& bytes) {
  header h;
  const std::size_t end = bytes.find("end_header");
  if (bytes.compare(0, 3, "ply") != 0 || end == std::string::npos) fail(path, "not a PLY file (no 'ply' magic or no 'end_header')");
  const std::size_t eol = bytes.find('\n', end);
  if (eol == std::string::npos) fail(path, "truncated or corrupt: nothing after 'end_header'");
  h.body = eol + 1;
  std::istringstream lines(bytes.substr(0, end));
  std::string line;
  std::getline(lines, line);  // "ply"
  bool has_format = false;
  while (std::getline(lines, line)) {
    std::istringstream w(line);
    std::string key;
    w >> key;
    if (key.empty() || key == "comment" || key == "obj_info") continue;
    if (key == "format") {
      std::string f;
      w >> f;
      if (f == "ascii") h.format = header::ascii;
      else if (f == "binary_little_endian") h.format = header::little;
      else if (f == "binary_big_endian") h.format = header::big;
      else fail(path, "unknown PLY format '" + f + "'");
      has_format = true;
    } else if (key == "element") {
      element e;
      std::string count;
      w >> e.name >> count;
      if (std::from_chars(count.data(), count.data() + count.size(), e.count).ec != std::errc())
        fail(path, "bad PLY element count '" + count + "'");
      h.elements.push_back(e);
    } else if (key == "property") {
      if (h.elements.empty()) fail(path, "a PLY property before any element");
      h.elements.back().properties.push_back(parse_property(path, w));
    } else {
      // Blender 2.47 wrote "Created by Blender3D 247 - www.blender.org, ..."
      // without 'comment': a line of no known kind is a note, as assimp and
      // trimesh read it; the body must still match the header.
      h.skipped.push_back(line.size() > 60 ? line.substr(0, 57) + "..." : line);
    }
  }
  if (!has_format) fail(path, "a PLY header without a 'format' line");
  return h;
}

/// Reads values of the body, ASCII or binary.
class body_reader {
 public:
  body_reader(const std::string& bytes, const header& h)
      : p_(bytes.data() + h.body), end_(bytes.data() + bytes.size()), format_(h.format) {}

  double value(ply_type t) {
    if (format_ == header::ascii) return text(t);
    const std::size_t n = size_of(t);
    if (std::size_t(end_ - p_) < n) throw truncated{};
    unsigned char b[8];
    std::memcpy(b, p_, n);
    p_ += n;
    if (format_ == header::big) std::reverse(b, b + n);
    switch (t) {
      case ply_type::i8: { std::int8_t v; std::memcpy(&v, b, 1); return v; }
      case ply_type::u8: return b[0];
      case ply_type::i16: { std::int16_t v; std::memcpy(&v, b, 2); return v; }
      case ply_type::u16: { std::uint16_t v; std::memcpy(&v, b, 2); return v; }
      case ply_type::i32: { std::int32_t v; std::memcpy(&v, b, 4); return v; }
      case ply_type::u32: { std::uint32_t v; std::memcpy(&v, b, 4); return v; }
      case ply_type::f32: { float v; std::memcpy(&v, b, 4); return double(v); }
      case ply_type::f64: { double v; std::memcpy(&v, b, 8); return v; }
    }
    return 0;
  }
  struct truncated {};
  struct bad_number {
    std::string token;
    std::string expected;  // "a number", "an integer from 0 to 255", ...
  };

 private:
  /// A number as its declared type reads it: a float property is rounded
  /// to float, as the file's writer meant, and an integer property must be
  /// an integer within its type's range (as it is in a binary file), so
  /// '4.4e28' is no vertex index and no corner count.
  double text(ply_type t) {
    while (p_ < end_ && (*p_ == ' ' || *p_ == '\t' || *p_ == '\n' || *p_ == '\r')) ++p_;
    if (p_ == end_) throw truncated{};
    const char* start = p_;
    while (p_ < end_ && !(*p_ == ' ' || *p_ == '\t' || *p_ == '\n' || *p_ == '\r')) ++p_;
    if (t == ply_type::f32) {
      float f = 0;
      if (std::from_chars(start, p_, f).ptr != p_) throw bad_number{std::string(start, p_), "a number"};
      return f;
    }
    if (t == ply_type::f64) {
      double v = 0;
      if (std::from_chars(start, p_, v).ptr != p_) throw bad_number{std::string(start, p_), "a number"};
      return v;
    }
    const auto [lo, hi] = range_of(t);
    std::int64_t i = 0;
    const auto r = std::from_chars(start, p_, i);
    if (r.ptr != p_ || r.ec != std::errc() || i < lo || i > hi)
      throw bad_number{std::string(start, p_), "an integer from " + std::to_string(lo) + " to " + std::to_string(hi)};
    return double(i);
  }

  static std::pair<std::int64_t, std::int64_t> range_of(ply_type t) {
    switch (t) {
      case ply_type::i8: return {INT8_MIN, INT8_MAX};
      case ply_type::u8: return {0, UINT8_MAX};
      case ply_type::i16: return {INT16_MIN, INT16_MAX};
      case ply_type::u16: return {0, UINT16_MAX};
      case ply_type::i32: return {INT32_MIN, INT32_MAX};
      case ply_type::u32: return {0, UINT32_MAX};
      case ply_type::f32: case ply_type::f64: break;
    }
    return {0, 0};
  }

  const char* p_;
  const char* end_;
  int format_;
};

int index_of(const element& e, std::initializer_list<const char*> names) {
  for (std::size_t i = 0; i < e.properties.size(); ++i)
    for (const char* n : names)
      if (e.properties[i].name == n && !e.properties[i].list) return int(i);
  return -1;
}

void read_vertices(const element& e, body_reader& in, mesh& m) {
  const int x = index_of(e, {"x"}), y = index_of(e, {"y"}), z = index_of(e, {"z"});
  const int nx = index_of(e, {"nx"}), ny = index_of(e, {"ny"}), nz = index_of(e, {"nz"});
  const int u = index_of(e, {"u", "s", "texture_u", "texture_s"}), v = index_of(e, {"v", "t", "texture_v", "texture_t"});
  const bool normals = nx >= 0 && ny >= 0 && nz >= 0, uv = u >= 0 && v >= 0;
  m.positions.resize(std::size_t(e.count));
  if (normals) m.normals.resize(std::size_t(e.count));
  if (uv) m.texcoords.resize(std::size_t(e.count));
  std::vector<double> row(e.properties.size());
  for (std::uint64_t i = 0; i < e.count; ++i) {
    for (std::size_t k = 0; k < e.properties.size(); ++k) {
      const property& p = e.properties[k];
      if (!p.list) {
        row[k] = in.value(p.type);
        continue;
      }
      const double count = in.value(p.count_type);
      for (double j = 0; j < count; ++j) in.value(p.type);
    }
    m.positions[i] = vec3d(row[std::size_t(x)], row[std::size_t(y)], row[std::size_t(z)]);
    if (normals) m.normals[i] = vec3d(row[std::size_t(nx)], row[std::size_t(ny)], row[std::size_t(nz)]);
    if (uv) m.texcoords[i] = glm::dvec2(row[std::size_t(u)], row[std::size_t(v)]);
  }
}

/// A value as the file had it, in the fewest digits that give it back, as
/// a float when it is one (a count or index of any magnitude, NaN included,
/// without a conversion to an integer type that could overflow).
std::string shortest(double v) {
  char buf[32];
  const bool is_float = !std::isfinite(v) || (std::fabs(v) <= double(std::numeric_limits<float>::max()) && double(float(v)) == v);
  const auto r = is_float ? std::to_chars(buf, buf + sizeof buf, float(v)) : std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

void read_faces(const std::string& path, const element& e, body_reader& in, mesh& m) {
  int list = -1;
  for (std::size_t i = 0; i < e.properties.size(); ++i)
    if (e.properties[i].list && (e.properties[i].name == "vertex_indices" || e.properties[i].name == "vertex_index"))
      list = int(i);
  if (list < 0) fail(path, "its face element has no 'vertex_indices' list");
  m.face_sizes.reserve(std::size_t(e.count));
  m.face_indices.reserve(3 * std::size_t(e.count));  // triangles, mostly; the header check bounds the count
  for (std::uint64_t f = 0; f < e.count; ++f)
    for (std::size_t k = 0; k < e.properties.size(); ++k) {
      const property& p = e.properties[k];
      if (!p.list) {
        in.value(p.type);
        continue;
      }
      const double count = in.value(p.count_type);
      if (!(count >= 0) || count > 1e6 || count != std::floor(count))
        fail(path, "face " + std::to_string(f) + " has an impossible corner count (" + shortest(count) + ")");
      for (std::uint32_t j = 0; j < std::uint32_t(count); ++j) {
        const double index = in.value(p.type);  // a float list type can hold any double
        if (int(k) != list) continue;
        if (index != std::floor(index))
          fail(path, "face " + std::to_string(f) + " refers to vertex " + shortest(index) + ", which is not a whole number");
        if (index < 0) fail(path, "face " + std::to_string(f) + " refers to vertex " + shortest(index) + ", a negative index");
        if (index >= double(m.positions.size()))
          fail(path, "face " + std::to_string(f) + " refers to vertex " + shortest(index) + ", past the last vertex (" +
                         std::to_string(m.positions.size()) + " vertices)");
        m.face_indices.push_back(std::uint32_t(index));
      }
      if (int(k) == list) m.face_sizes.push_back(std::uint32_t(count));
    }
}

void skip(const element& e, body_reader& in) {
  // An element without properties takes no bytes, however many it counts
  // (the fuzzer's 'element junk 4000000000' looped for seconds; 2^64 would
  // have looped for ever): nothing to skip. Any other instance takes at
  // least a byte, so the loop below ends with the file.
  if (e.properties.empty()) return;
  for (std::uint64_t i = 0; i < e.count; ++i)
    for (const property& p : e.properties) {
      const double count = p.list ? in.value(p.count_type) : 1;
      for (double j = 0; j < count; ++j) in.value(p.type);
    }
}

}  // namespace

scene_data read_ply(const std::string& path, std::uint64_t size) {
  const declared_counts declared = check_ply_header(path, size);  // before anything is allocated
  scene_data out;
  {  // the file's bytes go before the parts are made
  const std::string bytes = read_bytes(path, size);
  const header h = parse_header(path, bytes);
  for (const std::string& line : h.skipped)
    out.warnings.push_back("skipped a PLY header line of no known kind: '" + line + "'");
  body_reader in(bytes, h);
  bool vertices = false;
  try {
    for (const element& e : h.elements) {
      if (e.name == "vertex") {
        // Found by the fuzzer (fuzz/regressions/read_ply): a second vertex
        // element resized the positions but not the first one's normals.
        if (vertices) fail(path, "its header declares the vertex element twice");
        if (index_of(e, {"x"}) < 0 || index_of(e, {"y"}) < 0 || index_of(e, {"z"}) < 0)
          fail(path, "its vertex element has no x, y and z");
        read_vertices(e, in, out.geometry);
        vertices = true;
      } else if (e.name == "face" && vertices) {
        read_faces(path, e, in, out.geometry);
      } else {
        skip(e, in);
      }
    }
  } catch (const body_reader::truncated&) {
    fail(path, "truncated or corrupt: the header declares " + std::to_string(declared.vertices.value_or(0)) +
                   " vertices and " + std::to_string(declared.faces.value_or(0)) + " faces, but the file ends before them");
  } catch (const body_reader::bad_number& b) {
    fail(path, "'" + b.token.substr(0, 40) + "' is not " + b.expected + ", as the header promises");
  }
  }
  out.parts = {whole_part(out.geometry, files::text_of(files::path_of(path).stem()))};
  return out;
}

}  // namespace posetween::scene::readers
