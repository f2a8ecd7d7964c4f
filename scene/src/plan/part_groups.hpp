#pragma once
// Which parts of a scene move as one rigid body: part p joins the body of
// an earlier part r when r's motion carries p's vertices through every key
// within the tolerance, and (unless p's own rotation is undetermined) p's
// motion carries r's.

#include <cstddef>
#include <vector>

#include <posetween/fit.hpp>

#include "posetween/scene/types.hpp"

namespace posetween::scene {

/// The mean of the points (the origin for none).
vec3d centroid(const std::vector<vec3d>& p);
/// The rms distance between x(a) and b.
double rms_under(const posetween::rigidd& x, const std::vector<vec3d>& a, const std::vector<vec3d>& b);

/// The body of each part (bodies numbered in the order of their first
/// part), the first agreeing body winning, as if each part were tried
/// against every body so far. `at[j][p]`: part p's vertices at key j (key
/// 0: START); `fits[p][j]`: p's own fit from START to key j.
///
/// Sub-quadratic: a necessary condition of agreement puts each body in a
/// 3-D grid and asks each part for the few bodies it could agree with. If
/// r's motion X_r carries p's vertices a_i to their targets within rms
/// `tolerance`, and p's own fit X_p leaves rms e_p, then X_r and X_p differ
/// on p's vertices by rms at most e = tolerance + e_p, so (the vertices
/// centred on their centroid c_p) at c_p by at most e and in rotation by a
/// chord 2 sin(theta / 2) at most e / sqrt(l2 + l3), l2 and l3 the two
/// smaller eigenvalues of p's covariance. At the scene's centre c0 the two
/// motions then differ by at most rho_p = e (1 + |c0 - c_p| / sqrt(l2 +
/// l3)): a body is a candidate for p only if its motion's image of c0 at
/// key 1 lies within rho_p of p's. Parts whose l2 + l3 vanishes (collinear,
/// one vertex) or whose ball covers more cells than there are bodies are
/// tried against every body. O(parts) grid cells visited for scenes of
/// distinct motions, O(parts x bodies) only for collinear parts.
std::vector<std::size_t> group_by_motion(const std::vector<std::vector<std::vector<vec3d>>>& at,
                                         const std::vector<std::vector<posetween::fit_result<double>>>& fits,
                                         double tolerance);

}  // namespace posetween::scene
