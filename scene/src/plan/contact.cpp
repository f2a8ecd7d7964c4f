#include "plan/contact.hpp"

#include <algorithm>
#include <cmath>

#include <fcl/fcl.h>

#include "plan/motion_plan.hpp"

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
    if (triangles.empty())
      for (std::size_t i = 0; i < points.size(); ++i) triangles.emplace_back(i, i, i);
    auto m = std::make_shared<model>();
    m->beginModel(int(triangles.size()), int(points.size()));
    m->addSubModel(points, triangles);
    m->endModel();
    impl_->models.push_back(std::move(m));
    pivot_.push_back(b.pivot);
    radius_.push_back(r);
  }
}

body_shapes::~body_shapes() = default;

double body_shapes::distance(std::size_t a, const posetween::rigidd& xa, std::size_t b, const posetween::rigidd& xb,
                             double enough) const {
  const double spheres = glm::length(xa.apply(pivot_[a]) - xb.apply(pivot_[b])) - radius_[a] - radius_[b];
  if (spheres > enough) return spheres;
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
