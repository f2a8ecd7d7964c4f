#pragma once
// The discrete queries of --schedule collision-free: the distance between
// two bodies in given poses, through FCL 0.7 (BVHModel<OBBRSS>, Debian's
// libfcl-dev). Only discrete queries: FCL 0.7's continuous collision is
// wrong for meshes (schedule.cpp certifies continuity itself).

#include <cstddef>
#include <memory>
#include <vector>

#include <posetween/rigid.hpp>

#include <posetween/scene/types.hpp>

namespace posetween::scene {

struct body;

class body_shapes {
 public:
  /// One model per body: the triangles of its parts' faces (fans), or, for
  /// a body without faces (points only), its bounding box in START; about
  /// its pivot.
  /// Distances are exact to `abs_err` (which lets FCL stop early).
  body_shapes(const mesh& start, const std::vector<part>& parts, const std::vector<body>& bodies, double abs_err);
  ~body_shapes();
  body_shapes(const body_shapes&) = delete;
  body_shapes& operator=(const body_shapes&) = delete;

  /// The largest distance of a vertex of body b from its pivot.
  double radius(std::size_t b) const { return radius_[b]; }
  /// A lower bound on the distance between bodies a and b in the poses xa
  /// and xb (START's coordinates to the world), at most the tolerance the
  /// shapes were made with below the true distance; 0 when they touch or
  /// intersect.
  double distance(std::size_t a, const posetween::rigidd& xa, std::size_t b, const posetween::rigidd& xb) const;
  /// Whether bodies a and b in the poses xa and xb are at least `gap`
  /// apart (false: some pair of their triangles is closer). Faster than
  /// distance: it stops at the first pair found closer.
  bool apart(std::size_t a, const posetween::rigidd& xa, std::size_t b, const posetween::rigidd& xb, double gap) const;
  /// 0 if bodies a and b in the poses xa and xb are at least `loose`
  /// apart, else 2 if some pair of their triangles is closer than `tight`,
  /// else 1: the answers of apart(loose) and apart(tight) in one query.
  int closeness(std::size_t a, const posetween::rigidd& xa, std::size_t b, const posetween::rigidd& xb, double loose,
                double tight) const;
  /// Whether apart() and closeness() may answer from the bodies' convex
  /// hulls where those decide (bodies of up to 64 vertices; on by
  /// default): the same answers, faster (tests compare them with the
  /// bounding volumes' walk alone).
  void use_hulls(bool on);
  /// How many of the queries the hulls answered.
  std::size_t hull_answers() const;
  /// The number of mesh queries made so far.
  std::size_t queries() const { return queries_; }

 private:
  struct impl;
  std::unique_ptr<impl> impl_;
  std::vector<vec3d> pivot_;
  std::vector<double> radius_;
  std::vector<vec3d> anchor_;  // one vertex of each body's model (START)
  double abs_err_ = 0;
  mutable std::size_t queries_ = 0;
};

}  // namespace posetween::scene
