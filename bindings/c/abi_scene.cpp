// The C ABI's scenes and matching: pt_scene_* (a file into arrays, arrays
// into a scene) and pt_match_*.

#include "internal.hpp"

#include <cmath>
#include <limits>
#include <memory>

#include <posetween/scene/match.hpp>
#include <posetween/scene/options.hpp>
#include <posetween/scene/read.hpp>

#include "abi_scene.hpp"

struct pt_match {
  posetween::scene::vertex_match m;
  std::string json;
};

namespace {

using namespace pt_abi;
namespace ps = posetween::scene;

/// The part of each glTF node's nearest ancestor that holds a part, per part.
std::vector<std::int64_t> parent_parts(const ps::scene_data& s) {
  std::vector<std::int64_t> part_of_node(s.nodes.size(), -1), out(s.parts.size(), -1);
  for (std::size_t p = 0; p < s.parts.size(); ++p)
    if (s.parts[p].node >= 0 && std::size_t(s.parts[p].node) < s.nodes.size()) part_of_node[std::size_t(s.parts[p].node)] = std::int64_t(p);
  for (std::size_t p = 0; p < s.parts.size(); ++p) {
    int n = s.parts[p].node;
    for (std::size_t steps = 0; n >= 0 && std::size_t(n) < s.nodes.size() && steps <= s.nodes.size(); ++steps) {
      n = s.nodes[std::size_t(n)].parent;
      if (n >= 0 && std::size_t(n) < s.nodes.size() && part_of_node[std::size_t(n)] >= 0) {
        out[p] = part_of_node[std::size_t(n)];
        break;
      }
    }
  }
  return out;
}

std::vector<std::uint32_t> indices_below(const std::uint32_t* v, std::size_t n, std::uint64_t bound, const std::string& name) {
  if (n) need(v, name.c_str());
  for (std::size_t i = 0; i < n; ++i)
    if (v[i] >= bound)
      bad(name, "index " + std::to_string(v[i]) + (bound ? " is outside 0.." + std::to_string(bound - 1) : " but there is none"));
  return std::vector<std::uint32_t>(v, v + n);
}

const pt_scene& scene_arg(const pt_scene* s) {
  need(s, "scene");
  return *s;
}

}  // namespace

extern "C" {

int pt_scene_read(const char* path, pt_scene** out) {
  return guarded([&] {
    need(path, "path"), need(out, "out");
    *out = nullptr;
    auto s = std::make_unique<pt_scene>();
    s->s = ps::read_scene(path);
    s->parents = parent_parts(s->s);
    s->name = path;
    s->json = "{\"warnings\": " + json_strings(s->s.warnings) + "}";
    *out = s.release();
  });
}

int pt_scene_new(const double* vertices, size_t v, const uint32_t* face_sizes, size_t f, const uint32_t* face_indices,
                 size_t corners, const char* name, pt_scene** out) {
  return guarded([&] {
    need(out, "out");
    *out = nullptr;
    auto s = std::make_unique<pt_scene>();
    s->name = text_or(name, "scene");
    s->s.geometry.positions = finite_points(vertices, v, s->name + ".vertices");
    s->s.geometry.face_sizes = indices_below(face_sizes, f, std::numeric_limits<std::uint32_t>::max(), s->name + ".face_sizes");
    s->s.geometry.face_indices = indices_below(face_indices, corners, v, s->name + ".face_indices");
    std::size_t sum = 0;
    for (const std::uint32_t k : s->s.geometry.face_sizes) sum += k;
    if (sum != corners)
      bad(s->name + ".face_indices", std::to_string(corners) + " corners, but face_sizes adds up to " + std::to_string(sum));
    s->json = "{\"warnings\": []}";
    *out = s.release();
  });
}

int pt_scene_add_part(pt_scene* scene, const char* name, const uint32_t* vertices, size_t nv, const uint32_t* faces,
                      size_t nf, int64_t parent) {
  return guarded([&] {
    need(scene, "scene"), need(name, "name");
    ps::part p;
    p.name = name;
    p.vertices = indices_below(vertices, nv, scene->s.geometry.positions.size(), scene->name + ".parts");
    p.faces = indices_below(faces, nf, scene->s.geometry.face_sizes.size(), scene->name + ".parts");
    if (parent < -1 || parent >= std::int64_t(scene->s.parts.size()))
      bad(scene->name + ".parts", "parent " + std::to_string(parent) + " is not an earlier part (or -1)");
    scene->s.parts.push_back(std::move(p));
    scene->parents.push_back(parent);
  });
}

int pt_scene_get_sizes(const pt_scene* scene, pt_scene_sizes* sizes) {
  return guarded([&] {
    const ps::mesh& g = scene_arg(scene).s.geometry;
    need(sizes, "sizes");
    *sizes = {g.positions.size(), g.face_sizes.size(), g.face_indices.size(), g.normals.size(), g.texcoords.size(),
              scene->s.parts.size()};
  });
}

int pt_scene_get_arrays(const pt_scene* scene, double* vertices, uint32_t* face_sizes, uint32_t* face_indices,
                        double* normals, double* texcoords) {
  return guarded([&] {
    const ps::mesh& g = scene_arg(scene).s.geometry;
    if (vertices)
      for (std::size_t i = 0; i < g.positions.size(); ++i)
        for (int k = 0; k < 3; ++k) vertices[3 * i + std::size_t(k)] = g.positions[i][k];
    if (face_sizes) std::copy(g.face_sizes.begin(), g.face_sizes.end(), face_sizes);
    if (face_indices) std::copy(g.face_indices.begin(), g.face_indices.end(), face_indices);
    if (normals)
      for (std::size_t i = 0; i < g.normals.size(); ++i)
        for (int k = 0; k < 3; ++k) normals[3 * i + std::size_t(k)] = g.normals[i][k];
    if (texcoords)
      for (std::size_t i = 0; i < g.texcoords.size(); ++i)
        for (int k = 0; k < 2; ++k) texcoords[2 * i + std::size_t(k)] = g.texcoords[i][k];
  });
}

int pt_scene_get_part(const pt_scene* scene, size_t i, const char** name, uint64_t* vertex_count, uint64_t* face_count,
                      int64_t* parent) {
  return guarded([&] {
    const pt_scene& s = scene_arg(scene);
    if (i >= s.s.parts.size()) bad("i", std::to_string(i) + " is past the " + std::to_string(s.s.parts.size()) + " parts");
    const ps::part& p = s.s.parts[i];
    if (name) *name = p.name.c_str();
    if (vertex_count) *vertex_count = p.vertices.size();
    if (face_count) *face_count = p.faces.size();
    if (parent) *parent = i < s.parents.size() ? s.parents[i] : -1;
  });
}

int pt_scene_get_part_indices(const pt_scene* scene, size_t i, uint32_t* vertices, uint32_t* faces) {
  return guarded([&] {
    const pt_scene& s = scene_arg(scene);
    if (i >= s.s.parts.size()) bad("i", std::to_string(i) + " is past the " + std::to_string(s.s.parts.size()) + " parts");
    const ps::part& p = s.s.parts[i];
    if (vertices) std::copy(p.vertices.begin(), p.vertices.end(), vertices);
    if (faces) std::copy(p.faces.begin(), p.faces.end(), faces);
  });
}

const char* pt_scene_json(const pt_scene* scene) { return scene ? scene->json.c_str() : "{}"; }

void pt_scene_free(pt_scene* scene) { delete scene; }

int pt_match_new(const double* source, size_t n, const double* target, size_t m, double tolerance, const char* symmetry,
                 pt_match** out) {
  return guarded([&] {
    need(out, "out");
    *out = nullptr;
    if (std::isnan(tolerance) || std::isinf(tolerance)) bad("tolerance", "must be a number >= 0");
    ps::mesh a, b;
    a.positions = finite_points(source, n, "source");
    b.positions = finite_points(target, m, "target");
    const ps::symmetry_rule rule = ps::parse_symmetry(text_or(symmetry, "error"));
    auto r = std::make_unique<pt_match>();
    r->m = ps::match_vertices(a, b, tolerance < 0 ? 1e-4 : tolerance, rule, "source", "target");
    r->json = "{\"warnings\": " + json_strings(r->m.warnings) + ", \"notes\": " + json_strings(r->m.notes) + "}";
    *out = r.release();
  });
}

int pt_match_get(const pt_match* match, pt_match_info* info) {
  return guarded([&] {
    need(match, "match"), need(info, "info");
    const ps::vertex_match& m = match->m;
    write_matrix(m.transform, 1.0, info->transform);
    info->rms = m.rms, info->max_error = m.max_error;
    info->symmetries = m.symmetries;
    info->has_order = m.partner.empty() ? 0 : 1;
    info->reserved = 0;
  });
}

int pt_match_order(const pt_match* match, int64_t* order) {
  return guarded([&] {
    need(match, "match"), need(order, "order");
    if (match->m.partner.empty()) throw status_error(PT_BAD_ARGUMENT, "order: none (registered by surface: has_order is 0)");
    std::copy(match->m.partner.begin(), match->m.partner.end(), order);
  });
}

int pt_match_positions(const pt_match* match, double* positions) {
  return guarded([&] {
    need(match, "match"), need(positions, "positions");
    const auto& p = match->m.positions;
    for (std::size_t i = 0; i < p.size(); ++i)
      for (int k = 0; k < 3; ++k) positions[3 * i + std::size_t(k)] = p[i][k];
  });
}

const char* pt_match_json(const pt_match* match) { return match ? match->json.c_str() : "{}"; }

void pt_match_free(pt_match* match) { delete match; }

}  // extern "C"
