// OBJ, OFF, PLY and STL through OpenMesh, with the checks OpenMesh does not
// make: it reads garbage as an empty mesh, a truncated PLY as a half-filled
// one, trusts header counts, rounds OBJ and OFF coordinates to float, and
// duplicates the vertices of faces it cannot add to its halfedge structure
// (non-manifold or inconsistently oriented).

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include "double_coordinates.hpp"
#include "header_checks.hpp"
#include "readers.hpp"

namespace tween::readers {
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
  obj_scan obj;            // OBJ: its 'v' lines in double, its 'f' count
};

promises check_before_reading(const std::string& path, mesh_format format, std::uint64_t size) {
  promises p;
  if (format == mesh_format::ply) p.counts = check_ply_header(path, size);
  if (format == mesh_format::off) p.counts = check_off_header(path, size);
  if (format == mesh_format::stl) check_stl(path, size);
  if (format == mesh_format::obj) {
    p.obj = scan_obj(path);
    for (std::size_t i = 0; i < p.obj.vertices.size(); ++i)
      if (!posetween::detail::finite(p.obj.vertices[i]))
        fail(path, "vertex " + std::to_string(i) + " has a non-finite or unreadable coordinate");
  }
  return p;
}

void load(const std::string& path, mesh_format format, om_mesh& m, OpenMesh::IO::Options& opt) {
  m.request_vertex_status();
  m.request_vertex_normals();
  m.request_vertex_texcoords2D();
  m.request_halfedge_texcoords2D();
  opt += OpenMesh::IO::Options::VertexNormal;
  opt += OpenMesh::IO::Options::VertexTexCoord;
  opt += OpenMesh::IO::Options::FaceTexCoord;
  if (!OpenMesh::IO::read_mesh(m, path, opt))
    fail(path, std::string("OpenMesh could not read it as ") + name_of(format));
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
void check_counts(const std::string& path, mesh_format format, const promises& p, const mesh& m,
                  std::vector<std::string>& warnings) {
  const std::uint64_t nv = m.positions.size(), nf = m.face_sizes.size();
  const auto& c = p.counts;
  if (c.vertices && (nv != *c.vertices || (c.faces && nf != *c.faces))) {
    // OpenMesh stops at a "nan" or "inf" in ASCII data: say so rather than "truncated".
    if (const auto word = non_finite_word(path)) fail(path, "has a non-finite coordinate ('" + *word + "')");
    fail(path, "truncated or corrupt: the header declares " + std::to_string(*c.vertices) + " vertices and " +
                   std::to_string(c.faces.value_or(0)) + " faces, but " + std::to_string(nv) + " vertices and " +
                   std::to_string(nf) + " faces could be read");
  }
  if (format == mesh_format::obj) {
    if (nv != p.obj.vertices.size())
      fail(path, "only " + std::to_string(nv) + " of its " + std::to_string(p.obj.vertices.size()) +
                     " vertices could be read");
    if (nf < p.obj.faces)
      warnings.push_back(std::to_string(p.obj.faces - nf) + " degenerate faces were dropped by the reader");
  }
}

/// Full double precision where the format's text has it; the float values
/// OpenMesh read confirm that the scan found the same vertices in order.
void restore_double_precision(const std::string& path, mesh_format format, promises& p, mesh& m) {
  const std::size_t nv = m.positions.size();
  std::vector<vec3d> exact;
  if (format == mesh_format::obj) exact = std::move(p.obj.vertices);
  if (format == mesh_format::off) exact = scan_off(path, nv);
  if (exact.size() != nv) return;
  for (std::size_t i = 0; i < nv; ++i) {
    const vec3d d = exact[i] - m.positions[i];
    const double scale = std::abs(exact[i].x) + std::abs(exact[i].y) + std::abs(exact[i].z) + 1e-30;
    if (std::abs(d.x) + std::abs(d.y) + std::abs(d.z) > 1e-6 * scale) return;
  }
  m.positions = std::move(exact);
}

/// The parts of an OBJ file: its 'o' blocks, else its 'g' groups, each the
/// vertices listed after its line (vertices before the first block form a
/// part named after the file), each face in the part of its vertices. A
/// file whose faces join vertices of different blocks is one part.
std::vector<part> obj_parts(const std::string& path, const obj_scan& scan, const mesh& m,
                            std::vector<std::string>& warnings) {
  const std::string stem = std::filesystem::path(path).stem().string();
  const bool objects = std::any_of(scan.blocks.begin(), scan.blocks.end(), [](const obj_block& b) { return b.kind == 'o'; });
  std::vector<obj_block> blocks;
  for (const auto& b : scan.blocks)
    if (b.kind == (objects ? 'o' : 'g')) blocks.push_back(b);
  if (blocks.empty() || m.positions.size() != scan.vertices.size()) return {whole_part(m, stem)};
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

}  // namespace

scene read_openmesh(const std::string& path, mesh_format format, std::uint64_t size) {
  promises promised = check_before_reading(path, format, size);
  om_mesh m;
  OpenMesh::IO::Options opt;
  load(path, format, m, opt);
  const vertex_map vm = map_duplicates(path, m);
  scene out;
  out.geometry = copy_vertices(m, vm, opt);
  copy_faces(m, vm, opt, out.geometry);
  if (vm.duplicates)
    out.warnings.push_back(std::to_string(vm.duplicates) +
                           " vertices of non-manifold or inconsistently oriented faces were merged back");
  check_counts(path, format, promised, out.geometry, out.warnings);
  if (format == mesh_format::obj)
    out.parts = obj_parts(path, promised.obj, out.geometry, out.warnings);
  else
    out.parts = {whole_part(out.geometry, std::filesystem::path(path).stem().string())};
  restore_double_precision(path, format, promised, out.geometry);
  return out;
}

}  // namespace tween::readers
