// The motion plan on its own: a mesh and key poses in, poses and vertex
// positions per frame out.
#include <catch2/catch.hpp>

#include <algorithm>
#include <limits>
#include <optional>
#include <random>

#include <posetween/scene/errors.hpp>

#include "plan/motion_plan.hpp"
#include "plan/part_groups.hpp"
#include "plan/schedule_check.hpp"

using namespace posetween::scene;
using posetween::quatd;

namespace {

mesh asymmetric_mesh() {
  mesh m;
  std::mt19937_64 g(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 40; ++i) m.positions.emplace_back(2 * u(g), u(g), 0.5 * u(g));
  for (std::uint32_t i = 1; i + 1 < 40; ++i) {
    m.face_sizes.push_back(3);
    m.face_indices.insert(m.face_indices.end(), {0, i, i + 1});
  }
  return m;
}

matched_pose moved(const mesh& m, const rigidd& x, const std::string& name, double noise = 0) {
  matched_pose p{name, {}, {}};
  std::mt19937_64 g(11);
  std::normal_distribution<double> n(0, noise > 0 ? noise : 1);
  for (const auto& v : m.positions) p.positions.push_back(x.apply(v) + (noise > 0 ? vec3d(n(g), n(g), n(g)) : vec3d(0)));
  return p;
}

double max_distance(const std::vector<vec3d>& a, const std::vector<vec3d>& b) {
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d = std::max(d, posetween::detail::norm(a[i] - b[i]));
  return d;
}

}  // namespace

TEST_CASE("motion_plan: key frames are the key poses' own vertices, noise included", "[stages][plan]") {
  const mesh m = asymmetric_mesh();
  const rigidd x1{quatd::from_axis_angle({0, 0, 1}, 1.0), {3, 0, 0}};
  const rigidd x2{quatd::from_axis_angle({1, 1, 0}, 2.0) * x1.rotation, {5, 2, 1}};
  for (auto interp : {posetween::path_kind::linear, posetween::path_kind::smooth}) {
    std::vector<matched_pose> keys{match_start(scene_data{m, {}, {}, {}}, "a.obj"), moved(m, x1, "b.obj", 1e-5),
                                   moved(m, x2, "c.obj", 1e-5)};
    const auto expected_b = keys[1].positions, expected_c = keys[2].positions;
    plan_settings s;
    s.frames = 31;
    s.key_frames = {0, 10, 30};
    s.interp = interp;
    std::vector<std::string> warnings;
    const motion_plan plan(m, {whole_part(m, "m")}, std::move(keys), s, warnings);
    plan.check_rigidity();
    CHECK(warnings.empty());
    std::vector<vec3d> pos, nrm;
    plan.frame(0, pos, nrm);
    CHECK(pos == m.positions);
    plan.frame(10, pos, nrm);
    CHECK(pos == expected_b);
    plan.frame(30, pos, nrm);
    CHECK(pos == expected_c);
    // Next to a key the residual has nearly all been blended in: frames are
    // continuous at the keys.
    plan.frame(11, pos, nrm);
    CHECK(max_distance(pos, expected_b) < 0.5);
    // In between, the body is where the pose says, up to the blended noise.
    plan.frame(5, pos, nrm);
    const rigidd p = plan.pose(0, 5);
    std::vector<vec3d> rigid_only;
    for (const auto& v : m.positions) rigid_only.push_back(p.apply(v));
    CHECK(max_distance(pos, rigid_only) < 1e-4);
  }
}

TEST_CASE("motion_plan: the pivot moves on a straight line between two keys", "[stages][plan]") {
  const mesh m = asymmetric_mesh();
  const rigidd x{quatd::from_axis_angle({0, 1, 0}, 2.5), {1, -2, 3}};
  plan_settings s;
  s.frames = 9;
  s.key_frames = {0, 8};
  std::vector<std::string> warnings;
  const motion_plan plan(m, {whole_part(m, "m")}, {match_start(scene_data{m, {}, {}, {}}, "a.obj"), moved(m, x, "b.obj")}, s, warnings);
  const vec3d c = plan.bodies()[0].pivot, xc = x.apply(c);
  for (long k = 0; k <= 8; ++k) {
    const vec3d want = c + (xc - c) * (double(k) / 8);
    CHECK(posetween::detail::norm(plan.pose(0, k).apply(c) - want) < 1e-13);
  }
  CHECK(plan.morph_target_count(0) == 0);  // exact data: no residual worth a target
}

TEST_CASE("motion_plan: morph weights follow the segments", "[stages][plan]") {
  const mesh m = asymmetric_mesh();
  plan_settings s;
  s.frames = 21;
  s.key_frames = {0, 5, 20};
  std::vector<std::string> warnings;
  const rigidd x1{quatd::from_axis_angle({0, 0, 1}, 0.5), {1, 0, 0}};
  const motion_plan plan(m, {whole_part(m, "m")}, {match_start(scene_data{m, {}, {}, {}}, "a.obj"), moved(m, x1, "b.obj", 1e-4), moved(m, x1, "c.obj", 1e-4)},
                         s, warnings);
  REQUIRE(plan.morph_target_count(0) == 2);
  std::vector<double> w;
  plan.morph_weights(0, w);
  CHECK(w == std::vector<double>{0, 0});
  plan.morph_weights(5, w);
  CHECK(w == std::vector<double>{1, 0});
  plan.morph_weights(20, w);
  CHECK(w == std::vector<double>{0, 1});
  plan.morph_weights(14, w);
  CHECK(w[0] == Approx(1 - 9.0 / 15));
  CHECK(w[1] == Approx(9.0 / 15));
}

TEST_CASE("motion_plan: a key that is not a rigid motion is refused, naming it", "[stages][plan]") {
  const mesh m = asymmetric_mesh();
  matched_pose bent = moved(m, rigidd::identity(), "bent.obj");
  for (auto& p : bent.positions) p.x *= 1.5;
  plan_settings s;
  s.frames = 5;
  s.key_frames = {0, 4};
  std::vector<std::string> warnings;
  const motion_plan plan(m, {whole_part(m, "m")}, {match_start(scene_data{m, {}, {}, {}}, "a.obj"), bent}, s, warnings);
  try {
    plan.check_rigidity();
    FAIL("no error");
  } catch (const run_error& e) {
    CHECK_THAT(e.what(), Catch::StartsWith("bent.obj: not a rigid motion of a.obj: rms"));
  }
}

TEST_CASE("motion_plan: hundreds of parts far from the origin, bodies interleaved, three keys", "[stages][plan]") {
  // 150 parts, part p in body p % 5 (body 4 still), each body a motion of
  // its own at each key: the bodies' members lie across the blocks of 64
  // that grouping tests at once, a million units from the origin.
  mesh m;
  const mesh one = asymmetric_mesh();
  std::vector<part> parts;
  const std::size_t count = 150, bodies = 5;
  for (std::size_t c = 0; c < count; ++c) {
    part p;
    p.name = "p" + std::to_string(c);
    const std::uint32_t base = std::uint32_t(m.positions.size());
    const vec3d at(1e6 + 7.0 * double(c), 3.0 * double(c % 11), -2.0 * double(c % 7));
    for (std::size_t i = 0; i < one.positions.size(); ++i) {
      m.positions.push_back(one.positions[i] + at);
      p.vertices.push_back(base + std::uint32_t(i));
    }
    parts.push_back(p);
  }
  auto motion = [&](std::size_t body, int key) {
    if (body == bodies - 1) return rigidd::identity();
    const vec3d axis(1.0 + double(body), double(key), 2.0 - double(body));
    const vec3d pivot(1e6 + 500, 10, -5);
    const rigidd turn = rigidd::about(quatd::from_axis_angle(axis, 0.3 * double(key) + 0.2 * double(body)), pivot);
    return rigidd{turn.rotation, turn.translation + vec3d(double(body), 4.0 * double(key), 0)};
  };
  std::vector<matched_pose> keys{{"start.obj", m.positions, {}}};
  for (int k = 1; k <= 2; ++k) {
    matched_pose key{"key" + std::to_string(k) + ".obj", m.positions, {}};
    for (std::size_t i = 0; i < m.positions.size(); ++i)
      key.positions[i] = motion(i / one.positions.size() % bodies, k).apply(m.positions[i]);
    keys.push_back(key);
  }
  plan_settings s;
  s.frames = 21;
  s.key_frames = {0, 10, 20};
  std::vector<std::string> warnings;
  const motion_plan plan(m, parts, keys, s, warnings);
  REQUIRE(plan.bodies().size() == bodies);
  for (std::size_t c = 0; c < count; ++c) CHECK(plan.body_of(c) == c % bodies);
  CHECK(plan.bodies()[bodies - 1].still);
  CHECK(plan.bodies()[0].name == "p0 (+29 parts)");
}

TEST_CASE("motion_plan: parts move on their own; parts that move together form one body", "[stages][plan]") {
  // Four copies of the mesh side by side: a and b move together, c alone,
  // d stays where it is.
  mesh m;
  const mesh one = asymmetric_mesh();
  std::vector<part> parts;
  for (int c = 0; c < 4; ++c) {
    part p;
    p.name = std::string(1, char('a' + c));
    const std::uint32_t base = std::uint32_t(m.positions.size());
    for (std::size_t i = 0; i < one.positions.size(); ++i) {
      m.positions.push_back(one.positions[i] + vec3d(10.0 * c, 0, 0));
      p.vertices.push_back(base + std::uint32_t(i));
    }
    parts.push_back(p);
  }
  const rigidd together{quatd::from_axis_angle({0, 1, 0}, 1.0), {0, 5, 0}};
  const rigidd alone{quatd::from_axis_angle({1, 0, 0}, -2.0), {3, 0, 1}};
  matched_pose end{"end.obj", m.positions, {}};
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const std::size_t c = i / one.positions.size();
    if (c < 2) end.positions[i] = together.apply(m.positions[i]);
    if (c == 2) end.positions[i] = alone.apply(m.positions[i]);
  }
  plan_settings s;
  s.frames = 11;
  s.key_frames = {0, 10};
  std::vector<std::string> warnings;
  const motion_plan plan(m, parts, {{"start.obj", m.positions, {}}, end}, s, warnings);
  plan.check_rigidity();
  REQUIRE(plan.bodies().size() == 3);
  CHECK(plan.body_of(0) == plan.body_of(1));
  CHECK(plan.body_of(2) != plan.body_of(0));
  CHECK(plan.bodies()[plan.body_of(3)].still);
  std::vector<vec3d> pos, nrm;
  plan.frame(5, pos, nrm);
  // d has not moved by a single bit; a and b turned as one about their
  // common centroid, so their distance is kept mid-way.
  for (const std::uint32_t v : parts[3].vertices) CHECK(pos[v] == m.positions[v]);
  const std::uint32_t va = parts[0].vertices[0], vb = parts[1].vertices[5];
  CHECK(std::abs(posetween::detail::norm(pos[va] - pos[vb]) - posetween::detail::norm(m.positions[va] - m.positions[vb])) < 1e-12);
  // Each body is rigid at every frame.
  const rigidd x = plan.pose(plan.body_of(2), 5);
  for (const std::uint32_t v : parts[2].vertices) CHECK(posetween::detail::norm(pos[v] - x.apply(m.positions[v])) < 1e-12);
}

namespace {

/// The grouping rule tried naively, each part against every body so far in
/// order: what group_by_motion's grid must reproduce exactly.
std::vector<std::size_t> group_naively(const std::vector<std::vector<std::vector<vec3d>>>& at,
                                       const std::vector<std::vector<posetween::fit_result<double>>>& fits, double tol) {
  const auto carries = [&](std::size_t r, std::size_t p) {
    for (std::size_t j = 1; j < at.size(); ++j)
      if (!(rms_under(fits[r][j].transform, at[0][p], at[j][p]) <= tol) ||
          posetween::detail::norm(fits[r][j].transform.apply(centroid(at[0][p])) - centroid(at[j][p])) > tol)
        return false;
    return true;
  };
  std::vector<std::size_t> body_of(fits.size()), first;
  for (std::size_t p = 0; p < fits.size(); ++p) {
    std::size_t b = 0;
    for (; b < first.size(); ++b) {
      bool determined = true;
      for (std::size_t j = 1; j < at.size(); ++j) determined &= fits[p][j].status == posetween::fit_status::ok;
      if (carries(first[b], p) && (!determined || carries(p, first[b]))) break;
    }
    if (b == first.size()) first.push_back(p);
    body_of[p] = b;
  }
  return body_of;
}

}  // namespace

TEST_CASE("group_by_motion: the grid finds what trying every body finds", "[stages][plan]") {
  // 900 parts in 60 bodies, far from the origin, of sizes 0.01 to 3: most
  // move exactly with their body; some off it by 0.5, 0.9, 1.1 or 3 times
  // the tolerance (rms), turned about a point far away (the lever the grid's
  // bound must allow for); and collinear, flat and one-vertex parts (no
  // bound: tried against every body). Two and three keys.
  std::mt19937_64 g(5);
  std::uniform_real_distribution<double> u(-1, 1);
  for (const std::size_t keys : {2u, 3u}) {
    const double tol = 1e-3;
    std::vector<std::vector<rigidd>> motion(60);
    for (auto& m : motion)
      for (std::size_t j = 0; j < keys; ++j)
        m.push_back(j == 0 ? rigidd::identity()
                           : rigidd{quatd::from_axis_angle({u(g), u(g), u(g) + 2}, 2 * u(g)), {40 * u(g), 40 * u(g), 40 * u(g)}});
    std::vector<std::vector<std::vector<vec3d>>> at(keys);
    std::vector<std::vector<posetween::fit_result<double>>> fits;
    std::size_t off = 0, odd = 0;
    vec3d tiny_at(0);
    std::size_t tiny = 0;
    for (std::size_t p = 0; p < 900; ++p) {
      const std::size_t b = std::size_t(g() % 60);
      const double scale = std::pow(10.0, 1.5 * u(g) - 0.5);
      const vec3d where = vec3d(1e5, -2e5, 3e4) + 60.0 * vec3d(u(g), u(g), u(g));
      // 0: collinear, 1: flat, 2: one vertex, 3-6: off its body, 7: smaller
      // than the tolerance, turned at random, beside the last such part (the
      // two agree whatever their turns: where the grid's bound is nearest).
      const int kind = int(g() % 20);
      if (kind == 7 && tiny++ % 2 == 0) tiny_at = where;
      std::vector<vec3d> shape;
      for (int i = 0; i < (kind == 2 ? 1 : 12); ++i) {
        const double s = u(g);
        shape.push_back(kind == 7 ? tiny_at + 0.25 * tol * vec3d(u(g), u(g), u(g))
                                  : where + scale * (kind == 0 ? vec3d(s, 2 * s, -s) : vec3d(u(g), u(g), kind == 1 ? 0 : u(g))));
      }
      odd += kind < 3;
      at[0].push_back(shape);
      fits.emplace_back();
      for (std::size_t j = 1; j < keys; ++j) {
        rigidd x = motion[b][j];
        if (kind >= 3 && kind <= 6) {
          // An extra turn about the part's own centre, its axis across the
          // line to the scene's centre (where the grid's bound is
          // tightest), sized so that the rms over the shape is the factor
          // times the tolerance.
          const double factor = kind == 3 ? 0.5 : kind == 4 ? 0.9 : kind == 5 ? 1.1 : 3.0;
          const vec3d pivot = centroid(shape);
          const vec3d axis = posetween::detail::cross(vec3d(1e5, -2e5, 3e4) - pivot, vec3d(u(g), u(g), u(g)));
          double r2 = 0;
          for (const vec3d& v : shape) {
            const vec3d d = v - pivot, a = glm::normalize(axis);
            const vec3d perp = d - a * posetween::detail::dot(d, a);
            r2 += posetween::detail::dot(perp, perp) / double(shape.size());
          }
          x = x * rigidd::about(quatd::from_axis_angle(axis, factor * tol / std::sqrt(r2)), pivot);
          off += j == 1;
        }
        if (kind == 7) x = x * rigidd::about(quatd::from_axis_angle({u(g), u(g), u(g)}, 1.5 * u(g)), centroid(shape));
        std::vector<vec3d> moved_shape;
        for (const vec3d& v : shape) moved_shape.push_back(x.apply(v));
        at[j].push_back(moved_shape);
      }
      fits.back().resize(keys);
      fits.back()[0].status = posetween::fit_status::ok;
      for (std::size_t j = 1; j < keys; ++j) fits.back()[j] = posetween::fit_rigid(at[0][p], at[j][p]);
    }
    const std::vector<std::size_t> grid = group_by_motion(at, fits, tol), naive = group_naively(at, fits, tol);
    std::size_t bodies = 0;
    for (const std::size_t b : grid) bodies = std::max(bodies, b + 1);
    INFO(keys << " keys: " << bodies << " bodies, " << off << " parts off their body, " << odd << " without a bound");
    CHECK(grid == naive);
    CHECK(bodies > 60);   // the parts 1.1 and 3 times off are bodies of their own
    CHECK(bodies < 400);  // and the rest joined
  }
}

namespace {

/// The distance from x to the segment [p, q].
double to_segment(const vec3d& x, const vec3d& p, const vec3d& q) {
  const vec3d d = q - p;
  const double l = posetween::detail::dot(d, d);
  const double t = l > 0 ? std::clamp(posetween::detail::dot(x - p, d) / l, 0.0, 1.0) : 0.0;
  return posetween::detail::norm(x - (p + d * t));
}

sweep_chain one_capsule(const vec3d& p, const vec3d& q, double r) {
  sweep_chain c;
  c.at = {p, q};
  c.radius = {r};
  c.lo = glm::min(p, q) - vec3d(r);
  c.hi = glm::max(p, q) + vec3d(r);
  return c;
}

}  // namespace

TEST_CASE("schedule: capsules meet exactly when their segments come within the radii and the gap", "[stages][plan]") {
  std::mt19937_64 g(30);
  std::uniform_real_distribution<double> u(-1, 1);
  const auto point = [&] { return vec3d(u(g), u(g), u(g)); };
  int near = 0, far = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    vec3d p0 = point(), p1 = point(), q0 = point(), q1 = point();
    switch (trial % 6) {  // the hard cases: a point, parallel, collinear, crossing, far from the origin
      case 1: p1 = p0; break;
      case 2: q1 = q0 + (p1 - p0) * 0.5; break;
      case 3: q0 = p0 + (p1 - p0) * 2.0, q1 = p0 + (p1 - p0) * 3.0; break;
      case 4: q0 = (p0 + p1) * 0.5 + vec3d(0, 0, 0.3), q1 = (p0 + p1) * 0.5 - vec3d(0, 0, 0.3); break;
      case 5: for (vec3d* x : {&p0, &p1, &q0, &q1}) *x += vec3d(1e5, -2e5, 3e5); break;
      default: break;
    }
    const double ra = 0.2 * (u(g) + 1), rb = 0.2 * (u(g) + 1), gap = 0.05 * (u(g) + 1);
    // An upper bound of the segments' distance, within `err` of it.
    double brute = std::numeric_limits<double>::infinity();
    const int samples = 2000;
    for (int k = 0; k <= samples; ++k) brute = std::min(brute, to_segment(p0 + (p1 - p0) * (double(k) / samples), q0, q1));
    const double err = posetween::detail::norm(p1 - p0) / samples + 1e-9 * (1 + posetween::detail::norm(p0));
    const bool meets = chains_meet(one_capsule(p0, p1, ra), one_capsule(q0, q1, rb), gap);
    if (brute < ra + rb + gap - 1e-12 * (1 + posetween::detail::norm(p0))) {
      CHECK(meets);
      ++near;
    } else if (brute - err > ra + rb + gap) {
      CHECK_FALSE(meets);
      ++far;
    }
    // A sphere (one sample) against the capsule: the same rule.
    const sweep_chain ball = point_chain(q0, rb);
    const double d = to_segment(q0, p0, p1);
    if (std::abs(d - (ra + rb + gap)) > 1e-9 * (1 + posetween::detail::norm(p0)))
      CHECK(chains_meet(one_capsule(p0, p1, ra), ball, gap) == (d < ra + rb + gap));
  }
  CHECK(near > 300);
  CHECK(far > 300);
}

TEST_CASE("schedule: two sweeps meet in time only where their capsules meet while both hold their bodies",
          "[stages][plan]") {
  // Along x from -8 to 8 over its window (16 capsules of 1 unit, each held
  // for a sixteenth of it), and one along y crossing it at the origin.
  const auto line = [](const vec3d& from, const vec3d& to) {
    sweep_chain c;
    for (int k = 0; k <= 16; ++k) c.at.push_back(from + (to - from) * (k / 16.0));
    c.radius.assign(16, 0.25);
    c.lo = glm::min(from, to) - vec3d(0.25);
    c.hi = glm::max(from, to) + vec3d(0.25);
    return c;
  };
  const sweep_chain east = line(vec3d(-8, 0, 0), vec3d(8, 0, 0)), north = line(vec3d(0, -8, 0), vec3d(0, 8, 0));
  const double gap = 0.01;
  REQUIRE(chains_meet(east, north, gap));
  // Both at the crossing halfway through their windows: they meet.
  CHECK(chains_meet_in_time(east, 0, 1, north, 0, 1, gap));
  CHECK(chains_meet_in_time(east, 0, 1, north, 0.1, 1, gap));  // capsules 7-8 of each still overlap in time
  // North a whole window later (east is at its end, 8 units off, then):
  // never at once. A quarter window later, still not (east is 4 past).
  CHECK_FALSE(chains_meet_in_time(east, 0, 1, north, 1, 1, gap));
  CHECK_FALSE(chains_meet_in_time(east, 0, 1, north, 0.25, 1, gap));
  CHECK_FALSE(chains_meet_in_time(north, 0.25, 1, east, 0, 1, gap));  // symmetric
  // A body at rest on east's path (a sphere: held at all times) meets it
  // whenever; one that ends its window there (its last capsule is held
  // after it too) meets east however late east passes.
  CHECK(chains_meet_in_time(east, 5, 1, point_chain(vec3d(3, 0, 0), 0.3), 0, 1, gap));
  const sweep_chain arrive = line(vec3d(3, -8, 0), vec3d(3, 0, 0));
  CHECK(chains_meet_in_time(east, 5, 1, arrive, 0, 1, gap));
  CHECK_FALSE(chains_meet_in_time(east, -5, 1, arrive, 0, 1, gap));  // east passed before it set off
}

TEST_CASE("schedule: the chain grid lists every chain that may meet one, inside its box and out", "[stages][plan]") {
  std::mt19937_64 g(32);
  std::uniform_real_distribution<double> u(-1, 1);
  // Chains of 1 to 40 capsules wandering over [-10, 10]^3 and, a fifth of
  // them, out to 30 (past the grid's box: its border cells take them).
  std::vector<sweep_chain> chains;
  for (int c = 0; c < 300; ++c) {
    const double reach = c % 5 == 0 ? 30 : 10;
    vec3d p(u(g) * reach, u(g) * reach, u(g) * reach);
    if (c % 7 == 0) {
      chains.push_back(point_chain(p, 0.5 * (u(g) + 1.2)));
      continue;
    }
    sweep_chain k;
    k.at = {p};
    const int n = 1 + int(g() % 40);
    for (int i = 0; i < n; ++i) {
      p += vec3d(u(g), u(g), u(g)) * 2.0;
      k.at.push_back(p);
      k.radius.push_back(0.3 * (u(g) + 1.2));
    }
    k.lo = k.hi = k.at[0];
    for (int i = 0; i < n; ++i)
      for (const vec3d& x : {k.at[i], k.at[i + 1]}) k.lo = glm::min(k.lo, x - vec3d(k.radius[i])), k.hi = glm::max(k.hi, x + vec3d(k.radius[i]));
    chains.push_back(k);
  }
  box world;
  world.add(vec3d(0), 10);
  chain_grid grid(world, 0.4, chains.size());  // fine cells: a pair within the gap often spans two
  for (std::size_t c = 0; c < chains.size(); ++c) grid.file(c, chains[c]);
  // Filed again elsewhere: only the new place counts.
  for (std::size_t c = 0; c < chains.size(); c += 3) {
    for (vec3d& x : chains[c].at) x += vec3d(3, -2, 1);
    chains[c].lo += vec3d(3, -2, 1), chains[c].hi += vec3d(3, -2, 1);
    grid.file(c, chains[c]);
  }
  std::size_t meeting = 0, listed = 0;
  for (std::size_t a = 0; a < chains.size(); ++a) {
    const double gap = 0.1 * (a % 4);
    const std::vector<std::size_t> near = grid.near(chains[a], gap);
    CHECK(std::is_sorted(near.begin(), near.end()));
    listed += near.size();
    for (std::size_t b = 0; b < chains.size(); ++b) {
      const bool meet = chains_meet(chains[a], chains[b], gap);
      if (a < 40) {  // two chains meet where two of their capsules do
        bool any = false;
        for (std::size_t i = 0; i < chains[a].radius.size(); ++i)
          for (std::size_t j = 0; j < chains[b].radius.size(); ++j) {
            const auto piece = [](const sweep_chain& c, std::size_t k) {
              return c.at.size() > 1 ? one_capsule(c.at[k], c.at[k + 1], c.radius[k]) : c;
            };
            any = any || chains_meet(piece(chains[a], i), piece(chains[b], j), gap);
          }
        CHECK(meet == any);
      }
      if (!meet) continue;
      ++meeting;
      INFO("chain " << a << " meets chain " << b);
      CHECK(std::binary_search(near.begin(), near.end(), b));
    }
  }
  INFO(meeting << " meeting pairs, " << listed << " listed");
  CHECK(meeting > 1000);
  CHECK(listed * 10 < chains.size() * chains.size());  // a grid, not a list of everything (6,549 of 90,000)
}

namespace {

/// Bodies of one part each, about one pivot, for body_shapes.
struct body_scene {
  mesh start;
  std::vector<part> parts;
  std::vector<body> bodies;
  vec3d base;
  void add(const std::vector<vec3d>& points, const std::vector<std::vector<std::uint32_t>>& faces) {
    const std::uint32_t first = std::uint32_t(start.positions.size());
    part p;
    body b;
    for (const vec3d& q : points) {
      p.vertices.push_back(std::uint32_t(start.positions.size()));
      b.vertices.push_back(p.vertices.back());
      start.positions.push_back(base + q);
    }
    for (const auto& f : faces) {
      p.faces.push_back(std::uint32_t(start.face_sizes.size()));
      start.face_sizes.push_back(std::uint32_t(f.size()));
      for (const std::uint32_t k : f) start.face_indices.push_back(first + k);
    }
    b.parts = {parts.size()};
    b.pivot = base;
    parts.push_back(p);
    bodies.push_back(b);
  }
  /// The shapes into `out`; false in a build without FCL.
  bool shapes(std::optional<body_shapes>& out) const {
    try {
      out.emplace(start, parts, bodies, 1e-9);
    } catch (const usage_error&) {
      WARN("this build has no FCL");
      return false;
    }
    return true;
  }
};

const std::vector<std::vector<std::uint32_t>> cube_faces = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                                            {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};

std::vector<vec3d> box_points(const vec3d& size) {
  std::vector<vec3d> out;
  for (int c = 0; c < 8; ++c) out.push_back(vec3d(c & 1 ? 0.5 : -0.5, c & 2 ? 0.5 : -0.5, c & 4 ? 0.5 : -0.5) * size);
  return out;
}

/// A turn about `pivot` by up to 3 rad about a random axis, then a shift of up to `shift` along each axis.
rigidd random_pose(std::mt19937_64& g, const vec3d& pivot, double shift) {
  std::uniform_real_distribution<double> u(-1, 1);
  rigidd x = rigidd::about(quatd::from_axis_angle({u(g), u(g), u(g)}, 3 * u(g)), pivot);
  x.translation += vec3d(u(g), u(g), u(g)) * shift;
  return x;
}

}  // namespace

TEST_CASE("schedule: closeness answers what apart does at both gaps, in one query", "[stages][plan]") {
  // A unit box and a thin plate (a box 0.02 thick), far from the origin.
  body_scene scene{{}, {}, {}, vec3d(3e4, -1e4, 2e4)};
  scene.add(box_points({1, 1, 1}), cube_faces);
  scene.add(box_points({2, 2, 0.02}), cube_faces);
  std::optional<body_shapes> shapes;
  if (!scene.shapes(shapes)) return;
  std::mt19937_64 g(33);
  std::uniform_real_distribution<double> u(-1, 1);
  int seen[3] = {0, 0, 0};
  for (int trial = 0; trial < 4000; ++trial) {
    const rigidd ya = random_pose(g, scene.base, 0), yb = random_pose(g, scene.base, 1.6);
    const double loose = 0.4 * (u(g) + 1), tight = trial % 5 == 0 ? loose * 1.5 : loose * (u(g) + 1) / 4;
    const int want = shapes->apart(0, ya, 1, yb, loose) ? 0 : shapes->apart(0, ya, 1, yb, tight) ? 1 : 2;
    const int got = shapes->closeness(0, ya, 1, yb, loose, tight);
    INFO("trial " << trial << ": loose " << loose << ", tight " << tight);
    CHECK(got == want);
    ++seen[want];
  }
  CHECK(seen[0] > 200);
  CHECK(seen[1] > 200);
  CHECK(seen[2] > 200);
}

TEST_CASE("schedule: the hulls answer what the bounding volumes' walk answers", "[stages][plan]") {
  // Bodies of few vertices, far from the origin: closed convex ones (a
  // box, a thin plate, a tetrahedron, a triangle seen from both sides, a
  // large box that the others fit inside), and others whose hull is more
  // than their triangles (an L-shaped prism, a box without its lid, one
  // triangle).
  body_scene scene{{}, {}, {}, vec3d(3e4, -1e4, 2e4)};
  scene.add(box_points({1, 1, 1}), cube_faces);
  scene.add(box_points({2, 2, 0.02}), cube_faces);
  scene.add({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}});
  scene.add({{0, 0, 0}, {1.5, 0, 0}, {0, 1.5, 0.3}}, {{0, 1, 2}, {0, 2, 1}});
  scene.add(box_points({3, 3, 3}), cube_faces);
  // An L in x and y, 0.5 deep in z: its hull fills the corner.
  const std::vector<vec3d> l2d = {{0, 0, 0}, {1, 0, 0}, {1, 0.3, 0}, {0.3, 0.3, 0}, {0.3, 1, 0}, {0, 1, 0}};
  std::vector<vec3d> l3d;
  for (const double z : {0.0, 0.5})
    for (const vec3d& q : l2d) l3d.push_back(q + vec3d(0, 0, z));
  std::vector<std::vector<std::uint32_t>> l_faces = {{0, 5, 4, 3, 2, 1}, {6, 7, 8, 9, 10, 11}};
  for (std::uint32_t i = 0; i < 6; ++i) l_faces.push_back({i, (i + 1) % 6, (i + 1) % 6 + 6, i + 6});
  scene.add(l3d, l_faces);
  scene.add(box_points({1, 1, 1}), {cube_faces.begin(), cube_faces.end() - 1});
  scene.add({{0, 0, 0}, {1.5, 0, 0}, {0, 1.5, 0.3}}, {{0, 1, 2}});
  std::optional<body_shapes> shapes;
  if (!scene.shapes(shapes)) return;
  std::mt19937_64 g(34);
  std::uniform_real_distribution<double> u(-1, 1);
  int seen[3] = {0, 0, 0};
#ifdef __SANITIZE_ADDRESS__
  const int trials = 2000;  // FCL's walk unoptimised under the sanitizers: 30x slower
#else
  const int trials = 20000;
#endif
  for (int trial = 0; trial < trials; ++trial) {
    const std::size_t n = scene.bodies.size(), a = std::size_t(trial) % n, b = std::size_t(trial / 7) % n;
    const rigidd ya = random_pose(g, scene.base, 0), yb = random_pose(g, scene.base, trial % 3 == 0 ? 0.5 : 2.0);
    const double loose = 0.4 * (u(g) + 1), tight = trial % 5 == 0 ? loose : loose * (u(g) + 1) / 4;
    shapes->use_hulls(false);
    const int want = shapes->closeness(a, ya, b, yb, loose, tight);
    const bool apart = shapes->apart(a, ya, b, yb, tight);
    shapes->use_hulls(true);
    INFO("trial " << trial << ": bodies " << a << " and " << b << ", loose " << loose << ", tight " << tight);
    CHECK(shapes->closeness(a, ya, b, yb, loose, tight) == want);
    CHECK(shapes->apart(a, ya, b, yb, tight) == apart);
    ++seen[want];
  }
  INFO(shapes->hull_answers() << " answered by the hulls");
  CHECK(seen[0] > trials / 20);
  CHECK(seen[1] > trials / 20);
  CHECK(seen[2] > trials / 20);
  CHECK(shapes->hull_answers() > std::size_t(trials) / 2);  // of 2 * trials queries (16,246 of 40,000)

}
