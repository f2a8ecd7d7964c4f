#include <posetween/scene/match.hpp>

#include <cmath>

#include "match/match_geometry.hpp"

namespace posetween::scene {

vertex_match match_vertices(const mesh& start, const mesh& pose, double tolerance, symmetry_rule rule,
                            const std::string& start_name, const std::string& pose_name) {
  if (!(tolerance >= 0)) throw usage_error("--tolerance must be >= 0");
  geometry_options o;
  o.tolerance = tolerance * bbox_diagonal(start.positions);
  o.smallest = rule == symmetry_rule::smallest;
  scene_data a, b;
  a.geometry = start;
  b.geometry = pose;
  vertex_match out;
  geometry_match g;
  out.positions = match_by_geometry(a, start_name, std::move(b), pose_name, o, out.warnings, out.notes, &g).positions;
  out.partner = std::move(g.partner);
  out.symmetries = g.symmetries;
  out.transform = g.transform;
  double sum = 0;
  for (std::size_t i = 0; i < out.positions.size(); ++i) {
    const vec3d d = g.transform.apply(start.positions[i]) - out.positions[i];
    const double e2 = posetween::detail::dot(d, d);
    sum += e2;
    out.max_error = std::max(out.max_error, std::sqrt(e2));
  }
  out.rms = out.positions.empty() ? 0 : std::sqrt(sum / double(out.positions.size()));
  return out;
}

}  // namespace posetween::scene
