// OBJ read by the project itself, in one pass over the file's bytes: 'v'
// (double precision, as written), 'vt', 'vn', 'f' with v, v/vt, v//vn and
// v/vt/vn corners (negative indices count back), 'o' and 'g' for parts;
// everything else ('usemtl', 'mtllib', 's', 'l', 'p', comments) is left to
// the writers, which copy START's lines (obj_template.cpp). OpenMesh's OBJ
// reader asserted on malformed face tokens, rounded to float, dropped
// groups and duplicated vertices of non-manifold faces; this one reports a
// bad index as an error naming the face, and keeps the file's vertices and
// faces as they are.

#include <charconv>
#include <filesystem>
#include <fstream>
#include <algorithm>
#include <limits>
#include <string_view>

#include "common/files.hpp"
#include "common/text_encoding.hpp"
#include "read/double_coordinates.hpp"
#include "read/readers.hpp"

namespace posetween::scene::readers {
namespace {

bool space(char c) { return c == ' ' || c == '\t' || c == '\r'; }

/// The numbers of one line, from `p` to `end`, as many as `out` holds;
/// returns how many were read.
template <std::size_t N> std::size_t numbers(const char* p, const char* end, double (&out)[N]) {
  std::size_t n = 0;
  while (n < N) {
    while (p < end && space(*p)) ++p;
    if (p == end) break;
    const char* start = p;
    while (p < end && !space(*p)) ++p;
    // strtod-style numbers, as OBJ writers emit them: a leading '+' too
    // (from_chars takes "2.", ".5" and exponents, not '+').
    if (p - start > 1 && *start == '+' && start[1] != '-' && start[1] != '+') ++start;
    if (std::from_chars(start, p, out[n]).ptr != p) {
      out[n] = std::numeric_limits<double>::quiet_NaN();  // a word where a number should be
      return n + 1;
    }
    ++n;
  }
  return n;
}

struct corner {
  long v = 0, vt = 0, vn = 0;  // 1-based as in the file after resolving negatives; 0: none
};

/// "v", "v/vt", "v//vn" or "v/vt/vn"; false if the token is not one.
bool parse_corner(const char* b, const char* e, corner& c) {
  long idx[3] = {0, 0, 0};
  int field = 0;
  const char* p = b;
  while (p <= e && field < 3) {
    const char* q = p;
    while (q < e && *q != '/') ++q;
    if (q > p && std::from_chars(p, q, idx[field]).ptr != q) return false;
    if (field == 0 && q == p) return false;
    ++field;
    p = q + 1;
  }
  c.v = idx[0], c.vt = idx[1], c.vn = idx[2];
  return p > e;
}

/// The parts of an OBJ file: its 'o' blocks, else its 'g' groups, each the
/// vertices listed after its line (vertices before the first block form a
/// part named after the file), each face in the part of its vertices. A
/// file whose faces join vertices of different blocks is one part.
std::vector<part> obj_parts(const std::string& path, const obj_scan& scan, const mesh& m,
                            std::vector<std::string>& warnings) {
  const std::string stem = files::text_of(files::path_of(path).stem());
  const bool objects = std::any_of(scan.blocks.begin(), scan.blocks.end(), [](const obj_block& b) { return b.kind == 'o'; });
  std::vector<obj_block> blocks;
  for (const auto& b : scan.blocks)
    if (b.kind == (objects ? 'o' : 'g')) blocks.push_back(b);
  if (blocks.empty()) return {whole_part(m, stem)};
  std::vector<part> parts;
  std::vector<std::uint32_t> owner(m.positions.size());
  if (blocks.front().first_vertex > 0) blocks.insert(blocks.begin(), obj_block{'o', stem, 0});
  for (std::size_t b = 0; b < blocks.size(); ++b) {
    const std::uint64_t end = b + 1 < blocks.size() ? blocks[b + 1].first_vertex : m.positions.size();
    if (end <= blocks[b].first_vertex) continue;  // an empty block (a group that only switches material)
    part p;
    p.name = blocks[b].name.empty() ? stem + " " + std::to_string(parts.size()) : blocks[b].name;
    for (std::uint64_t v = blocks[b].first_vertex; v < end; ++v) {
      p.vertices.push_back(std::uint32_t(v));
      owner[v] = std::uint32_t(parts.size());
    }
    parts.push_back(std::move(p));
  }
  const auto offsets = face_offsets(m);
  for (std::size_t f = 0; f < m.face_sizes.size(); ++f) {
    const std::uint32_t o = owner[m.face_indices[offsets[f]]];
    for (std::size_t k = offsets[f]; k < offsets[f + 1]; ++k)
      if (owner[m.face_indices[k]] != o) {
        warnings.push_back("a face joins vertices of different " + std::string(objects ? "'o' objects" : "'g' groups") +
                           ": read as one part");
        return {whole_part(m, stem)};
      }
    parts[o].faces.push_back(std::uint32_t(f));
  }
  return parts;
}

class obj_parser {
 public:
  explicit obj_parser(const std::string& path) : path_(path) {}

  void line(const char* p, const char* end, std::size_t number) {
    while (p < end && space(*p)) ++p;
    const char* key = p;
    while (p < end && !space(*p)) ++p;
    const std::string_view k(key, std::size_t(p - key));
    if (k == "v") {
      double c[3] = {0, 0, 0};
      numbers(p, end, c);
      scan_.vertices.emplace_back(c[0], c[1], c[2]);
    } else if (k == "vt") {
      double c[2] = {0, 0};
      numbers(p, end, c);
      uv_.emplace_back(c[0], c[1]);
    } else if (k == "vn") {
      double c[3] = {0, 0, 0};
      numbers(p, end, c);
      normals_.emplace_back(c[0], c[1], c[2]);
    } else if (k == "f") {
      face(p, end, number);
    } else if (k == "l") {
      ++lines_;
    } else if (k == "p") {
      ++points_;
    } else if (k == "o" || k == "g") {
      while (p < end && space(*p)) ++p;
      const char* e = end;
      while (e > p && space(e[-1])) --e;
      scan_.blocks.push_back({k[0], std::string(p, e), std::uint64_t(scan_.vertices.size())});
    }
  }

  scene_data finish() {
    scene_data out;
    out.obj_lines = lines_;
    out.obj_points = points_;
    mesh& m = out.geometry;
    for (std::size_t i = 0; i < scan_.vertices.size(); ++i)
      if (!posetween::detail::finite(scan_.vertices[i]))
        fail(path_, "vertex " + std::to_string(i) + " has a non-finite or unreadable coordinate");
    m.positions = std::move(scan_.vertices);  // not needed after this: no second copy of a large mesh
    attributes(m);
    if (short_faces_)
      out.warnings.push_back(std::to_string(short_faces_) + " faces of fewer than 3 corners were dropped");
    scan_.faces = m.face_sizes.size();
    out.parts = obj_parts(path_, scan_, m, out.warnings);
    return out;
  }

 private:
  long resolve(long index, std::size_t count, std::size_t line, const char* what) const {
    const long i = index < 0 ? long(count) + index + 1 : index;
    if (i < 1 || std::size_t(i) > count)
      fail(path_, "line " + std::to_string(line) + ": a face refers to " + what + " " + std::to_string(index) +
                      ", but only " + std::to_string(count) + " are defined before it");
    return i;
  }

  void face(const char* p, const char* end, std::size_t line) {
    std::vector<corner> cs;
    while (true) {
      while (p < end && space(*p)) ++p;
      if (p == end) break;
      const char* b = p;
      while (p < end && !space(*p)) ++p;
      corner c;
      if (!parse_corner(b, p, c))
        fail(path_, "line " + std::to_string(line) + ": '" + std::string(b, std::size_t(std::min<long>(p - b, 40))) +
                        "' is not a face corner (v, v/vt, v//vn or v/vt/vn)");
      c.v = resolve(c.v, scan_.vertices.size(), line, "vertex");
      if (c.vt) c.vt = resolve(c.vt, uv_.size(), line, "texture coordinate");
      if (c.vn) c.vn = resolve(c.vn, normals_.size(), line, "normal");
      cs.push_back(c);
    }
    if (cs.size() < 3) {
      ++short_faces_;
      return;
    }
    sizes_.push_back(std::uint32_t(cs.size()));
    corners_.insert(corners_.end(), cs.begin(), cs.end());
  }

  /// Faces, per-vertex UVs and normals (from the first corner that names
  /// each vertex), and per-corner UVs where a vertex has more than one.
  void attributes(mesh& m) {
    m.face_sizes = sizes_;
    bool any_uv = false, any_normal = false;
    for (const corner& c : corners_) {
      m.face_indices.push_back(std::uint32_t(c.v - 1));
      any_uv = any_uv || c.vt;
      any_normal = any_normal || c.vn;
    }
    const std::size_t n = m.positions.size();
    std::vector<bool> uv_set(n, false), normal_set(n, false);
    if (any_uv) m.texcoords.assign(n, glm::dvec2(0));
    if (any_normal) m.normals.assign(n, vec3d(0, 0, 1));
    bool seams = false;
    for (const corner& c : corners_) {
      const std::size_t v = std::size_t(c.v - 1);
      if (any_uv) {
        const glm::dvec2 t = c.vt ? uv_[std::size_t(c.vt - 1)] : glm::dvec2(0);
        m.corner_texcoords.push_back(t);
        if (!uv_set[v]) m.texcoords[v] = t, uv_set[v] = true;
        seams = seams || m.texcoords[v] != t;
      }
      if (any_normal && c.vn && !normal_set[v]) m.normals[v] = normals_[std::size_t(c.vn - 1)], normal_set[v] = true;
    }
    if (!seams) m.corner_texcoords.clear();
  }

  const std::string& path_;
  obj_scan scan_;
  std::vector<glm::dvec2> uv_;
  std::vector<vec3d> normals_;
  std::vector<std::uint32_t> sizes_;
  std::vector<corner> corners_;
  std::size_t short_faces_ = 0, lines_ = 0, points_ = 0;
};

}  // namespace

scene_data read_obj(const std::string& path, std::uint64_t size) {
  obj_parser parser(path);
  {  // the file's bytes go before the mesh is assembled: the peak is one of them, not both
    const std::string bytes = as_utf8(path, read_bytes(path, size));
    const char* p = bytes.data();
    const char* end = p + bytes.size();
    std::size_t line = 1;
    while (p < end) {
      const char* eol = p;
      while (eol < end && *eol != '\n') ++eol;
      parser.line(p, eol, line++);
      p = eol + 1;
    }
  }
  return parser.finish();
}

}  // namespace posetween::scene::readers
