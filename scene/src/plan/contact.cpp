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

#include <fcl/fcl.h>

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

}  // namespace

struct body_shapes::impl {
  std::vector<std::shared_ptr<model>> models;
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
    pivot_.push_back(b.pivot);
    radius_.push_back(r);
    anchor_.push_back(b.pivot + vec3d(points.front().x(), points.front().y(), points.front().z()));
  }
}

body_shapes::~body_shapes() = default;

bool body_shapes::apart(std::size_t a, const posetween::rigidd& xa, std::size_t b, const posetween::rigidd& xb,
                        double gap) const {
  const double spheres = glm::length(xa.apply(pivot_[a]) - xb.apply(pivot_[b])) - radius_[a] - radius_[b];
  if (spheres >= gap) return true;
  ++queries_;
  const fcl::Transform3d tf = to_fcl(xa, pivot_[a]).inverse(Eigen::Isometry) * to_fcl(xb, pivot_[b]);
  return models_closeness(*impl_->models[a], *impl_->models[b], tf, gap, gap) == 0;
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
  return models_closeness(*impl_->models[a], *impl_->models[b], tf, loose, tight);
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
