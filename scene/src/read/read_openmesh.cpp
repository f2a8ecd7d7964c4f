// OFF and STL through OpenMesh, with the checks OpenMesh does not make: it
// reads garbage as an empty mesh, trusts header counts, rounds OFF
// coordinates to float, and duplicates the vertices of faces it cannot add
// to its halfedge structure (non-manifold or inconsistently oriented).

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <cstring>
#include <fstream>
#include <sstream>
#include <map>
#include <mutex>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include "common/files.hpp"
#include "read/double_coordinates.hpp"
#include "read/header_checks.hpp"
#include "read/readers.hpp"

namespace posetween::scene::readers {
namespace {

struct om_traits : OpenMesh::DefaultTraits {
  typedef OpenMesh::Vec3d Point;
  typedef OpenMesh::Vec3d Normal;
  typedef OpenMesh::Vec2d TexCoord2D;
};
using om_mesh = OpenMesh::PolyMesh_ArrayKernelT<om_traits>;

/// What the file promises before OpenMesh reads it.
struct promises {
  declared_counts counts;  // PLY, OFF headers
};

promises check_before_reading(const std::string& path, mesh_format format, std::uint64_t size) {
  promises p;
  if (format == mesh_format::ply) p.counts = check_ply_header(path, size);
  if (format == mesh_format::off) p.counts = check_off_header(path, size);
  if (format == mesh_format::stl) check_stl(path, size);
  return p;
}

/// An ASCII OFF file's text as OpenMesh's reader can take it:
/// - without comments and blank lines: comments may stand anywhere a line
///   may (CGAL writes them before the keyword and between the vertices and
///   the faces, and after values on a line); OpenMesh's reader takes none,
///   and wants the keyword first;
/// - the counts on a line of their own when the keyword's line has them
///   ("OFF 8 6 0");
/// - face lines without what follows their indices (a face colour, written
///   as floats by CGAL's demos, "3 0 1 7 0.9 0 0"): OpenMesh reads a colour
///   only where its header promises one, and else takes the colour's
///   numbers for the next face's, so that every later face is lost; and a
///   face line short of its indices refused (OpenMesh would complete it
///   from the face before). Done only when the file has a line per vertex
///   and per face, as the header counts them (OFF is free-form; a file laid
///   out otherwise is passed on as it is).
std::string off_for_openmesh(const std::string& path, const std::string& text, const declared_counts& counts) {
  std::vector<std::pair<std::size_t, std::size_t>> lines;  // [begin, end) of each line kept
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t eol = std::min(text.find('\n', i), text.size());
    const std::size_t hash = std::min(text.find('#', i), eol);
    const std::size_t first = text.find_first_not_of(" \t\r", i);
    if (first < hash) lines.emplace_back(i, hash);
    i = eol + 1;
  }
  const auto tokens = [&](std::size_t line) {
    std::vector<std::pair<std::size_t, std::size_t>> out;
    for (std::size_t at = lines[line].first; at < lines[line].second;) {
      const std::size_t b = text.find_first_not_of(" \t\r", at);
      if (b >= lines[line].second) break;
      const std::size_t e = std::min(text.find_first_of(" \t\r", b), lines[line].second);
      out.emplace_back(b, e);
      at = e;
    }
    return out;
  };
  // The keyword's line holds the counts too, or the next line does.
  std::size_t faces_from = 0, nv = 0, nf = 0;
  if (!lines.empty() && counts.vertices && counts.faces && *counts.vertices < text.size() && *counts.faces < text.size()) {
    nv = std::size_t(*counts.vertices);
    nf = std::size_t(*counts.faces);
    faces_from = (tokens(0).size() > 1 ? 1 : 2) + nv;
  }
  const bool one_per_line = faces_from > 0 && lines.size() >= faces_from + nf && lines.size() <= faces_from + nf + 1;
  std::string clean;
  clean.reserve(text.size());
  for (std::size_t l = 0; l < lines.size(); ++l) {
    std::size_t end = lines[l].second;
    if (one_per_line && l >= faces_from && l < faces_from + nf) {
      const auto t = tokens(l);
      std::uint64_t k = 0;
      const auto r = t.empty() ? std::from_chars_result{nullptr, std::errc::invalid_argument}
                               : std::from_chars(text.data() + t[0].first, text.data() + t[0].second, k);
      const bool count = r.ec == std::errc() && r.ptr == text.data() + t[0].second;
      if (count && k < t.size() - 1) end = t[k].second;
      if (count && k >= t.size())  // OpenMesh would take the missing ones from the face before
        fail(path, "line " + std::to_string(1 + std::count(text.begin(), text.begin() + std::ptrdiff_t(lines[l].first), '\n')) +
                       ": a face of " + std::to_string(k) + " corners lists " + std::to_string(t.size() - 1) +
                       " vertex indices");
    }
    if (l == 0 && faces_from == nv + 1) {  // "OFF 8 6 0": OpenMesh wants the counts on a line of their own
      const auto t = tokens(0);
      clean.append(text, t[0].first, t[0].second - t[0].first);
      clean += '\n';
      clean.append(text, t[1].first, end - t[1].first);
    } else {
      clean.append(text, lines[l].first, end - lines[l].first);
    }
    clean += '\n';
  }
  return clean;
}

void load(const std::string& path, mesh_format format, const declared_counts& counts, om_mesh& m,
          OpenMesh::IO::Options& opt) {
  m.request_vertex_status();
  m.request_vertex_normals();
  m.request_vertex_texcoords2D();
  m.request_halfedge_texcoords2D();
  opt += OpenMesh::IO::Options::VertexNormal;
  opt += OpenMesh::IO::Options::VertexTexCoord;
  opt += OpenMesh::IO::Options::FaceTexCoord;
  bool ok = false;
  if (format == mesh_format::off) {
    std::string text;
    {
      std::ifstream file(files::path_of(path), std::ios::binary);
      text.assign(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>());
    }
    std::istringstream in(off_for_openmesh(path, text, counts));
    std::string().swap(text);
    ok = OpenMesh::IO::read_mesh(m, in, ".off", opt);
  } else {
#ifdef _WIN32
    // OpenMesh opens a path narrowly (the ANSI code page): give it a stream
    // opened with the wide API, and decide binary or ASCII as its
    // check_stl_type does (binary when the size is 84 + 50 x the header's
    // triangle count).
    std::ifstream file(files::path_of(path), std::ios::binary);
    char head[84] = {};
    file.read(head, sizeof head);
    const bool whole_header = file.gcount() == std::streamsize(sizeof head);
    file.clear();
    file.seekg(0);
    std::uint32_t n = 0;
    std::memcpy(&n, head + 80, 4);
    std::error_code ec;
    const auto size = std::filesystem::file_size(files::path_of(path), ec);
    if (whole_header && !ec && size == 84 + 50 * std::uint64_t(n)) opt += OpenMesh::IO::Options::Binary;
    ok = OpenMesh::IO::read_mesh(m, file, ".stl", opt);
#else
    ok = OpenMesh::IO::read_mesh(m, path, opt);
#endif
    // An STL has neither per-vertex normals nor texture coordinates, but
    // OpenMesh's STL reader hands back the options it was asked for: the
    // properties requested above would be taken for the file's, and their
    // uninitialised values written as "vt inf inf" (found by comparing the
    // Windows build's frames with Linux's).
    opt -= OpenMesh::IO::Options::VertexNormal;
    opt -= OpenMesh::IO::Options::VertexTexCoord;
    opt -= OpenMesh::IO::Options::FaceTexCoord;
  }
  if (!ok) fail(path, std::string("OpenMesh could not read it as ") + name_of(format));
}

/// The file's own vertices, in order, and where each OpenMesh vertex maps.
struct vertex_map {
  std::vector<om_mesh::VertexHandle> kept;  // the file's vertices
  std::vector<std::uint32_t> remap;         // OpenMesh vertex -> file vertex
  std::size_t duplicates = 0;
};

/// Vertices OpenMesh duplicated for faces it could not add carry the
/// fixed_nonmanifold status; they are appended when the face is read, so in
/// an OBJ that interleaves vertices and faces they sit between the file's
/// own. Keeps the file's vertices in order and maps each duplicate back to
/// the file vertex at its position.
vertex_map map_duplicates(const std::string& path, om_mesh& m) {
  vertex_map out;
  out.remap.resize(m.n_vertices());
  out.kept.reserve(m.n_vertices());
  std::vector<std::size_t> duplicates;
  std::map<std::array<double, 3>, std::uint32_t> at;
  for (auto v : m.vertices()) {
    if (m.status(v).fixed_nonmanifold()) {
      duplicates.push_back(std::size_t(v.idx()));
      continue;
    }
    const auto& p = m.point(v);
    out.remap[std::size_t(v.idx())] = std::uint32_t(out.kept.size());
    at.emplace(std::array<double, 3>{p[0], p[1], p[2]}, std::uint32_t(out.kept.size()));
    out.kept.push_back(v);
  }
  for (const std::size_t i : duplicates) {
    const auto& p = m.point(om_mesh::VertexHandle(int(i)));
    const auto it = at.find({p[0], p[1], p[2]});
    if (it == at.end()) fail(path, "OpenMesh duplicated a vertex it could not map back");
    out.remap[i] = it->second;
  }
  out.duplicates = duplicates.size();
  return out;
}

mesh copy_vertices(om_mesh& m, const vertex_map& vm, const OpenMesh::IO::Options& opt) {
  mesh out;
  const std::size_t n = vm.kept.size();
  out.positions.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& p = m.point(vm.kept[i]);
    out.positions[i] = vec3d(p[0], p[1], p[2]);
  }
  if (opt.vertex_has_normal()) {
    out.normals.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const auto& v = m.normal(vm.kept[i]);
      out.normals[i] = vec3d(v[0], v[1], v[2]);
    }
  }
  if (opt.vertex_has_texcoord()) {
    out.texcoords.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const auto& t = m.texcoord2D(vm.kept[i]);
      out.texcoords[i] = glm::dvec2(t[0], t[1]);
    }
  }
  return out;
}

/// The faces in file order, over the file's vertices, with per-corner UVs
/// where they differ from the vertex UVs (seams).
void copy_faces(om_mesh& m, const vertex_map& vm, const OpenMesh::IO::Options& opt, mesh& out) {
  out.face_sizes.reserve(m.n_faces());
  out.face_indices.reserve(m.n_faces() * 3);
  const bool corners = opt.face_has_texcoord();
  bool seams = false;
  for (auto f : m.faces()) {
    std::uint32_t k = 0;
    for (auto h : m.fh_range(f)) {  // the face's corners, in the file's order
      const std::uint32_t v = vm.remap[std::size_t(m.to_vertex_handle(h).idx())];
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
}

/// What OpenMesh read against what the file promised.
void check_counts(const std::string& path, const promises& p, const mesh& m) {
  const std::uint64_t nv = m.positions.size(), nf = m.face_sizes.size();
  const auto& c = p.counts;
  if (c.vertices && (nv != *c.vertices || (c.faces && nf != *c.faces))) {
    // OpenMesh stops at a "nan" or "inf" in ASCII data: say so rather than "truncated".
    if (const auto word = non_finite_word(path)) fail(path, "has a non-finite coordinate ('" + *word + "')");
    fail(path, "truncated or corrupt: the header declares " + std::to_string(*c.vertices) + " vertices and " +
                   std::to_string(c.faces.value_or(0)) + " faces, but " + std::to_string(nv) + " vertices and " +
                   std::to_string(nf) + " faces could be read");
  }
}

/// Full double precision where OFF's text has it; the float values
/// OpenMesh read confirm that the scan found the same vertices in order.
void restore_double_precision(const std::string& path, mesh_format format, mesh& m) {
  const std::size_t nv = m.positions.size();
  std::vector<vec3d> exact;
  if (format == mesh_format::off) exact = scan_off(path, nv);
  if (exact.size() != nv) return;
  for (std::size_t i = 0; i < nv; ++i) {
    const vec3d d = exact[i] - m.positions[i];
    const double scale = std::abs(exact[i].x) + std::abs(exact[i].y) + std::abs(exact[i].z) + 1e-30;
    if (std::abs(d.x) + std::abs(d.y) + std::abs(d.z) > 1e-6 * scale) return;
  }
  m.positions = std::move(exact);
}

}  // namespace

scene_data read_openmesh(const std::string& path, mesh_format format, std::uint64_t size) {
  // OpenMesh's own logs would reach the caller's stderr: every failure it
  // sees is reported by this reader, in its words.
  static std::once_flag quiet;
  std::call_once(quiet, [] {
    ::omlog().disable();
    ::omout().disable();
    ::omerr().disable();
  });
  promises promised = check_before_reading(path, format, size);
  om_mesh m;
  OpenMesh::IO::Options opt;
  load(path, format, promised.counts, m, opt);
  const vertex_map vm = map_duplicates(path, m);
  scene_data out;
  out.geometry = copy_vertices(m, vm, opt);
  copy_faces(m, vm, opt, out.geometry);
  if (vm.duplicates)
    out.warnings.push_back(std::to_string(vm.duplicates) +
                           " vertices of non-manifold or inconsistently oriented faces were merged back");
  check_counts(path, promised, out.geometry);
  out.parts = {whole_part(out.geometry, files::text_of(files::path_of(path).stem()))};
  restore_double_precision(path, format, out.geometry);
  return out;
}

}  // namespace posetween::scene::readers
