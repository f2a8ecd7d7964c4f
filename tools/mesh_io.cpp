// OBJ, OFF, PLY and STL through OpenMesh, with the checks OpenMesh does not
// make: it reads garbage as an empty mesh, a truncated PLY as a half-filled
// one, trusts header counts, and duplicates the vertices of faces it cannot
// add to its halfedge structure (non-manifold or inconsistently oriented).

#include "mesh_io.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <system_error>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include "gltf_io.hpp"

namespace tween {
namespace {

namespace fs = std::filesystem;

struct om_traits : OpenMesh::DefaultTraits {
  typedef OpenMesh::Vec3d Point;
  typedef OpenMesh::Vec3d Normal;
  typedef OpenMesh::Vec2d TexCoord2D;
};
using om_mesh = OpenMesh::PolyMesh_ArrayKernelT<om_traits>;

std::string lower(std::string s) {
  for (auto& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

[[noreturn]] void fail(const std::string& path, const std::string& why) { throw io_error(path + ": " + why); }

/// Counts a file's header promises, checked against its size before
/// OpenMesh sees the file (it reserves memory on the header's word).
struct declared {
  std::optional<std::uint64_t> vertices, faces;
};

std::string head_of(const std::string& path, std::size_t max) {
  std::ifstream in(path, std::ios::binary);
  std::string s(max, '\0');
  in.read(&s[0], std::streamsize(max));
  s.resize(std::size_t(in.gcount()));
  return s;
}

declared check_ply_header(const std::string& path, std::uint64_t size) {
  const std::string head = head_of(path, 1 << 16);
  const auto end = head.find("end_header");
  if (head.compare(0, 3, "ply") != 0 || end == std::string::npos)
    fail(path, "not a PLY file (no 'ply' magic or no 'end_header')");
  std::istringstream lines(head.substr(0, end));
  std::string line, format;
  struct element {
    std::string name;
    std::uint64_t count = 0;
    std::uint64_t min_bytes = 0;
  };
  std::vector<element> elements;
  while (std::getline(lines, line)) {
    std::istringstream w(line);
    std::string key;
    w >> key;
    if (key == "format") {
      w >> format;
    } else if (key == "element") {
      element e;
      std::string count;
      w >> e.name >> count;
      const auto r = std::from_chars(count.data(), count.data() + count.size(), e.count);
      if (r.ec != std::errc()) fail(path, "bad PLY element count '" + count + "'");
      elements.push_back(e);
    } else if (key == "property" && !elements.empty()) {
      std::string type;
      w >> type;
      static const std::map<std::string, int> sizes{
          {"char", 1}, {"uchar", 1}, {"int8", 1}, {"uint8", 1}, {"short", 2}, {"ushort", 2},
          {"int16", 2}, {"uint16", 2}, {"int", 4}, {"uint", 4}, {"int32", 4}, {"uint32", 4},
          {"float", 4}, {"float32", 4}, {"double", 8}, {"float64", 8}};
      std::uint64_t bytes = 1;
      if (type == "list") {
        std::string count_type;
        w >> count_type;
        bytes = sizes.count(count_type) ? std::uint64_t(sizes.at(count_type)) : 1;
      } else if (sizes.count(type)) {
        bytes = std::uint64_t(sizes.at(type));
      }
      // ASCII: at least one digit and one separator per property.
      elements.back().min_bytes += format == "ascii" ? 2 : bytes;
    }
  }
  declared d;
  std::uint64_t need = end;
  for (const auto& e : elements) {
    if (e.count > (std::uint64_t(1) << 40) / std::max<std::uint64_t>(1, e.min_bytes))
      fail(path, "header declares " + std::to_string(e.count) + " " + e.name + " elements, an absurd count");
    need += e.count * e.min_bytes;
    if (e.name == "vertex") d.vertices = e.count;
    if (e.name == "face") d.faces = e.count;
  }
  if (need > size)
    fail(path, "truncated or corrupt: the header declares " + std::to_string(d.vertices.value_or(0)) +
                   " vertices and " + std::to_string(d.faces.value_or(0)) + " faces, which need at least " +
                   std::to_string(need) + " bytes, but the file has " + std::to_string(size));
  return d;
}

declared check_off_header(const std::string& path, std::uint64_t size) {
  const std::string head = head_of(path, 1 << 12);
  std::istringstream in(head);
  std::string magic, token;
  in >> magic;
  if (magic.size() < 3 || magic.compare(magic.size() - 3, 3, "OFF") != 0) fail(path, "not an OFF file (no 'OFF' magic)");
  std::vector<std::uint64_t> counts;
  while (counts.size() < 3 && in >> token) {
    if (token[0] == '#') {
      std::getline(in, token);
      continue;
    }
    if (token == "BINARY") fail(path, "binary OFF is not supported; write ASCII OFF");
    std::uint64_t v = 0;
    const auto r = std::from_chars(token.data(), token.data() + token.size(), v);
    if (r.ec != std::errc()) fail(path, "bad OFF header count '" + token + "'");
    counts.push_back(v);
  }
  if (counts.size() < 2) fail(path, "OFF header has no vertex and face counts");
  // ASCII: a vertex is at least "0 0 0\n", a face at least "3 0 1 2\n" is 8, "1 0\n" 4.
  if (counts[0] > (std::uint64_t(1) << 36) || counts[1] > (std::uint64_t(1) << 36) ||
      counts[0] * 6 + counts[1] * 4 > size)
    fail(path, "truncated or corrupt: the header declares " + std::to_string(counts[0]) + " vertices and " +
                   std::to_string(counts[1]) + " faces, more than the file's " + std::to_string(size) +
                   " bytes can hold");
  return {counts[0], counts[1]};
}

void check_stl(const std::string& path, std::uint64_t size) {
  const std::string head = head_of(path, 512);
  const bool ascii = head.compare(0, 5, "solid") == 0 && head.find("facet") != std::string::npos;
  if (ascii) return;
  if (size < 84) fail(path, "not an STL file (" + std::to_string(size) + " bytes, less than a binary STL header)");
  std::uint32_t n = 0;
  std::memcpy(&n, head.data() + 80, 4);  // little-endian on every platform we build for
  const std::uint64_t need = 84 + std::uint64_t(n) * 50;
  if (need != size)
    fail(path, "truncated or corrupt binary STL: the header declares " + std::to_string(n) +
                   " triangles (" + std::to_string(need) + " bytes), the file has " + std::to_string(size));
}

/// The 'v' lines of an OBJ file, parsed in double (OpenMesh's OBJ reader
/// rounds coordinates to float), and the number of 'f' lines.
struct obj_scan {
  std::vector<vec3d> vertices;
  std::uint64_t faces = 0;
};

obj_scan scan_obj(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  obj_scan out;
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t i = line.find_first_not_of(" \t");
    if (i == std::string::npos || i + 1 >= line.size() || (line[i + 1] != ' ' && line[i + 1] != '\t')) continue;
    if (line[i] == 'f') ++out.faces;
    if (line[i] != 'v') continue;
    const char* p = line.c_str() + i + 1;
    double c[3] = {0, 0, 0};
    for (double& x : c) {
      char* next = nullptr;
      x = std::strtod(p, &next);
      if (next == p) {  // not a number: OpenMesh will not read it either
        x = std::numeric_limits<double>::quiet_NaN();
        break;
      }
      p = next;
    }
    out.vertices.emplace_back(c[0], c[1], c[2]);
  }
  return out;
}

/// The vertices of an ASCII OFF file, parsed in double.
std::vector<vec3d> scan_off(const std::string& path, std::uint64_t count) {
  std::ifstream in(path, std::ios::binary);
  std::vector<vec3d> out;
  std::string line;
  int header = 0;  // "OFF", then the counts line
  while (out.size() < count && std::getline(in, line)) {
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (header < 2) {
      // "OFF" may share its line with the counts.
      std::istringstream w(line);
      std::string tok;
      int tokens = 0;
      while (w >> tok) ++tokens;
      if (header == 0 && tokens > 1) header = 1;
      ++header;
      continue;
    }
    std::istringstream w(line);
    double x = 0, y = 0, z = 0;
    w >> x >> y >> z;
    out.emplace_back(x, y, z);
  }
  return out;
}

mesh read_openmesh(const std::string& path, mesh_format format, std::uint64_t size) {
  declared promised;
  obj_scan obj;
  if (format == mesh_format::ply) promised = check_ply_header(path, size);
  if (format == mesh_format::off) promised = check_off_header(path, size);
  if (format == mesh_format::stl) check_stl(path, size);
  if (format == mesh_format::obj) {
    obj = scan_obj(path);
    for (std::size_t i = 0; i < obj.vertices.size(); ++i)
      if (!posetween::detail::finite(obj.vertices[i]))
        fail(path, "vertex " + std::to_string(i) + " has a non-finite or unreadable coordinate");
  }

  om_mesh m;
  m.request_vertex_status();
  m.request_vertex_normals();
  m.request_vertex_texcoords2D();
  m.request_halfedge_texcoords2D();
  OpenMesh::IO::Options opt;
  opt += OpenMesh::IO::Options::VertexNormal;
  opt += OpenMesh::IO::Options::VertexTexCoord;
  opt += OpenMesh::IO::Options::FaceTexCoord;
  if (!OpenMesh::IO::read_mesh(m, path, opt))
    fail(path, std::string("OpenMesh could not read it as ") + name_of(format));

  // Vertices OpenMesh duplicated for faces it could not add carry the
  // fixed_nonmanifold status; they are appended when the face is read, so
  // in an OBJ that interleaves vertices and faces they sit between the
  // file's own. Keep the file's vertices in order and map each duplicate
  // back to the file vertex at its position.
  std::vector<std::uint32_t> remap(m.n_vertices());
  std::vector<om_mesh::VertexHandle> kept;
  kept.reserve(m.n_vertices());
  std::vector<std::size_t> duplicates;
  std::map<std::array<double, 3>, std::uint32_t> at;
  for (auto v : m.vertices()) {
    if (m.status(v).fixed_nonmanifold()) {
      duplicates.push_back(std::size_t(v.idx()));
      continue;
    }
    const auto& p = m.point(v);
    remap[std::size_t(v.idx())] = std::uint32_t(kept.size());
    at.emplace(std::array<double, 3>{p[0], p[1], p[2]}, std::uint32_t(kept.size()));
    kept.push_back(v);
  }
  mesh out;
  for (const std::size_t i : duplicates) {
    const auto& p = m.point(om_mesh::VertexHandle(int(i)));
    const auto it = at.find({p[0], p[1], p[2]});
    if (it == at.end()) fail(path, "OpenMesh duplicated a vertex it could not map back");
    remap[i] = it->second;
  }
  if (!duplicates.empty())
    out.warnings.push_back(std::to_string(duplicates.size()) +
                           " vertices of non-manifold or inconsistently oriented faces were merged back");

  const std::size_t originals = kept.size();
  out.positions.resize(originals);
  for (std::size_t i = 0; i < originals; ++i) {
    const auto& p = m.point(kept[i]);
    out.positions[i] = vec3d(p[0], p[1], p[2]);
  }
  if (opt.vertex_has_normal()) {
    out.normals.resize(originals);
    for (std::size_t i = 0; i < originals; ++i) {
      const auto& n = m.normal(kept[i]);
      out.normals[i] = vec3d(n[0], n[1], n[2]);
    }
  }
  if (opt.vertex_has_texcoord()) {
    out.texcoords.resize(originals);
    for (std::size_t i = 0; i < originals; ++i) {
      const auto& t = m.texcoord2D(kept[i]);
      out.texcoords[i] = glm::dvec2(t[0], t[1]);
    }
  }
  out.face_sizes.reserve(m.n_faces());
  out.face_indices.reserve(m.n_faces() * 3);
  const bool corners = opt.face_has_texcoord();
  bool seams = false;
  for (auto f : m.faces()) {
    std::uint32_t k = 0;
    for (auto h : m.fh_range(f)) {  // the face's corners, in the file's order
      const std::uint32_t v = remap[std::size_t(m.to_vertex_handle(h).idx())];
      out.face_indices.push_back(v);
      if (corners) {
        const auto& t = m.texcoord2D(h);
        out.corner_texcoords.emplace_back(t[0], t[1]);
        seams |= out.texcoords.size() > v && (out.texcoords[v].x != t[0] || out.texcoords[v].y != t[1]);
      }
      ++k;
    }
    out.face_sizes.push_back(k);
  }
  if (!seams) out.corner_texcoords.clear();  // per-vertex UVs say it all

  const std::uint64_t nv = out.positions.size(), nf = out.face_sizes.size();
  if (promised.vertices && (nv != *promised.vertices || (promised.faces && nf != *promised.faces))) {
    // OpenMesh stops at a "nan" or "inf" in ASCII data: say so rather than "truncated".
    std::ifstream in(path, std::ios::binary);
    std::string word;
    while (in >> word) {
      const std::string w = lower(word);
      if (w == "nan" || w == "inf" || w == "-inf" || w == "+inf" || w == "-nan" || w == "infinity")
        fail(path, "has a non-finite coordinate ('" + word + "')");
    }
    fail(path, "truncated or corrupt: the header declares " + std::to_string(*promised.vertices) +
                   " vertices and " + std::to_string(promised.faces.value_or(0)) + " faces, but " +
                   std::to_string(nv) + " vertices and " + std::to_string(nf) + " faces could be read");
  }
  if (format == mesh_format::obj) {
    if (nv != obj.vertices.size())
      fail(path, "only " + std::to_string(nv) + " of its " + std::to_string(obj.vertices.size()) +
                     " vertices could be read");
    if (nf < obj.faces)
      out.warnings.push_back(std::to_string(obj.faces - nf) + " degenerate faces were dropped by the reader");
  }
  // Full double precision where the format's text has it (OpenMesh rounds
  // OBJ and OFF coordinates to float); the float values confirm the order.
  std::vector<vec3d> exact;
  if (format == mesh_format::obj) exact = std::move(obj.vertices);
  if (format == mesh_format::off) exact = scan_off(path, nv);
  if (exact.size() == nv) {
    bool same = true;
    for (std::size_t i = 0; i < nv && same; ++i) {
      const vec3d d = exact[i] - out.positions[i];
      const double scale = std::abs(exact[i].x) + std::abs(exact[i].y) + std::abs(exact[i].z) + 1e-30;
      same = std::abs(d.x) + std::abs(d.y) + std::abs(d.z) <= 1e-6 * scale;
    }
    if (same) out.positions = std::move(exact);
  }
  return out;
}

// --- writing -----------------------------------------------------------------

struct text {
  std::string& s;
  number_format nf;
  void num(double v) {
    char buf[40];
    std::to_chars_result r;
    if (nf.digits <= 0)
      r = std::to_chars(buf, buf + sizeof buf, float(v));
    else
      r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, nf.digits);
    s.append(buf, r.ptr);
  }
  void integer(std::uint64_t v) {
    char buf[24];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    s.append(buf, r.ptr);
  }
  void put(const char* c) { s.append(c); }
  void put(char c) { s.push_back(c); }
};

template <class V> void put_bytes(std::string& s, V v) {
  char b[sizeof(V)];
  std::memcpy(b, &v, sizeof(V));
  s.append(b, sizeof(V));
}

void encode_obj(text& o, const mesh& topo, const std::vector<vec3d>& pos, const std::vector<vec3d>& nrm) {
  o.put("# posetween frame\n");
  for (const auto& p : pos) {
    o.put("v "); o.num(p.x); o.put(' '); o.num(p.y); o.put(' '); o.num(p.z); o.put('\n');
  }
  const bool seams = !topo.corner_texcoords.empty();
  // With UV seams, one 'vt' per face corner; else one per vertex.
  for (const auto& t : seams ? topo.corner_texcoords : topo.texcoords) {
    o.put("vt "); o.num(t.x); o.put(' '); o.num(t.y); o.put('\n');
  }
  for (const auto& n : nrm) {
    o.put("vn "); o.num(n.x); o.put(' '); o.num(n.y); o.put(' '); o.num(n.z); o.put('\n');
  }
  const bool vt = !topo.texcoords.empty() || seams, vn = !nrm.empty();
  std::size_t k = 0;
  for (const std::uint32_t size : topo.face_sizes) {
    o.put('f');
    for (std::uint32_t j = 0; j < size; ++j, ++k) {
      const std::uint64_t i = std::uint64_t(topo.face_indices[k]) + 1;
      o.put(' ');
      o.integer(i);
      if (vt || vn) {
        o.put('/');
        if (vt) o.integer(seams ? k + 1 : i);
        if (vn) { o.put('/'); o.integer(i); }
      }
    }
    o.put('\n');
  }
}

void encode_off(text& o, const mesh& topo, const std::vector<vec3d>& pos) {
  o.put("OFF\n");
  o.integer(pos.size()); o.put(' '); o.integer(topo.face_sizes.size()); o.put(" 0\n");
  for (const auto& p : pos) {
    o.num(p.x); o.put(' '); o.num(p.y); o.put(' '); o.num(p.z); o.put('\n');
  }
  std::size_t k = 0;
  for (const std::uint32_t size : topo.face_sizes) {
    o.integer(size);
    for (std::uint32_t j = 0; j < size; ++j, ++k) { o.put(' '); o.integer(topo.face_indices[k]); }
    o.put('\n');
  }
}

void encode_ply(std::string& s, const mesh& topo, const std::vector<vec3d>& pos, const std::vector<vec3d>& nrm) {
  const bool vt = !topo.texcoords.empty(), vn = !nrm.empty();
  s += "ply\nformat binary_little_endian 1.0\ncomment posetween frame\nelement vertex ";
  s += std::to_string(pos.size());
  s += "\nproperty float x\nproperty float y\nproperty float z\n";
  if (vn) s += "property float nx\nproperty float ny\nproperty float nz\n";
  if (vt) s += "property float u\nproperty float v\n";
  s += "element face " + std::to_string(topo.face_sizes.size()) + "\n";
  // uchar counts, the common form, unless a face has more than 255 corners.
  const bool wide_counts =
      !topo.face_sizes.empty() && *std::max_element(topo.face_sizes.begin(), topo.face_sizes.end()) > 255;
  s += wide_counts ? "property list uint int vertex_indices\nend_header\n"
                   : "property list uchar int vertex_indices\nend_header\n";
  for (std::size_t i = 0; i < pos.size(); ++i) {
    put_bytes(s, float(pos[i].x)); put_bytes(s, float(pos[i].y)); put_bytes(s, float(pos[i].z));
    if (vn) { put_bytes(s, float(nrm[i].x)); put_bytes(s, float(nrm[i].y)); put_bytes(s, float(nrm[i].z)); }
    if (vt) { put_bytes(s, float(topo.texcoords[i].x)); put_bytes(s, float(topo.texcoords[i].y)); }
  }
  std::size_t k = 0;
  for (const std::uint32_t size : topo.face_sizes) {
    if (wide_counts)
      put_bytes(s, std::uint32_t(size));
    else
      put_bytes(s, std::uint8_t(size));
    for (std::uint32_t j = 0; j < size; ++j, ++k) put_bytes(s, std::int32_t(topo.face_indices[k]));
  }
}

void encode_stl(std::string& s, const mesh& topo, const std::vector<vec3d>& pos) {
  std::uint32_t triangles = 0;
  for (const std::uint32_t size : topo.face_sizes) triangles += size >= 3 ? size - 2 : 0;
  std::string header = "posetween frame (binary STL)";
  header.resize(80, ' ');
  s += header;
  put_bytes(s, triangles);
  for_each_triangle(topo, [&](std::uint32_t ia, std::uint32_t ib, std::uint32_t ic) {
    const vec3d &a = pos[ia], &b = pos[ib], &c = pos[ic];
    vec3d n = posetween::detail::cross(b - a, c - a);
    const double len = posetween::detail::norm(n);
    if (len > 0) n /= len;
    for (const vec3d& v : {n, a, b, c}) {
      put_bytes(s, float(v.x)); put_bytes(s, float(v.y)); put_bytes(s, float(v.z));
    }
    put_bytes(s, std::uint16_t(0));
  });
}

}  // namespace

std::optional<mesh_format> format_of(const std::string& path) {
  const std::string ext = lower(fs::path(path).extension().string());
  if (ext == ".obj") return mesh_format::obj;
  if (ext == ".off") return mesh_format::off;
  if (ext == ".ply") return mesh_format::ply;
  if (ext == ".stl") return mesh_format::stl;
  if (ext == ".glb") return mesh_format::glb;
  if (ext == ".gltf") return mesh_format::gltf;
  return std::nullopt;
}

const char* name_of(mesh_format f) {
  switch (f) {
    case mesh_format::obj: return "OBJ";
    case mesh_format::off: return "OFF";
    case mesh_format::ply: return "PLY";
    case mesh_format::stl: return "STL";
    case mesh_format::glb: return "GLB";
    case mesh_format::gltf: return "glTF";
  }
  return "?";
}

mesh read_mesh(const std::string& path) {
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (ec || !fs::exists(status)) fail(path, "no such file");
  if (fs::is_directory(status)) fail(path, "is a directory, not a mesh file");
  const auto format = format_of(path);
  if (!format)
    fail(path, "unsupported format '" + fs::path(path).extension().string() +
                   "' (supported: .obj .off .ply .stl .gltf .glb)");
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) fail(path, std::string("cannot open: ") + std::strerror(errno));
  }
  const std::uint64_t size = fs::file_size(path, ec);
  if (ec) fail(path, "cannot read its size: " + ec.message());
  if (size == 0) fail(path, "empty file");

  mesh m = (*format == mesh_format::glb || *format == mesh_format::gltf) ? read_gltf(path)
                                                                          : read_openmesh(path, *format, size);
  if (m.positions.empty()) fail(path, std::string("no vertices (empty, or not a valid ") + name_of(*format) + " file)");
  for (std::size_t i = 0; i < m.positions.size(); ++i)
    if (!posetween::detail::finite(m.positions[i]))
      fail(path, "vertex " + std::to_string(i) + " has a non-finite coordinate");
  for (const std::uint32_t i : m.face_indices)
    if (i >= m.positions.size()) fail(path, "a face refers to vertex " + std::to_string(i) + ", past the last vertex");
  // Normals that are not finite would poison every frame: drop them.
  for (const auto& n : m.normals)
    if (!posetween::detail::finite(n)) {
      m.normals.clear();
      m.warnings.push_back("non-finite normals were dropped");
      break;
    }
  return m;
}

void encode_mesh(std::string& out, mesh_format format, const mesh& topology,
                 const std::vector<vec3d>& positions, const std::vector<vec3d>& normals,
                 number_format numbers) {
  out.clear();
  text t{out, numbers};
  switch (format) {
    case mesh_format::obj: encode_obj(t, topology, positions, normals); break;
    case mesh_format::off: encode_off(t, topology, positions); break;
    case mesh_format::ply: encode_ply(out, topology, positions, normals); break;
    case mesh_format::stl: encode_stl(out, topology, positions); break;
    default: throw std::logic_error("encode_mesh: glTF goes through gltf_io");
  }
}

}  // namespace tween
