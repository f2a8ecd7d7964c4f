#include "plan/node_motion.hpp"

#include <cmath>
#include <map>
#include <set>

#include "common/console.hpp"

namespace posetween::scene {
namespace {

/// Rotation and translation of an affine matrix, and its scale; false if
/// it shears.
bool decompose(const glm::dmat4& m, posetween::rigidd& x, vec3d& scale) {
  glm::dmat3 a(m);
  for (int c = 0; c < 3; ++c) scale[c] = posetween::detail::norm(vec3d(a[c]));
  if (!(scale.x > 0 && scale.y > 0 && scale.z > 0) || glm::determinant(a) < 0) return false;
  const glm::dmat3 r(a[0] / scale.x, a[1] / scale.y, a[2] / scale.z);
  x.rotation = posetween::quatd::from_matrix(r);
  x.translation = vec3d(m[3]);
  const glm::dmat3 back = x.rotation.matrix();
  double err = 0;
  for (int c = 0; c < 3; ++c) err = std::max(err, posetween::detail::norm(vec3d(back[c] - r[c])));
  return err <= 1e-5;  // files store rotations in float: orthonormal to about 1e-7
}

/// A similarity (rotation times a uniform scale) to 1e-6?
bool similarity(const glm::dmat4& m) {
  posetween::rigidd x;
  vec3d s;
  return decompose(m, x, s) && std::abs(s.x - s.y) <= 1e-6 * s.x && std::abs(s.x - s.z) <= 1e-6 * s.x;
}

struct node_list {
  const std::vector<scene_node>& nodes;
};

std::optional<std::vector<std::size_t>> match_nodes(node_list a, node_list b) {
  if (a.nodes.size() != b.nodes.size()) return std::nullopt;
  std::map<std::string, std::size_t> index;
  std::set<std::string> names_a;
  for (const auto& n : a.nodes) names_a.insert(n.name);
  for (std::size_t i = 0; i < b.nodes.size(); ++i) index[b.nodes[i].name] = i;
  std::vector<std::size_t> order(a.nodes.size());
  const bool by_name = names_a.size() == a.nodes.size() && index.size() == b.nodes.size();
  for (std::size_t i = 0; i < a.nodes.size(); ++i) {
    if (!by_name) order[i] = i;
    else if (index.count(a.nodes[i].name)) order[i] = index[a.nodes[i].name];
    else return std::nullopt;
  }
  for (std::size_t i = 0; i < a.nodes.size(); ++i) {
    const auto& na = a.nodes[i];
    const auto& nb = b.nodes[order[i]];
    const int pa = na.parent, pb = nb.parent;
    if ((pa < 0) != (pb < 0) || (pa >= 0 && order[std::size_t(pa)] != std::size_t(pb)) || (na.mesh < 0) != (nb.mesh < 0))
      return std::nullopt;
  }
  return order;
}

}  // namespace

std::optional<std::vector<std::vector<scene_node>>> shared_hierarchy(
    const std::vector<scene_node>& start, const std::vector<std::vector<scene_node>>& keys) {
  if (start.empty()) return std::nullopt;
  for (const auto& n : start)
    if (!similarity(n.world)) return std::nullopt;
  std::vector<std::vector<scene_node>> out{start};
  for (const auto& k : keys) {
    const auto order = match_nodes({start}, {k});
    if (!order) return std::nullopt;
    std::vector<scene_node> nodes;
    for (const std::size_t i : *order) nodes.push_back(k[i]);
    out.push_back(std::move(nodes));
  }
  return out;
}

node_tracks::node_tracks(const std::vector<std::vector<scene_node>>& nodes, const std::vector<std::string>& paths,
                         const std::vector<double>& times, const std::vector<part>& parts,
                         const std::vector<vec3d>& geometry, const posetween::path_options<double>& base) {
  const std::size_t count = nodes[0].size();
  tracks_.resize(count);
  // The START geometry each node carries: its mesh's and its descendants'.
  std::vector<vec3d> sum(count, vec3d(0));
  std::vector<double> weight(count, 0);
  for (const part& p : parts)
    for (int n = p.node; n >= 0; n = nodes[0][std::size_t(n)].parent)
      for (const std::uint32_t v : p.vertices) {
        sum[std::size_t(n)] += geometry[v];
        weight[std::size_t(n)] += 1;
      }
  for (std::size_t n = 0; n < count; ++n) {
    track& t = tracks_[n];
    const scene_node& a = nodes[0][n];
    t.parent = a.parent;
    t.local0 = a.local;
    t.world0 = a.world;
    posetween::rigidd ra;
    vec3d sa;
    decompose(a.local, ra, sa);
    for (std::size_t j = 0; j < nodes.size(); ++j) {
      posetween::rigidd rb;
      vec3d sb;
      const glm::dmat4 m = nodes[j][n].local * glm::inverse(a.local);
      if (!decompose(nodes[j][n].local, rb, sb) || posetween::detail::norm(sb - sa) > 1e-6 * posetween::detail::norm(sa))
        throw run_error(paths[j] + ": node '" + nodes[j][n].name + "' changes its scale from " + paths[0] +
                        "'s: not a rigid motion");
      posetween::rigidd x;
      vec3d unit;
      decompose(m, x, unit);
      if (j == 0) x = posetween::rigidd::identity();
      t.still = t.still && nodes[j][n].local == a.local;
      t.keys.push_back(x);
    }
    if (t.still) continue;
    const vec3d centre = weight[n] > 0 ? sum[n] / weight[n] : vec3d(a.world[3]);
    const glm::dmat4 parent0 = a.parent >= 0 ? nodes[0][std::size_t(a.parent)].world : glm::dmat4(1.0);
    posetween::path_options<double> o = base;
    o.pivot = vec3d(glm::inverse(parent0) * glm::dvec4(centre, 1.0));
    t.path = posetween::make_path(t.keys, times, o);
    if (!t.path)
      throw run_error(paths.front() + " ... " + paths.back() + ": node '" + a.name + "': cannot build its path: " +
                      posetween::to_string(t.path.status()));
  }
}

glm::dmat4 node_tracks::world(std::size_t n, double t) const {
  const track& tr = tracks_[n];
  const glm::dmat4 parent = tr.parent >= 0 ? world(std::size_t(tr.parent), t) : glm::dmat4(1.0);
  const glm::dmat4 local = tr.still ? tr.local0 : tr.path.at(t).matrix() * tr.local0;
  return parent * local;
}

posetween::rigidd node_tracks::world_motion(std::size_t n, double t) const {
  const track& tr = tracks_[n];
  if (tr.parent < 0) return tr.still ? posetween::rigidd::identity() : tr.path.at(t);  // W(t) W0^-1 = M(t) L0 L0^-1
  posetween::rigidd x;
  vec3d s;
  decompose(world(n, t) * glm::inverse(tracks_[n].world0), x, s);
  return x;
}

posetween::rigidd node_tracks::key_motion(std::size_t n, std::size_t j) const {
  glm::dmat4 w = glm::dmat4(1.0);
  std::vector<std::size_t> chain;
  for (int m = int(n); m >= 0; m = tracks_[std::size_t(m)].parent) chain.push_back(std::size_t(m));
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) w = w * tracks_[*it].keys[j].matrix() * tracks_[*it].local0;
  posetween::rigidd x;
  vec3d s;
  decompose(w * glm::inverse(tracks_[n].world0), x, s);
  return x;
}

}  // namespace posetween::scene
