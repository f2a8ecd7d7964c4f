#include "match/nearest.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <optional>

#include <posetween/fit.hpp>

#include "match/assignment.hpp"

namespace posetween::scene {
namespace {

/// One part as the pairing sees it.
struct body {
  std::vector<vec3d> points;  // its vertices, in its own order
  vec3d centre{0};            // their centroid (the travel is between centroids)
  double radius = 0;          // rms distance from the centroid: a lower bound of any fit's rms is |r1 - r2|
  std::size_t cluster = 0;
  double to_leader = 0;       // rms of the fit to its cluster's first part
};

struct cluster {
  std::size_t leader;  // the body every member was fitted to
  double radius;       // the leader's
  double reach = 0;    // the largest to_leader of a member
  bool rows = false;   // whether it has START members
  std::vector<std::uint32_t> columns;  // members from the pose (their index among the pose's parts)
  /// Clusters whose pose members may pair with this cluster's START
  /// members: (cluster, every pair allowed) or (cluster, decide each pair).
  std::vector<std::pair<std::size_t, bool>> partners;
};

/// The travel between two centroids: the plain square root where the sum of
/// squares neither overflows nor underflows (three divisions fewer than
/// detail::norm, which the tree's queries spent a third of their time in),
/// detail::norm's scaled one otherwise. Both cheapest() and row() cost a
/// pair with it, so the solver sees one cost per pair.
double travel(const vec3d& a, const vec3d& b) {
  const vec3d d = a - b;
  const double s = d.x * d.x + d.y * d.y + d.z * d.z;
  return s > 1e-290 && s < 1e290 ? std::sqrt(s) : posetween::detail::norm(d);
}

body make_body(const mesh& m, const part& p) {
  body b;
  b.points.reserve(p.vertices.size());
  for (const std::uint32_t v : p.vertices) b.points.push_back(m.positions[v]);
  for (const auto& x : b.points) b.centre += x;
  if (!b.points.empty()) b.centre /= double(b.points.size());
  double s = 0;
  for (const auto& x : b.points) s += posetween::detail::dot(x - b.centre, x - b.centre);
  b.radius = b.points.empty() ? 0 : std::sqrt(s / double(b.points.size()));
  return b;
}

/// The box of points[items[b, e)].
void bounds(const std::vector<std::uint32_t>& items, std::size_t b, std::size_t e, const std::vector<vec3d>& points,
            vec3d& lo, vec3d& hi) {
  lo = hi = points[items[b]];
  for (std::size_t i = b; i < e; ++i)
    for (int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], points[items[i]][c]), hi[c] = std::max(hi[c], points[items[i]][c]);
}

/// Orders items[b, e) about its middle along the longest side of their box
/// [lo, hi] (the k-d trees' split): returns the middle.
std::size_t halve(std::vector<std::uint32_t>& items, std::size_t b, std::size_t e, const std::vector<vec3d>& points,
                  const vec3d& lo, const vec3d& hi) {
  int axis = 0;
  for (int c = 1; c < 3; ++c)
    if (hi[c] - lo[c] > hi[axis] - lo[axis]) axis = c;
  const std::size_t m = b + (e - b) / 2;
  std::nth_element(items.begin() + long(b), items.begin() + long(m), items.begin() + long(e),
                   [&](std::uint32_t p, std::uint32_t q) { return points[p][axis] < points[q][axis]; });
  return m;
}

/// Columns (the pose's centroids) in a k-d tree whose nodes know the
/// largest v of their columns, so that the columns of least
/// distance - v[j] are found by branch and bound: a node's bound is the
/// distance to its box minus that largest v, or a plane's (bound()). v only
/// decreases, so a stale largest v is still a bound; lowered() keeps it
/// tight.
class column_tree {
 public:
  struct found {
    double key;  // distance - v
    assignment_edge edge;
    bool operator<(const found& o) const { return key < o.key; }
  };

  /// The tree over `columns`, whose centroids are points[j]; slot_of[j]
  /// becomes column j's place in the tree's order, tree_of[j] `tree`.
  void build(std::vector<std::uint32_t> columns, const std::vector<vec3d>& points, std::vector<std::uint32_t>& slot_of,
             std::uint32_t tree, std::vector<std::uint32_t>& tree_of) {
    items_ = std::move(columns);
    nodes_.clear();
    if (items_.empty()) return;
    nodes_.reserve(4 * items_.size() / leaf_size + 2);
    nodes_.emplace_back();
    leaf_.assign(items_.size(), 0);
    make(0, 0, items_.size(), none, points);
    at_.clear();
    for (std::size_t e = 0; e < items_.size(); ++e)
      tree_of[items_[e]] = tree, slot_of[items_[e]] = std::uint32_t(e), at_.push_back(points[items_[e]]);
    px_.clear(), py_.clear(), pz_.clear();
    for (const vec3d& p : at_) px_.push_back(p.x), py_.push_back(p.y), pz_.push_back(p.z);
    v_.assign(items_.size(), 0);  // v starts at 0
  }

  /// One search: from point `at`, the columns of least key into `best` (a
  /// max-heap holding at most `limit`), where those whose `seen` entry is
  /// `stamp` are already.
  struct query {
    vec3d at;
    std::size_t limit;
    std::vector<found>& best;
    const std::vector<std::uint32_t>& seen;
    std::uint32_t stamp;
    double threshold() const { return best.size() < limit ? std::numeric_limits<double>::infinity() : best.front().key; }
  };

  void search(query& q) const {
    if (!nodes_.empty()) visit(0, q);
  }

  /// Aims the plane bounds: `from[e]` is the point of the row paired with
  /// the column in slot e (NaN if none). A node's aim is the mean direction
  /// of its columns from their rows (v's gradient at the optimum, where v
  /// grows by the travel along each pair), its top the largest v - aim .
  /// (y - centre) of its points.
  void aim(const std::vector<vec3d>& from) {
    std::vector<vec3d> sum(nodes_.size(), vec3d(0));
    for (std::size_t k = nodes_.size(); k-- > 0;) {  // children after parents
      node& x = nodes_[k];
      if (x.left == none) {
        for (std::size_t e = x.begin; e < x.end; ++e) {
          const vec3d d = at_[e] - from[e];
          const double len = travel(at_[e], from[e]);
          if (len > 0 && std::isfinite(len)) sum[k] += d / len;
        }
      } else {
        sum[k] = sum[x.left] + sum[x.left + 1];
      }
      const double len = posetween::detail::norm(sum[k]);
      if (len > 0) x.aim = sum[k] / len;  // else (no column paired) the last aim, still a bound
      x.top = top_of(x);
    }
  }

  /// Every column's v from `v` (by column): the copies, every node's
  /// largest v and top.
  void priced(const std::vector<double>& v) {
    for (std::size_t e = 0; e < items_.size(); ++e) v_[e] = v[items_[e]];
    for (std::size_t k = nodes_.size(); k-- > 0;) {  // children after parents
      node& x = nodes_[k];
      x.vmax = vmax_of(x);
      x.top = top_of(x);
    }
  }

  /// The column in `slot` has a lower v now: its copy, and the largest v
  /// on the path from its leaf up (its leaf's top too; the others' stay
  /// bounds, as v only decreases).
  void lowered(std::uint32_t slot, double v) {
    v_[slot] = v;
    nodes_[leaf_[slot]].top = top_of(nodes_[leaf_[slot]]);
    for (std::uint32_t k = leaf_[slot]; k != none; k = nodes_[k].parent) {
      node& x = nodes_[k];
      const double m = vmax_of(x);
      if (m == x.vmax) break;
      x.vmax = m;
    }
  }

 private:
  static constexpr std::size_t leaf_size = 16;
  static constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
  struct node {
    vec3d lo, hi;
    std::size_t begin, end;
    std::uint32_t left, parent;  // children at left and left + 1
    double vmax;
    // The plane bound: the box's centre, the largest distance of a point
    // from it, an aim (a vector of length at most 1) and the largest
    // v - aim . (y - centre) of its points y.
    vec3d centre{0}, aim{0};
    double radius = 0, top = 0;
  };

  /// Fills node k (already allocated) over items_[b, e).
  void make(std::uint32_t k, std::size_t b, std::size_t e, std::uint32_t parent, const std::vector<vec3d>& points) {
    node x{points[items_[b]], points[items_[b]], b, e, none, parent, 0};  // v starts at 0
    bounds(items_, b, e, points, x.lo, x.hi);
    x.centre = (x.lo + x.hi) * 0.5;
    for (std::size_t i = b; i < e; ++i) x.radius = std::max(x.radius, travel(points[items_[i]], x.centre));
    if (e - b <= leaf_size) {
      nodes_[k] = x;
      for (std::size_t i = b; i < e; ++i) leaf_[i] = k;
      return;
    }
    const std::size_t m = halve(items_, b, e, points, x.lo, x.hi);
    x.left = std::uint32_t(nodes_.size());
    nodes_[k] = x;
    nodes_.emplace_back();
    nodes_.emplace_back();
    make(x.left, b, m, k, points);
    make(x.left + 1, m, e, k, points);
  }

  double box_distance(const node& x, const vec3d& a) const {
    double s = 0;
    for (int c = 0; c < 3; ++c) {
      const double d = std::max({x.lo[c] - a[c], 0.0, a[c] - x.hi[c]});
      s += d * d;
    }
    return std::sqrt(s);
  }

  /// A lower bound of |y - a| - v over node x's points y: the box's (its
  /// distance less the largest v), and where that does not reach `limit`,
  /// the larger of it and the plane's. With u the direction from a to the
  /// centre c, |y - a| >= u . (y - a) = |c - a| + aim . (y - c) + (u - aim)
  /// . (y - c), so |y - a| - v >= |c - a| - top - |u - aim| radius: near the
  /// least key itself when the aim is v's gradient and a lies behind the
  /// node along it, as the rows whose best columns the node holds do (v
  /// grows along their paths at unit rate), where the box's bound is short
  /// by about the node's size (v varies by that much across it). On
  /// bench/parts_bench.py's 16,384 boxes: half the nodes and points.
  double bound(const node& x, const vec3d& a, double limit) const {
    const double box = box_distance(x, a) - x.vmax;
    if (!(box < limit)) return box;
    const vec3d ca = x.centre - a;
    const double dd = posetween::detail::dot(ca, ca);
    if (!(dd > 0 && dd < 1e290)) return box;
    const double dist = std::sqrt(dd);
    const double off = std::sqrt(std::max(0.0, 1 - 2 * posetween::detail::dot(x.aim, ca) / dist +
                                                   posetween::detail::dot(x.aim, x.aim)));
    // Less a margin far above the rounding of the terms.
    const double slack = 1e-12 * (dist + x.radius + std::abs(x.top));
    return std::max(box, dist - x.top - off * x.radius - slack);
  }

  /// The largest v of node x's points (from its children's).
  double vmax_of(const node& x) const {
    double m = -std::numeric_limits<double>::infinity();
    if (x.left == none)
      for (std::size_t e = x.begin; e < x.end; ++e) m = std::max(m, v_[e]);
    else
      m = std::max(nodes_[x.left].vmax, nodes_[x.left + 1].vmax);
    return m;
  }

  /// The largest v - aim . (y - centre) of node x's points.
  double top_of(const node& x) const {
    double m = -std::numeric_limits<double>::infinity();
    for (std::size_t e = x.begin; e < x.end; ++e) m = std::max(m, v_[e] - posetween::detail::dot(x.aim, at_[e] - x.centre));
    return m;
  }

  void visit(std::uint32_t k, query& q) const {
    const node& x = nodes_[k];
    const vec3d& a = q.at;
    std::vector<found>& best = q.best;
    if (x.left == none) {
      // A point no nearer than the least key so far allows (plus a margin
      // for rounding) is passed over on its squared distance, with no
      // square root: the whole leaf at once, in a loop the compiler
      // vectorises, then the few that pass.
      const double thr = q.threshold();
      const std::size_t count = x.end - x.begin;
      const double *px = px_.data() + x.begin, *py = py_.data() + x.begin, *pz = pz_.data() + x.begin,
                   *pv = v_.data() + x.begin;
      std::array<char, leaf_size> pass;
      for (std::size_t e = 0; e < count; ++e) {
        const double dx = px[e] - a.x, dy = py[e] - a.y, dz = pz[e] - a.z;
        const double room = thr + pv[e], s = dx * dx + dy * dy + dz * dz;
        // (A sum of squares that overflows goes to travel(), which scales.)
        pass[e] = (room > 0) & ((s < room * room * (1 + 1e-12)) | !(s < std::numeric_limits<double>::infinity()));
      }
      for (std::size_t e = x.begin; e < x.end; ++e) {
        if (!pass[e - x.begin] || q.seen[items_[e]] == q.stamp) continue;
        const std::uint32_t j = items_[e];
        const double cost = travel(at_[e], a);
        const double key = cost - v_[e];
        if (best.size() < q.limit) {
          best.push_back({key, {j, cost}});
          std::push_heap(best.begin(), best.end());
        } else if (key < best.front().key) {
          std::pop_heap(best.begin(), best.end());
          best.back() = {key, {j, cost}};
          std::push_heap(best.begin(), best.end());
        }
      }
      return;
    }
    const node &l = nodes_[x.left], &r = nodes_[x.left + 1];
    const double thr = q.threshold();
    const double bl = bound(l, a, thr), br = bound(r, a, thr);
    const std::uint32_t first = bl <= br ? x.left : x.left + 1;
    const double b1 = std::min(bl, br), b2 = std::max(bl, br);
    if (b1 < q.threshold()) visit(first, q);
    if (b2 < q.threshold()) visit(first == x.left ? x.left + 1 : x.left, q);
  }

  std::vector<std::uint32_t> items_;
  // In the leaves' order (no indirection in the queries): points[items_[e]],
  // its v (a copy of the solver's), its leaf.
  std::vector<vec3d> at_;
  std::vector<double> px_, py_, pz_;  // at_'s coordinates apart (the leaves' vector loop)
  std::vector<double> v_;
  std::vector<std::uint32_t> leaf_;
  std::vector<node> nodes_;
};

/// A row's k columns of least travel - v over some column trees, as
/// assignment_costs::cheapest answers: the search starts from the row's
/// last candidates and the column after them at their keys now (v has only
/// decreased since), a bound near the answer from the first node on.
class column_search {
 public:
  explicit column_search(const std::vector<vec3d>& centres)
      : centres_(centres), seen_(centres.size(), 0), after_(centres.size(), std::uint32_t(-1)) {}

  /// `trees(q)` runs q over the trees holding the row's columns.
  template <class Trees>
  double cheapest(std::size_t i, const vec3d& at, const std::vector<double>& v, std::size_t k,
                  std::vector<assignment_edge>& out, Trees&& trees) const {
    const std::size_t n = centres_.size();
    found_.clear();
    if (++stamp_ == 0) std::fill(seen_.begin(), seen_.end(), 0), stamp_ = 1;
    auto seed = [&](std::uint32_t j) {
      if (j >= n || seen_[j] == stamp_ || found_.size() > k) return;
      seen_[j] = stamp_;
      const double cost = travel(centres_[j], at);
      found_.push_back({cost - v[j], {j, cost}});
    };
    for (const auto& e : out) seed(e.column);
    seed(after_[i]);
    std::make_heap(found_.begin(), found_.end());
    column_tree::query q{at, k + 1, found_, seen_, stamp_};
    trees(q);
    double rest = std::numeric_limits<double>::infinity();
    after_[i] = std::uint32_t(-1);
    if (found_.size() > k) {
      std::pop_heap(found_.begin(), found_.end());
      rest = found_.back().key;
      after_[i] = found_.back().edge.column;
      found_.pop_back();
    }
    out.clear();
    for (const auto& f : found_) out.push_back(f.edge);
    return rest;
  }

 private:
  const std::vector<vec3d>& centres_;
  mutable std::vector<column_tree::found> found_;
  mutable std::vector<std::uint32_t> seen_, after_;  // a search's seeds (by stamp_), each row's column after its candidates
  mutable std::uint32_t stamp_ = 0;
};

/// Points paired with points, every pair allowed, at the travel between
/// them: one column tree.
class point_costs final : public assignment_costs {
 public:
  point_costs(const std::vector<vec3d>& rows, const std::vector<vec3d>& columns)
      : rows_(rows), columns_(columns), search_(columns), slot_of_(columns.size()), tree_of_(columns.size()) {
    std::vector<std::uint32_t> all(columns.size());
    for (std::size_t j = 0; j < all.size(); ++j) all[j] = std::uint32_t(j);
    tree_.build(std::move(all), columns, slot_of_, 0, tree_of_);
    vec3d lo = columns.empty() ? vec3d(0) : columns[0], hi = lo;
    for (const auto* side : {&rows, &columns})
      for (const vec3d& p : *side)
        for (int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], p[c]), hi[c] = std::max(hi[c], p[c]);
    largest_ = posetween::detail::norm(hi - lo);
  }

  double largest(std::size_t /*n*/) const override { return largest_; }
  double cheapest(std::size_t i, const std::vector<double>& v, std::size_t k,
                  std::vector<assignment_edge>& out) const override {
    return search_.cheapest(i, rows_[i], v, k, out, [&](column_tree::query& q) { tree_.search(q); });
  }
  void lowered(std::uint32_t j, const std::vector<double>& v) const override { tree_.lowered(slot_of_[j], v[j]); }
  void priced(const std::vector<double>& v) const override { tree_.priced(v); }
  void paired(const std::vector<std::uint32_t>& column_of) const override {
    std::vector<vec3d> from(columns_.size(), vec3d(std::numeric_limits<double>::quiet_NaN()));
    for (std::size_t i = 0; i < rows_.size(); ++i)
      if (column_of[i] < columns_.size()) from[slot_of_[column_of[i]]] = rows_[i];
    tree_.aim(from);
  }
  /// Aims the tree's plane bounds along each column's expected direction of
  /// travel (zero where none).
  void aim(const std::vector<vec3d>& direction) const {
    std::vector<vec3d> from(columns_.size(), vec3d(std::numeric_limits<double>::quiet_NaN()));
    for (std::size_t j = 0; j < columns_.size(); ++j)
      if (posetween::detail::dot(direction[j], direction[j]) > 0) from[slot_of_[j]] = columns_[j] - direction[j];
    tree_.aim(from);
  }

  void row(std::size_t i, std::vector<assignment_edge>& out) const override {
    out.clear();
    for (std::size_t j = 0; j < columns_.size(); ++j) out.push_back({std::uint32_t(j), travel(columns_[j], rows_[i])});
  }

 private:
  const std::vector<vec3d>& rows_;
  const std::vector<vec3d>& columns_;
  column_search search_;
  mutable column_tree tree_;
  std::vector<std::uint32_t> slot_of_, tree_of_;
  double largest_ = 0;
};

/// Splits items[b, e) into groups of at most 4 neighbours (halved as the
/// k-d trees are): each point's group, each group's centroid.
void split(std::vector<std::uint32_t>& items, std::size_t b, std::size_t e, const std::vector<vec3d>& points,
           std::vector<std::uint32_t>& group_of, std::vector<vec3d>& centres) {
  if (e - b <= 4) {
    vec3d c(0);
    for (std::size_t k = b; k < e; ++k) c += points[items[k]], group_of[items[k]] = std::uint32_t(centres.size());
    centres.push_back(c / double(e - b));
    return;
  }
  vec3d lo, hi;
  bounds(items, b, e, points, lo, hi);
  const std::size_t m = halve(items, b, e, points, lo, hi);
  split(items, b, m, points, group_of, centres);
  split(items, m, e, points, group_of, centres);
}

/// The points in groups of at most 4 neighbours; the number of groups and
/// their sizes depend on the number of points only.
void group(const std::vector<vec3d>& points, std::vector<std::uint32_t>& group_of, std::vector<vec3d>& centres) {
  std::vector<std::uint32_t> items(points.size());
  for (std::size_t i = 0; i < items.size(); ++i) items[i] = std::uint32_t(i);
  group_of.assign(points.size(), 0);
  centres.clear();
  if (!points.empty()) split(items, 0, items.size(), points, group_of, centres);
}

/// The cheapest pairing of `rows` with `columns` (as many) at the travel
/// between them, and its column duals. Above 256 points, the auction starts
/// from the prices of the same problem over groups of 4 neighbours on each
/// side (solved the same way, each group as its centroid): a column's
/// price is its group's plus its offset from the group's centroid along
/// the direction the group travels (the gradient of an optimum's prices,
/// which grow at unit rate along each pair's path), and the first epsilon
/// a tenth of the mean offset, where from zero prices it is an eighth of
/// the scene. The prices of nearby columns then agree about as they will
/// at the optimum, and the auction's costly first phases (each bid asks
/// the tree again) are gone: on bench/parts_bench.py's 16,384 boxes, one
/// pose 2.2x to 2.8x faster. The exact stage still proves the optimum.
std::vector<std::size_t> pair_points(const std::vector<vec3d>& rows, const std::vector<vec3d>& columns,
                                     assignment_prices& prices) {
  const std::size_t n = rows.size();
  prices.v.clear();
  const point_costs costs(rows, columns);
  if (n > 256) {
    std::vector<std::uint32_t> row_group, column_group;
    std::vector<vec3d> row_centres, column_centres;
    group(rows, row_group, row_centres);
    group(columns, column_group, column_centres);
    assignment_prices coarse;
    const auto pairs = pair_points(row_centres, column_centres, coarse);
    if (!pairs.empty()) {
      std::vector<vec3d> aim(column_centres.size(), vec3d(0));
      for (std::size_t g = 0; g < pairs.size(); ++g) {
        const vec3d d = column_centres[pairs[g]] - row_centres[g];
        const double len = travel(column_centres[pairs[g]], row_centres[g]);
        if (len > 0 && std::isfinite(len)) aim[pairs[g]] = d / len;
      }
      prices.v.resize(n);
      std::vector<vec3d> direction(n);
      double spread = 0;  // the mean distance of a column from its group's centroid
      for (std::size_t j = 0; j < n; ++j) {
        const std::uint32_t g = column_group[j];
        prices.v[j] = coarse.v[g] + posetween::detail::dot(aim[g], columns[j] - column_centres[g]);
        direction[j] = aim[g];
        spread += travel(columns[j], column_centres[g]) / double(n);
      }
      // A tenth of that (measured on bench/parts_bench.py's 16,384 boxes,
      // both poses: a third or a hundredth of it cost up to 1.5x more).
      prices.epsilon = spread / 10;
      costs.aim(direction);
    }
  }
  return solve_assignment(costs, n, 16, &prices);
}

/// The pairing's inputs: both sides' bodies (START's first), their clusters.
class shapes final : public assignment_costs {
 public:
  shapes(const scene_parts& a, const scene_parts& b, double tolerance, nearest_stats& stats)
      : n_(a.parts.size()), tolerance_(tolerance), stats_(stats) {
    // Classes of the same faces (the vertex count first).
    const auto oa = face_offsets(a.geometry.geometry), ob = face_offsets(b.geometry.geometry);
    std::map<std::vector<std::uint32_t>, std::size_t> classes;
    std::vector<std::size_t> class_of(2 * n_);
    for (std::size_t k = 0; k < 2 * n_; ++k) {
      const scene_parts& side = k < n_ ? a : b;
      const part& p = side.parts[k % n_];
      std::vector<std::uint32_t> key = local_faces(side.geometry.geometry, k < n_ ? oa : ob, p);
      key.insert(key.begin(), std::uint32_t(p.vertices.size()));
      class_of[k] = classes.emplace(std::move(key), classes.size()).first->second;
      bodies_.push_back(make_body(side.geometry.geometry, p));
    }
    stats_.classes = classes.size();
    check_counts(a, b, class_of, classes.size());
    // Clusters, class by class, in order of radius.
    std::vector<std::size_t> order(2 * n_);
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::sort(order.begin(), order.end(), [&](std::size_t x, std::size_t y) {
      return class_of[x] != class_of[y] ? class_of[x] < class_of[y] : bodies_[x].radius < bodies_[y].radius;
    });
    const double tight = tolerance / 1024;
    std::size_t first_of_class = 0;  // the first cluster of the current class
    for (std::size_t r = 0; r < order.size(); ++r) {
      const std::size_t k = order[r];
      if (r > 0 && class_of[k] != class_of[order[r - 1]]) first_of_class = clusters_.size();
      body& b = bodies_[k];
      bool joined = false;
      for (std::size_t c = clusters_.size(); c-- > first_of_class && b.radius - clusters_[c].radius <= tight;) {
        const double rms = fit(clusters_[c].leader, k);
        if (rms <= tight) {
          b.cluster = c, b.to_leader = rms, joined = true;
          clusters_[c].reach = std::max(clusters_[c].reach, rms);
          break;
        }
      }
      if (!joined) {
        b.cluster = clusters_.size();
        clusters_.push_back({k, b.radius, 0, false, {}, {}});
      }
      if (k < n_) clusters_[b.cluster].rows = true;
      if (k >= n_) clusters_[b.cluster].columns.push_back(std::uint32_t(k - n_));
      // Partners, once the class is complete.
      if (r + 1 == order.size() || class_of[order[r + 1]] != class_of[k]) link(first_of_class);
    }
    stats_.clusters = clusters_.size();
    // The pose's centroids, a tree per cluster.
    for (std::size_t j = 0; j < n_; ++j) centres_.push_back(bodies_[n_ + j].centre);
    slot_of_.assign(n_, 0);
    search_.emplace(centres_);
    tree_of_.assign(n_, 0);
    trees_.resize(clusters_.size());
    for (std::size_t c = 0; c < clusters_.size(); ++c)
      trees_[c].build(clusters_[c].columns, centres_, slot_of_, std::uint32_t(c), tree_of_);
    vec3d lo = bodies_[0].centre, hi = lo;
    for (const auto& b : bodies_)
      for (int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], b.centre[c]), hi[c] = std::max(hi[c], b.centre[c]);
    largest_ = posetween::detail::norm(hi - lo);
  }

  double largest(std::size_t /*n*/) const override { return largest_; }

  /// The problem as independent ones, one per cluster, where every
  /// cluster's START parts may pair with its own pose parts only, with any
  /// of them, and as many on both sides (congruent parts, no two clusters
  /// within the tolerance of each other): each cluster's START parts and
  /// pose parts (their indices). Empty where the clusters do not separate.
  std::vector<std::pair<std::vector<std::uint32_t>, std::vector<std::uint32_t>>> separate() const {
    std::vector<std::pair<std::vector<std::uint32_t>, std::vector<std::uint32_t>>> out(clusters_.size());
    for (std::size_t i = 0; i < n_; ++i) out[bodies_[i].cluster].first.push_back(std::uint32_t(i));
    for (std::size_t c = 0; c < clusters_.size(); ++c) {
      const auto& p = clusters_[c].partners;
      const bool alone = p.size() == 1 && p[0].first == c && p[0].second;
      if (clusters_[c].rows ? !alone : !clusters_[c].columns.empty()) return {};
      if (out[c].first.size() != clusters_[c].columns.size()) return {};
      out[c].second = clusters_[c].columns;
    }
    return out;
  }

  /// The START part's centroid, or the pose part's.
  const vec3d& centre(std::size_t i, bool pose) const { return bodies_[pose ? n_ + i : i].centre; }

  double cheapest(std::size_t i, const std::vector<double>& v, std::size_t k,
                  std::vector<assignment_edge>& out) const override {
    const auto& partners = clusters_[bodies_[i].cluster].partners;
    for (const auto& p : partners)
      if (!p.second) return assignment_costs::cheapest(i, v, k, out);  // pairs decided one by one
    return search_->cheapest(i, bodies_[i].centre, v, k, out, [&](column_tree::query& q) {
      for (const auto& p : partners) trees_[p.first].search(q);
    });
  }

  void lowered(std::uint32_t j, const std::vector<double>& v) const override {
    trees_[tree_of_[j]].lowered(slot_of_[j], v[j]);
  }

  void paired(const std::vector<std::uint32_t>& column_of) const override {
    std::vector<std::vector<vec3d>> from(trees_.size());
    for (std::size_t c = 0; c < trees_.size(); ++c)
      from[c].assign(clusters_[c].columns.size(), vec3d(std::numeric_limits<double>::quiet_NaN()));
    for (std::size_t i = 0; i < n_; ++i)
      if (column_of[i] < n_) from[tree_of_[column_of[i]]][slot_of_[column_of[i]]] = bodies_[i].centre;
    for (std::size_t c = 0; c < trees_.size(); ++c) trees_[c].aim(from[c]);
  }

  void row(std::size_t i, std::vector<assignment_edge>& out) const override {
    out.clear();
    const body& a = bodies_[i];
    for (const auto& [c, all] : clusters_[a.cluster].partners)
      for (const std::uint32_t j : clusters_[c].columns)
        if (all || allowed(i, n_ + j))
          out.push_back({j, travel(bodies_[n_ + j].centre, a.centre)});
  }

 private:
  double fit(std::size_t x, std::size_t y) const {
    ++stats_.fits;
    const double rms = posetween::fit_rigid(bodies_[x].points, bodies_[y].points).rms;
    return std::isnan(rms) ? std::numeric_limits<double>::infinity() : rms;
  }

  /// Whether START body x and pose body y have the same shape, from the
  /// bounds when they decide it, else from their own fit.
  bool allowed(std::size_t x, std::size_t y) const {
    const body &a = bodies_[x], &b = bodies_[y];
    const double between = leader_fit(a.cluster, b.cluster);
    if (between + a.to_leader + b.to_leader <= tolerance_) return true;
    if (between - a.to_leader - b.to_leader > tolerance_) return false;
    return fit(x, y) <= tolerance_;
  }

  double leader_fit(std::size_t c1, std::size_t c2) const {
    if (c1 == c2) return 0;
    const auto it = leader_fits_.find({c1, c2});
    return it != leader_fits_.end() ? it->second : fit(clusters_[c1].leader, clusters_[c2].leader);
  }

  /// Each cluster of the class (from `first`) with START members gets the
  /// clusters with pose members whose parts may be its parts' partners.
  /// The class's clusters are in order of radius, and a pair's radii differ
  /// by at most the fit's rms: only a window of them is fitted.
  void link(std::size_t first) {
    double reach = 0;
    for (std::size_t c = first; c < clusters_.size(); ++c) reach = std::max(reach, clusters_[c].reach);
    const double window = tolerance_ + 2 * reach;  // one window for all, so that lo only moves up
    std::size_t lo = first;
    for (std::size_t c1 = first; c1 < clusters_.size(); ++c1) {
      if (!clusters_[c1].rows) continue;
      while (clusters_[lo].radius < clusters_[c1].radius - window) ++lo;
      for (std::size_t c2 = lo; c2 < clusters_.size() && clusters_[c2].radius <= clusters_[c1].radius + window; ++c2) {
        if (clusters_[c2].columns.empty()) continue;
        const double slack = clusters_[c1].reach + clusters_[c2].reach;
        if (std::abs(clusters_[c1].radius - clusters_[c2].radius) > tolerance_ + slack) continue;
        const double between = c1 == c2 ? 0 : fit(clusters_[c1].leader, clusters_[c2].leader);
        if (between - slack > tolerance_) continue;
        if (c1 != c2) leader_fits_[{c1, c2}] = between;
        clusters_[c1].partners.emplace_back(c2, between + slack <= tolerance_);
      }
    }
  }

  /// Every class must hold as many parts on both sides.
  void check_counts(const scene_parts& a, const scene_parts& b, const std::vector<std::size_t>& class_of,
                    std::size_t count) const {
    std::vector<std::size_t> in_a(count, 0), in_b(count, 0), example(count, 0);
    for (std::size_t k = 0; k < 2 * n_; ++k) {
      if (in_a[class_of[k]] + in_b[class_of[k]] == 0) example[class_of[k]] = k;
      ++(k < n_ ? in_a : in_b)[class_of[k]];
    }
    for (std::size_t c = 0; c < count; ++c)
      if (in_a[c] != in_b[c]) {
        const std::size_t k = example[c];
        const std::string& name = (k < n_ ? a : b).parts[k % n_].name;
        throw io_error(b.path + ": " + std::to_string(in_b[c]) + " of its parts have the faces of part '" + name +
                       "' of " + (k < n_ ? a : b).path + ", " + a.path + " has " + std::to_string(in_a[c]) +
                       ", so its parts cannot all be paired with parts of the same shape (--match-parts nearest)");
      }
  }

  std::size_t n_;
  double tolerance_;
  nearest_stats& stats_;
  std::vector<body> bodies_;  // START's n parts, then the pose's
  std::vector<cluster> clusters_;
  std::map<std::pair<std::size_t, std::size_t>, double> leader_fits_;
  std::vector<vec3d> centres_;  // the pose's centroids
  mutable std::vector<column_tree> trees_;  // per cluster; lowered() keeps their bounds tight
  std::vector<std::uint32_t> slot_of_, tree_of_;
  std::optional<column_search> search_;
  double largest_ = 0;
};

/// The whole problem at once (clusters that may pair with each other).
std::vector<std::size_t> solve_or_throw(const shapes& problem, const scene_parts& a, const scene_parts& b) {
  auto pairs = solve_assignment(problem, a.parts.size());
  if (pairs.empty())
    throw io_error(b.path + ": its parts cannot all be paired with " + a.path +
                   "'s parts of the same shape (same faces, rigid within the tolerance)");
  return pairs;
}

}  // namespace

std::vector<std::size_t> pair_nearest(const scene_parts& a, const scene_parts& b, double tolerance,
                                      nearest_stats* stats) {
  if (a.parts.size() != b.parts.size())
    throw io_error(b.path + ": has " + std::to_string(b.parts.size()) + " parts, " + a.path + " has " +
                   std::to_string(a.parts.size()));
  nearest_stats ignored;
  const shapes problem(a, b, tolerance, stats ? *stats : ignored);
  const auto clusters = problem.separate();
  if (clusters.empty()) return solve_or_throw(problem, a, b);
  std::vector<std::size_t> pairs(a.parts.size());
  for (const auto& [rows, columns] : clusters) {
    std::vector<vec3d> from, to;
    for (const std::uint32_t i : rows) from.push_back(problem.centre(i, false));
    for (const std::uint32_t j : columns) to.push_back(problem.centre(j, true));
    assignment_prices prices;
    const auto got = pair_points(from, to, prices);
    if (got.size() != rows.size()) return solve_or_throw(problem, a, b);  // (every pair allowed: not reached)
    for (std::size_t k = 0; k < got.size(); ++k) pairs[rows[k]] = columns[got[k]];
  }
  return pairs;
}

}  // namespace posetween::scene
