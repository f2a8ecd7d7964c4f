#include "match/parts.hpp"

#include <array>
#include <map>
#include <numeric>

namespace posetween::scene {
namespace {

/// Union-find over vertices, with path halving.
struct disjoint_sets {
  std::vector<std::uint32_t> up;
  explicit disjoint_sets(std::size_t n) : up(n) { std::iota(up.begin(), up.end(), 0u); }
  std::uint32_t find(std::uint32_t v) {
    while (up[v] != v) v = up[v] = up[up[v]];
    return v;
  }
  void join(std::uint32_t a, std::uint32_t b) {
    a = find(a), b = find(b);
    if (a != b) up[std::max(a, b)] = std::min(a, b);
  }
};

std::vector<part> components(const mesh& m, const std::string& name) {
  disjoint_sets sets(m.positions.size());
  // Vertices at the same position are one point of the surface (exporters
  // split them at hard edges and UV seams: a flat-shaded box has 24).
  std::map<std::array<double, 3>, std::uint32_t> at;
  for (std::uint32_t v = 0; v < m.positions.size(); ++v) {
    const auto& p = m.positions[v];
    const auto [it, added] = at.emplace(std::array<double, 3>{p.x, p.y, p.z}, v);
    if (!added) sets.join(it->second, v);
  }
  const auto offsets = face_offsets(m);
  for (std::size_t f = 0; f < m.face_sizes.size(); ++f)
    for (std::size_t k = offsets[f] + 1; k < offsets[f + 1]; ++k) sets.join(m.face_indices[offsets[f]], m.face_indices[k]);
  std::vector<part> parts;
  std::vector<std::int64_t> index(m.positions.size(), -1);  // root -> part
  for (std::uint32_t v = 0; v < m.positions.size(); ++v) {
    const std::uint32_t r = sets.find(v);
    if (index[r] < 0) {
      index[r] = std::int64_t(parts.size());
      parts.emplace_back();
      parts.back().name = name + " component " + std::to_string(parts.size() - 1);
    }
    parts[std::size_t(index[r])].vertices.push_back(v);
  }
  for (std::size_t f = 0; f < m.face_sizes.size(); ++f)
    if (m.face_sizes[f] > 0) parts[std::size_t(index[sets.find(m.face_indices[offsets[f]])])].faces.push_back(std::uint32_t(f));
  return parts;
}

}  // namespace

std::vector<part> parts_of(const scene_data& s, parts_mode mode, const std::string& name) {
  if (mode == parts_mode::components) return components(s.geometry, name);
  if (mode == parts_mode::automatic && s.parts.size() > 1) return s.parts;
  part whole = whole_part(s.geometry, s.parts.size() == 1 ? s.parts[0].name : name);
  return {whole};
}

}  // namespace posetween::scene

namespace posetween::scene {

mesh submesh(const mesh& m, const std::vector<std::uint32_t>& vertices, const std::vector<std::uint32_t>& faces) {
  mesh out;
  std::vector<std::uint32_t> local(m.positions.size(), std::uint32_t(-1));
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const std::uint32_t v = vertices[i];
    local[v] = std::uint32_t(i);
    out.positions.push_back(m.positions[v]);
    if (!m.normals.empty()) out.normals.push_back(m.normals[v]);
    if (!m.texcoords.empty()) out.texcoords.push_back(m.texcoords[v]);
  }
  const auto offsets = face_offsets(m);
  for (const std::uint32_t f : faces) {
    out.face_sizes.push_back(m.face_sizes[f]);
    for (std::size_t k = offsets[f]; k < offsets[f + 1]; ++k) {
      out.face_indices.push_back(local[m.face_indices[k]]);
      if (!m.corner_texcoords.empty()) out.corner_texcoords.push_back(m.corner_texcoords[k]);
    }
  }
  return out;
}

}  // namespace posetween::scene
