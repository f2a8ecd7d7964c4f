#include "plan/contact.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "plan/motion_plan.hpp"

#ifndef POSETWEEN_HAVE_FCL

#include <posetween/scene/errors.hpp>

namespace posetween::scene {

struct body_shapes::impl {};

body_shapes::body_shapes(const mesh&, const std::vector<part>&, const std::vector<body>&, double) {
  throw usage_error("--schedule: this build of posetween has no FCL (the collision library that stagger and "
                    "collision-free check with; Debian's libfcl-dev): use --schedule together, or a Linux build");
}
body_shapes::~body_shapes() = default;
void body_shapes::use_hulls(bool) {}
std::size_t body_shapes::hull_answers() const { return 0; }
bool body_shapes::apart(std::size_t, const posetween::rigidd&, std::size_t, const posetween::rigidd&, double) const {
  return true;
}
double body_shapes::distance(std::size_t, const posetween::rigidd&, std::size_t, const posetween::rigidd&) const {
  return 0;
}
int body_shapes::closeness(std::size_t, const posetween::rigidd&, std::size_t, const posetween::rigidd&, double,
                           double) const {
  return 0;
}

}  // namespace posetween::scene

#else

#include <map>
#include <tuple>

#include <fcl/fcl.h>
#include <fcl/narrowphase/detail/convexity_based_algorithm/gjk.h>

namespace posetween::scene {

namespace {

using model = fcl::BVHModel<fcl::OBBRSSd>;

fcl::Transform3d to_fcl(const posetween::rigidd& x, const vec3d& pivot) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  const posetween::mat3<double> r = x.rotation.matrix();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) t.linear()(i, j) = r[j][i];  // GLM is column-major
  const vec3d c = x.apply(pivot);
  t.translation() = fcl::Vector3d(c.x, c.y, c.z);
  return t;
}

/// How close m1 and m2 come (tf: m2's frame in m1's): 0 if no two of their
/// triangles are closer than `loose`, 2 if two are closer than `tight`, 1
/// otherwise (0 where no pair is closer than `loose`, whatever `tight`
/// is). Depth first over pairs of bounding volumes, the nearer child
/// first, pruning every pair whose volumes are the gap apart; the gap is
/// `loose` until a pair of triangles closer than it is found, then `tight`
/// (one pass where two queries would walk the same volumes twice).
int models_closeness(const model& m1, const model& m2, const fcl::Transform3d& tf, double loose, double tight) {
  const fcl::Matrix3d& r = tf.linear();
  const fcl::Vector3d t = tf.translation();
  const auto bv_distance = [&](int i, int j) { return fcl::distance(r, t, m1.getBV(i).bv, m2.getBV(j).bv); };
  double gap = loose;
  int found = 0;
  struct entry {
    int i, j;
    double d;
  };
  std::vector<entry> stack{{0, 0, bv_distance(0, 0)}};
  while (!stack.empty()) {
    const entry e = stack.back();
    stack.pop_back();
    if (e.d >= gap) continue;
    const auto& n1 = m1.getBV(e.i);
    const auto& n2 = m2.getBV(e.j);
    if (n1.isLeaf() && n2.isLeaf()) {
      const fcl::Triangle& a = m1.tri_indices[n1.primitiveId()];
      const fcl::Triangle& b = m2.tri_indices[n2.primitiveId()];
      fcl::Vector3d p, q;
      const double d = fcl::detail::TriangleDistance<double>::triDistance(
          m1.vertices[a[0]], m1.vertices[a[1]], m1.vertices[a[2]], m2.vertices[b[0]], m2.vertices[b[1]],
          m2.vertices[b[2]], r, t, p, q);
      if (d >= gap) continue;
      if (d < tight) return 2;
      found = 1, gap = tight;
      continue;
    }
    const bool split_first = n2.isLeaf() || (!n1.isLeaf() && n1.bv.size() > n2.bv.size());
    const entry c0 = split_first ? entry{n1.leftChild(), e.j, 0} : entry{e.i, n2.leftChild(), 0};
    const entry c1 = split_first ? entry{n1.rightChild(), e.j, 0} : entry{e.i, n2.rightChild(), 0};
    const entry near0{c0.i, c0.j, bv_distance(c0.i, c0.j)}, near1{c1.i, c1.j, bv_distance(c1.i, c1.j)};
    for (const entry& c : near0.d <= near1.d ? std::array<entry, 2>{near1, near0} : std::array<entry, 2>{near0, near1})
      if (c.d < gap) stack.push_back(c);
  }
  return found;
}

/// A body of few vertices, for the bounds of hull_closeness: its vertices'
/// convex hull (as FCL's Convex, for its GJK) and whether its triangles
/// are that hull's whole boundary (closed, consistently turned, convex),
/// to within `slack` (how far a vertex lies outside a face's plane).
struct hull {
  std::shared_ptr<fcl::Convexd> shape;
  std::vector<fcl::Vector3d> points;
  bool boundary = false;
  double slack = 0;
};

/// Bodies of more vertices go to the bounding volumes alone (GJK's
/// support is a walk over every vertex).
constexpr std::size_t hull_vertices = 64;

/// Whether the triangles are the closed, consistently turned boundary of
/// a convex solid, every vertex within `eps` of the inner side of every
/// face's plane (vertices welded where equal).
bool convex_boundary(const std::vector<fcl::Vector3d>& points, const std::vector<fcl::Triangle>& triangles, double eps) {
  std::map<std::tuple<double, double, double>, int> index_of;
  std::vector<int> weld;
  for (const auto& p : points) weld.push_back(index_of.emplace(std::make_tuple(p.x(), p.y(), p.z()), int(index_of.size())).first->second);
  std::map<std::pair<int, int>, std::pair<int, int>> edges;  // uses and turn (+1 one way, -1 the other)
  double out = 0, in = 0;  // the farthest a vertex lies outside (inside) a face's plane
  for (const auto& t : triangles) {
    const int v[3] = {weld[std::size_t(t[0])], weld[std::size_t(t[1])], weld[std::size_t(t[2])]};
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) continue;  // a sliver of no area joins nothing
    for (int k = 0; k < 3; ++k) {
      const int i = v[k], j = v[(k + 1) % 3];
      auto& e = edges[{std::min(i, j), std::max(i, j)}];
      ++e.first;
      e.second += i < j ? 1 : -1;
    }
    const fcl::Vector3d& p0 = points[t[0]];
    const fcl::Vector3d n = (points[t[1]] - p0).cross(points[t[2]] - p0);
    if (!(n.norm() > 0)) return false;
    const fcl::Vector3d u = n.normalized();
    for (const auto& q : points) {
      const double s = u.dot(q - p0);
      out = std::max(out, s);
      in = std::max(in, -s);
    }
  }
  if (edges.empty()) return false;
  for (const auto& [key, e] : edges)
    if (e.first != 2 || e.second != 0) return false;
  return std::min(out, in) <= eps;
}

hull make_hull(const std::vector<fcl::Vector3d>& points, const std::vector<fcl::Triangle>& triangles, double radius) {
  hull h;
  if (points.size() > hull_vertices || points.empty()) return h;
  h.points = points;
  auto vertices = std::make_shared<const std::vector<fcl::Vector3d>>(points);
  auto faces = std::make_shared<std::vector<int>>();
  for (const auto& t : triangles) faces->insert(faces->end(), {3, int(t[0]), int(t[1]), int(t[2])});
  h.shape = std::make_shared<fcl::Convexd>(vertices, int(triangles.size()), faces);
  h.slack = 1e-9 * radius;
  h.boundary = convex_boundary(points, triangles, h.slack);
  return h;
}

/// closeness() from the bodies' hulls where their bounds decide it, else
/// -1 (tf: hb's frame in ha's). GJK (FCL's) gives a direction n and the
/// nearest points it found; the slab between the two vertex sets along n
/// is a lower bound on the distance whatever the bodies' shapes (every
/// triangle lies in its vertices' hull), and where both bodies are the
/// whole boundary of their hulls and those do not overlap, the distance of
/// the points found is an upper bound: 0 where the lower bound is `loose`,
/// 2 where the upper is below `tight`, 1 where they fall between.
int hull_closeness(const hull& ha, const hull& hb, const fcl::Transform3d& tf, double loose, double tight) {
  if (!ha.shape || !hb.shape) return -1;
  fcl::detail::MinkowskiDiff<double> diff;
  diff.shapes[0] = ha.shape.get();
  diff.shapes[1] = hb.shape.get();
  diff.toshape1 = tf.linear().transpose();
  diff.toshape0 = tf;
  fcl::detail::GJK<double> gjk(64, 1e-10);
  const fcl::Vector3d t = tf.translation();
  const auto status = gjk.evaluate(diff, t.squaredNorm() > 0 ? fcl::Vector3d(-t) : fcl::Vector3d::UnitX());
  const fcl::Vector3d ray = gjk.getGuessFromSimplex();
  if (status == fcl::detail::GJK<double>::Inside || !(ray.norm() > 0)) return -1;
  const fcl::Vector3d n = ray.normalized();
  double lo = std::numeric_limits<double>::infinity(), hi = -lo, scale = t.norm();
  for (const auto& p : ha.points) lo = std::min(lo, n.dot(p)), scale += p.norm();
  for (const auto& p : hb.points) hi = std::max(hi, n.dot(tf * p)), scale += p.norm();
  const double lower = lo - hi - 1e-13 * scale;  // rounding
  if (lower >= loose) return 0;
  if (!ha.boundary || !hb.boundary || status != fcl::detail::GJK<double>::Valid || !(lower > 0)) return -1;
  fcl::Vector3d w0 = fcl::Vector3d::Zero(), w1 = fcl::Vector3d::Zero();
  const auto* simplex = gjk.getSimplex();
  for (std::size_t i = 0; i < simplex->rank; ++i) {
    w0 += diff.support(simplex->c[i]->d, 0) * simplex->p[i];
    w1 += diff.support(-simplex->c[i]->d, 1) * simplex->p[i];
  }
  // A face a vertex lies just outside of leaves a dent in the hull that
  // deep at most: 10 times the slack covers it.
  const double upper = (w0 - w1).norm() + 10 * (ha.slack + hb.slack) + 1e-13 * scale;
  if (upper < tight) return 2;
  if (lower >= tight && upper < loose) return 1;
  return -1;
}

}  // namespace

struct body_shapes::impl {
  std::vector<std::shared_ptr<model>> models;
  std::vector<hull> hulls;
  bool use_hulls = true;
  std::size_t hull_answers = 0;
  int closeness(std::size_t a, std::size_t b, const fcl::Transform3d& tf, double loose, double tight) {
    if (use_hulls)
      if (const int h = hull_closeness(hulls[a], hulls[b], tf, loose, tight); h >= 0) return ++hull_answers, h;
    return models_closeness(*models[a], *models[b], tf, loose, tight);
  }
};

body_shapes::body_shapes(const mesh& start, const std::vector<part>& parts, const std::vector<body>& bodies,
                         double abs_err)
    : impl_(std::make_unique<impl>()), abs_err_(abs_err) {
  std::vector<std::size_t> first(start.face_sizes.size() + 1, 0);
  for (std::size_t f = 0; f < start.face_sizes.size(); ++f) first[f + 1] = first[f] + start.face_sizes[f];
  for (const body& b : bodies) {
    std::vector<fcl::Vector3d> points;
    std::vector<fcl::Triangle> triangles;
    std::vector<std::uint32_t> local(start.positions.size(), 0);
    double r = 0;
    for (const std::uint32_t v : b.vertices) {
      const vec3d q = start.positions[v] - b.pivot;
      local[v] = std::uint32_t(points.size());
      points.emplace_back(q.x, q.y, q.z);
      r = std::max(r, glm::length(q));
    }
    for (const std::size_t p : b.parts)
      for (const std::uint32_t f : parts[p].faces)
        for (std::size_t c = 2; c < start.face_sizes[f]; ++c)
          triangles.emplace_back(local[start.face_indices[first[f]]], local[start.face_indices[first[f] + c - 1]],
                                 local[start.face_indices[first[f] + c]]);
    if (triangles.empty()) {  // points only: their bounding box in START (conservative), as 12 triangles
      fcl::Vector3d lo = points.front(), hi = points.front();
      for (const auto& q : points) {
        lo = lo.cwiseMin(q);
        hi = hi.cwiseMax(q);
      }
      points.clear();
      for (int c = 0; c < 8; ++c)
        points.emplace_back(c & 1 ? hi.x() : lo.x(), c & 2 ? hi.y() : lo.y(), c & 4 ? hi.z() : lo.z());
      const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
      for (const auto& q : quads) {
        triangles.emplace_back(q[0], q[1], q[2]);
        triangles.emplace_back(q[0], q[2], q[3]);
      }
      for (const auto& q : points) r = std::max(r, q.norm());  // the box reaches farther than the points
    }
    auto m = std::make_shared<model>();
    m->beginModel(int(triangles.size()), int(points.size()));
    m->addSubModel(points, triangles);
    m->endModel();
    impl_->models.push_back(std::move(m));
    impl_->hulls.push_back(make_hull(points, triangles, r));
    pivot_.push_back(b.pivot);
    radius_.push_back(r);
    anchor_.push_back(b.pivot + vec3d(points.front().x(), points.front().y(), points.front().z()));
  }
}

body_shapes::~body_shapes() = default;

void body_shapes::use_hulls(bool on) { impl_->use_hulls = on; }
std::size_t body_shapes::hull_answers() const { return impl_->hull_answers; }

bool body_shapes::apart(std::size_t a, const posetween::rigidd& xa, std::size_t b, const posetween::rigidd& xb,
                        double gap) const {
  const double spheres = glm::length(xa.apply(pivot_[a]) - xb.apply(pivot_[b])) - radius_[a] - radius_[b];
  if (spheres >= gap) return true;
  ++queries_;
  const fcl::Transform3d tf = to_fcl(xa, pivot_[a]).inverse(Eigen::Isometry) * to_fcl(xb, pivot_[b]);
  return impl_->closeness(a, b, tf, gap, gap) == 0;
}

int body_shapes::closeness(std::size_t a, const posetween::rigidd& xa, std::size_t b, const posetween::rigidd& xb,
                           double loose, double tight) const {
  const double spheres = glm::length(xa.apply(pivot_[a]) - xb.apply(pivot_[b])) - radius_[a] - radius_[b];
  if (spheres >= loose) return 0;
  // Closer than loose for sure (two of their vertices are) but not closer
  // than tight (their spheres are not): no query needed, and a long
  // interval's halving asks this at every level above the one that decides.
  if (spheres >= tight && glm::length(xa.apply(anchor_[a]) - xb.apply(anchor_[b])) < loose) return 1;
  ++queries_;
  const fcl::Transform3d tf = to_fcl(xa, pivot_[a]).inverse(Eigen::Isometry) * to_fcl(xb, pivot_[b]);
  return impl_->closeness(a, b, tf, loose, tight);
}

double body_shapes::distance(std::size_t a, const posetween::rigidd& xa, std::size_t b,
                             const posetween::rigidd& xb) const {
  ++queries_;
  // An absolute error lets FCL stop early: the distance it returns is that
  // of a real pair of triangles, at most abs_err above the true one.
  fcl::DistanceRequestd request(false, false, 0.0, abs_err_);
  fcl::DistanceResultd result;
  const fcl::Transform3d ta = to_fcl(xa, pivot_[a]), tb = to_fcl(xb, pivot_[b]);
  fcl::distance(impl_->models[a].get(), ta, impl_->models[b].get(), tb, request, result);
  return std::max(0.0, result.min_distance - abs_err_);
}

}  // namespace posetween::scene

#endif  // POSETWEEN_HAVE_FCL
