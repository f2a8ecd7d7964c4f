#include "write/encode_mesh.hpp"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace posetween::scene {
namespace {

struct text {
  byte_stream& out;
  number_format nf;
  std::string& s = out.s;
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
  void end_line() {
    s.push_back('\n');
    out.step();
  }
};

template <class V> void put_bytes(std::string& s, V v) {
  char b[sizeof(V)];
  std::memcpy(b, &v, sizeof(V));
  s.append(b, sizeof(V));
}

void encode_obj(text& o, const mesh& topo, const std::vector<vec3d>& pos, const std::vector<vec3d>& nrm) {
  o.put("# posetween frame\n");
  for (const auto& p : pos) {
    o.put("v "); o.num(p.x); o.put(' '); o.num(p.y); o.put(' '); o.num(p.z); o.end_line();
  }
  const bool seams = !topo.corner_texcoords.empty();
  // With UV seams, one 'vt' per face corner; else one per vertex.
  for (const auto& t : seams ? topo.corner_texcoords : topo.texcoords) {
    o.put("vt "); o.num(t.x); o.put(' '); o.num(t.y); o.end_line();
  }
  for (const auto& n : nrm) {
    o.put("vn "); o.num(n.x); o.put(' '); o.num(n.y); o.put(' '); o.num(n.z); o.end_line();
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
    o.end_line();
  }
  // glTF's lines and points (a wireframe, a scan), 16 points a 'p' line.
  k = 0;
  for (const std::uint32_t size : topo.line_sizes) {
    o.put('l');
    for (std::uint32_t j = 0; j < size; ++j, ++k) {
      o.put(' ');
      o.integer(std::uint64_t(topo.line_indices[k]) + 1);
    }
    o.end_line();
  }
  for (std::size_t p = 0; p < topo.point_indices.size(); p += 16) {
    o.put('p');
    for (std::size_t j = p; j < std::min(p + 16, topo.point_indices.size()); ++j) {
      o.put(' ');
      o.integer(std::uint64_t(topo.point_indices[j]) + 1);
    }
    o.end_line();
  }
}

void encode_off(text& o, const mesh& topo, const std::vector<vec3d>& pos) {
  o.put("OFF\n");
  o.integer(pos.size()); o.put(' '); o.integer(topo.face_sizes.size()); o.put(" 0\n");
  for (const auto& p : pos) {
    o.num(p.x); o.put(' '); o.num(p.y); o.put(' '); o.num(p.z); o.end_line();
  }
  std::size_t k = 0;
  for (const std::uint32_t size : topo.face_sizes) {
    o.integer(size);
    for (std::uint32_t j = 0; j < size; ++j, ++k) { o.put(' '); o.integer(topo.face_indices[k]); }
    o.end_line();
  }
}

void encode_ply(byte_stream& out, const mesh& topo, const std::vector<vec3d>& pos, const std::vector<vec3d>& nrm) {
  std::string& s = out.s;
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
  // The exact size (or a piece's): appending would grow the string to
  // twice what it needs.
  s.reserve(std::min(s.size() + pos.size() * 4 * (3 + (vn ? 3 : 0) + (vt ? 2 : 0)) +
                         topo.face_sizes.size() * (wide_counts ? 4 : 1) + topo.face_indices.size() * 4,
                     std::size_t(5) << 20));
  for (std::size_t i = 0; i < pos.size(); ++i) {
    put_bytes(s, float(pos[i].x)); put_bytes(s, float(pos[i].y)); put_bytes(s, float(pos[i].z));
    if (vn) { put_bytes(s, float(nrm[i].x)); put_bytes(s, float(nrm[i].y)); put_bytes(s, float(nrm[i].z)); }
    if (vt) { put_bytes(s, float(topo.texcoords[i].x)); put_bytes(s, float(topo.texcoords[i].y)); }
    out.step();
  }
  std::size_t k = 0;
  for (const std::uint32_t size : topo.face_sizes) {
    if (wide_counts)
      put_bytes(s, std::uint32_t(size));
    else
      put_bytes(s, std::uint8_t(size));
    for (std::uint32_t j = 0; j < size; ++j, ++k) put_bytes(s, std::int32_t(topo.face_indices[k]));
    out.step();
  }
}

void encode_stl(byte_stream& out, const mesh& topo, const std::vector<vec3d>& pos) {
  std::string& s = out.s;
  const std::uint32_t triangles = std::uint32_t(triangle_count(topo));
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
    out.step();
  });
}

}  // namespace

void encode_mesh(byte_stream& out, mesh_format format, const mesh& topology, const std::vector<vec3d>& positions,
                 const std::vector<vec3d>& normals, number_format numbers) {
  text t{out, numbers};
  switch (format) {
    case mesh_format::obj: encode_obj(t, topology, positions, normals); break;
    case mesh_format::off: encode_off(t, topology, positions); break;
    case mesh_format::ply: encode_ply(out, topology, positions, normals); break;
    case mesh_format::stl: encode_stl(out, topology, positions); break;
    default: throw std::logic_error("encode_mesh: glTF goes through encode_gltf");
  }
  out.finish();
}

}  // namespace posetween::scene
