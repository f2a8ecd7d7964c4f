#include <catch2/catch.hpp>

#include "test_util.hpp"

using namespace posetween;
using namespace pt_test;

namespace {

template <class T> rigid<T> random_pose(double scale = 5) {
  return {to<T>(random_rotation()), to<T>(random_vector(scale))};
}

std::vector<double> random_times(std::size_t n, double lo = 0.2, double hi = 3) {
  std::vector<double> t{uniform(-2, 2)};
  for (std::size_t i = 1; i < n; ++i) t.push_back(t.back() + uniform(lo, hi));
  return t;
}

template <class T> std::vector<T> as(const std::vector<double>& v) { return std::vector<T>(v.begin(), v.end()); }

/// The left limit of f at t: f at the largest double below t.
double before(double t) { return std::nextafter(t, -1e300); }

/// Keys of the kinds that break splines: random, steps near a half turn,
/// repeated rotations, very uneven times.
std::vector<std::pair<std::vector<rigidd>, std::vector<double>>> adversarial_sets() {
  std::vector<std::pair<std::vector<rigidd>, std::vector<double>>> sets;
  for (int s = 0; s < 5; ++s) {
    std::vector<rigidd> k;
    for (int i = 0; i < 8; ++i) k.push_back(random_pose<double>());
    sets.emplace_back(k, random_times(8));
  }
  {  // steps of pi - 1e-6 about changing axes
    std::vector<rigidd> k{random_pose<double>()};
    for (int i = 0; i < 7; ++i)
      k.push_back({k.back().rotation * quatd::from_axis_angle(random_unit(), M_PI - 1e-6), random_vector(5)});
    sets.emplace_back(k, random_times(8));
  }
  {  // repeated rotations (zero steps) between moves
    std::vector<rigidd> k;
    const quatd q = random_rotation(), r = random_rotation();
    for (const quatd& x : {q, q, r, r, r, q}) k.push_back({x, random_vector(5)});
    sets.emplace_back(k, random_times(6));
  }
  {  // very uneven times: 1e-3 next to 50
    std::vector<rigidd> k;
    for (int i = 0; i < 7; ++i) k.push_back({i == 0 ? random_rotation() : k.back().rotation * quatd::from_axis_angle(random_unit(), 1.2), random_vector(5)});
    sets.emplace_back(k, std::vector<double>{0, 1e-3, 50, 50.002, 51, 120, 120.5});
  }
  return sets;
}

double extent(const std::vector<rigidd>& keys) {
  double e = 1;
  for (const auto& a : keys)
    for (const auto& b : keys) e = std::max(e, dist(a.translation, b.translation));
  return e;
}

}  // namespace

TEMPLATE_TEST_CASE("path: two linear keys are exactly interpolate", "[path]", float, double) {
  using T = TestType;
  for (motion m : {motion::decoupled, motion::screw}) {
    for (int i = 0; i < 50; ++i) {
      const rigid<T> a = random_pose<T>(), b = random_pose<T>();
      path_options<T> o;
      o.segment_motion = m;
      o.pivot = to<T>(random_vector(2));
      const T t0 = T(uniform(-3, 3)), t1 = t0 + T(uniform(0.5, 9));
      const auto p = make_path<T>({a, b}, {t0, t1}, o);
      REQUIRE(p);
      for (int k = 0; k <= 20; ++k) {
        // The fraction as the path computes it (in double for float), and
        // the last key itself at k = 20.
        const T t = k == 20 ? t1 : t0 + (t1 - t0) * T(k) / T(20);
        const double u = k == 20 ? 1.0 : (double(t) - double(t0)) / (double(t1) - double(t0));
        const rigid<T> want = interpolate(a, b, T(u), m, o.pivot);
        const rigid<T> got = p.at(t);
        CHECK(got.rotation == want.rotation);
        CHECK(got.translation == want.translation);
      }
    }
  }
}

TEMPLATE_TEST_CASE("path: every key is hit, linear and smooth, both end conditions", "[path]", float, double) {
  using T = TestType;
  for (const auto& [keys_d, times_d] : adversarial_sets()) {
    std::vector<rigid<T>> keys;
    for (const auto& k : keys_d) keys.push_back({to<T>(k.rotation), to<T>(k.translation)});
    const auto times = as<T>(times_d);
    const double size = extent(keys_d);
    for (path_kind kind : {path_kind::linear, path_kind::smooth})
      for (end_condition ends : {end_condition::chord, end_condition::natural}) {
        path_options<T> o;
        o.kind = kind;
        o.ends = ends;
        o.pivot = to<T>(random_vector(1));
        const auto p = make_path(keys, times, o);
        REQUIRE(p.status() == path_status::ok);
        double rot = 0, pos = 0;
        for (std::size_t i = 0; i < keys.size(); ++i) {
          const rigid<T> x = p.at(times[i]);
          rot = std::max(rot, rot_error(x.rotation, keys[i].rotation));
          pos = std::max(pos, dist(x.translation, keys[i].translation) / size);
        }
        CHECK(rot <= 1e-12);
        CHECK(pos <= 1e-12);
      }
  }
}

TEST_CASE("path: smooth is C2 at every interior key (rates and accelerations continuous)", "[path]") {
  double worst_w = 0, worst_a = 0, worst_v = 0, worst_pa = 0;
  for (const auto& [keys, times] : adversarial_sets()) {
    for (end_condition ends : {end_condition::chord, end_condition::natural}) {
      path_options<double> o;
      o.kind = path_kind::smooth;
      o.ends = ends;
      o.pivot = random_vector(1);
      const auto p = make_path(keys, times, o);
      REQUIRE(p);
      double max_a = 0, max_pa = 0;
      for (std::size_t i = 0; i + 1 < times.size(); ++i)
        for (int k = 0; k <= 10; ++k) {
          const double t = times[i] + (times[i + 1] - times[i]) * k / 10.0;
          max_a = std::max(max_a, detail::norm(p.angular_acceleration(t)));
          max_pa = std::max(max_pa, detail::norm(p.pivot_acceleration(t)));
        }
      for (std::size_t i = 1; i + 1 < times.size(); ++i) {
        const double t = times[i], tb = before(t);
        const auto w = p.angular_velocity(t);
        worst_w = std::max(worst_w, detail::norm(w - p.angular_velocity(tb)) / (1 + detail::norm(w)));
        worst_a = std::max(worst_a, detail::norm(p.angular_acceleration(t) - p.angular_acceleration(tb)) / (1 + max_a));
        const auto v = p.pivot_velocity(t);
        worst_v = std::max(worst_v, detail::norm(v - p.pivot_velocity(tb)) / (1 + detail::norm(v)));
        worst_pa = std::max(worst_pa, detail::norm(p.pivot_acceleration(t) - p.pivot_acceleration(tb)) / (1 + max_pa));
      }
    }
  }
  INFO("angular velocity jump " << worst_w << ", acceleration " << worst_a << "; pivot " << worst_v << ", " << worst_pa);
  CHECK(worst_w <= 1e-9);
  CHECK(worst_a <= 1e-6);
  CHECK(worst_v <= 1e-9);
  CHECK(worst_pa <= 1e-6);
}

TEST_CASE("path: the derivatives are those of the pose (finite differences)", "[path]") {
  const auto [keys, times] = adversarial_sets()[0];
  for (path_kind kind : {path_kind::linear, path_kind::smooth})
    for (motion m : {motion::decoupled, motion::screw}) {
      path_options<double> o;
      o.kind = kind;
      o.segment_motion = m;
      o.pivot = random_vector(1);
      o.ease = easingd::ease();
      const auto p = make_path(keys, times, o);
      REQUIRE(p);
      for (std::size_t i = 0; i + 1 < times.size(); ++i)
        for (double f : {0.13, 0.5, 0.77}) {
          const double t = times[i] + (times[i + 1] - times[i]) * f, h = 1e-6;
          const quatd q0 = p.at(t - h).rotation, q1 = p.at(t + h).rotation;
          // omega ~ log(q1 q0*) / 2h, world frame
          const vec3<double> w = log(q1 * q0.conjugate()) / (2 * h);
          CHECK(dist(w, p.angular_velocity(t)) <= 1e-6 * (1 + detail::norm(w)));
          const vec3<double> v = (p.pivot_at(t + h) - p.pivot_at(t - h)) / (2 * h);
          CHECK(dist(v, p.pivot_velocity(t)) <= 1e-6 * (1 + detail::norm(v)));
          const vec3<double> a = (p.pivot_velocity(t + h) - p.pivot_velocity(t - h)) / (2 * h);
          CHECK(dist(a, p.pivot_acceleration(t)) <= 1e-5 * (1 + detail::norm(a)));
          const vec3<double> al = (p.angular_velocity(t + h) - p.angular_velocity(t - h)) / (2 * h);
          CHECK(dist(al, p.angular_acceleration(t)) <= 1e-5 * (1 + detail::norm(al)));
        }
    }
}

TEMPLATE_TEST_CASE("path: a constant-rate screw sampled at uneven times comes back exactly", "[path]", float, double) {
  using T = TestType;
  const vec3<double> axis = random_unit(), velocity = random_vector(3);
  const double rate = 0.9;  // rad per unit time: steps below pi
  const quatd q0 = random_rotation();
  const vec3<double> c = random_vector(1), c0 = random_vector(4);
  auto truth = [&](double t) {
    const quatd q = quatd::from_axis_angle(axis, rate * t) * q0;
    return rigidd{q, c0 + velocity * t - q.rotate(c)};  // the pivot c moves at constant velocity
  };
  const std::vector<double> times{0, 0.3, 1.9, 2.0, 4.4, 5.1, 7.9};
  std::vector<rigid<T>> keys;
  for (double t : times) keys.push_back({to<T>(truth(t).rotation), to<T>(truth(t).translation)});
  for (path_kind kind : {path_kind::linear, path_kind::smooth})
    for (end_condition ends : {end_condition::chord, end_condition::natural}) {
      path_options<T> o;
      o.kind = kind;
      o.ends = ends;
      o.pivot = to<T>(c);
      const auto p = make_path(keys, as<T>(times), o);
      REQUIRE(p);
      double rot = 0, pos = 0;
      for (int k = 0; k <= 400; ++k) {
        const double t = 7.9 * k / 400;
        const rigidd want = truth(t);
        const rigid<T> got = p.at(T(t));
        rot = std::max(rot, rot_error(got.rotation, want.rotation));
        pos = std::max(pos, dist(got.apply(to<T>(c)), want.apply(c)));
      }
      CHECK(rot <= tol<T>(1e-10, 1e-6));  // float: the keys carry float rounding
      CHECK(pos <= tol<T>(1e-10, 4e-6));
    }
}

TEST_CASE("path: moving the world frame moves the path", "[path]") {
  // Rounding grows with the angle a segment turns through: keys 1e-3 apart
  // in time next to keys 50 apart make the smooth path spin through
  // thousands of radians. The bound is 1e-12 rad per turn travelled.
  for (const auto& [keys, times] : adversarial_sets()) {
    const rigidd g = random_pose<double>(100);
    std::vector<rigidd> moved;
    for (const auto& k : keys) moved.push_back(g * k);
    for (path_kind kind : {path_kind::linear, path_kind::smooth}) {
      path_options<double> o;
      o.kind = kind;
      o.pivot = random_vector(1);
      const auto a = make_path(keys, times, o), b = make_path(moved, times, o);
      REQUIRE((a && b));
      const double size = extent(moved) + 100;
      double rot = 0, pos = 0;
      for (std::size_t i = 0; i + 1 < times.size(); ++i) {
        const int n = 200;
        const double h = (times[i + 1] - times[i]) / n;
        double turned = 0;
        for (int k = 0; k < n; ++k) turned += detail::norm(a.angular_velocity(times[i] + (k + 0.5) * h)) * h;
        const double scale = 1 + turned / (2 * M_PI);
        for (int k = 0; k < 10; ++k) {
          const double t = times[i] + (times[i + 1] - times[i]) * k / 10.0;
          const rigidd want = g * a.at(t), got = b.at(t);
          rot = std::max(rot, rot_error(got.rotation, want.rotation) / scale);
          pos = std::max(pos, dist(got.translation, want.translation) / size / scale);
        }
      }
      CHECK(rot <= 1e-12);
      CHECK(pos <= 1e-12);
    }
  }
}

TEST_CASE("path: extra turns, linear and smooth, near and past a half turn", "[path]") {
  const quatd a = random_rotation();
  const vec3<double> axis = random_unit();
  for (double theta : {0.3, M_PI / 2, M_PI - 1e-7, M_PI})
    for (int turns : {1, -1, 2, -2}) {
      const quatd b = a * quatd::from_axis_angle(axis, theta);  // body axis
      const std::vector<rigidd> keys{{a, vec3<double>(0)}, {b, vec3<double>(1, 2, 3)}};
      const double total = std::abs(theta + 2 * M_PI * turns);
      for (path_kind kind : {path_kind::linear, path_kind::smooth}) {
        path_options<double> o;
        o.kind = kind;
        o.turns = {turns};
        const auto p = make_path(keys, std::vector<double>{0, 2}, o);
        REQUIRE(p);
        // The angle travelled: the integral of the angular speed.
        double travelled = 0;
        const int n = 4000;
        for (int k = 0; k < n; ++k) travelled += detail::norm(p.angular_velocity(2.0 * (k + 0.5) / n)) * 2.0 / n;
        CHECK(std::abs(travelled - total) <= 1e-6 * total);
        CHECK(rot_error(p.at(2.0).rotation, b) <= 1e-12);
        CHECK(rot_error(p.at(0.0).rotation, a) <= 1e-12);
        if (kind == path_kind::linear) {  // constant speed, and the right rotation mid-way
          CHECK(std::abs(detail::norm(p.angular_velocity(0.7)) - total / 2) <= 1e-12 * total);
          const quatd mid = a * exp(log(quatd::from_axis_angle(axis, theta)) / std::max(theta, 1e-300) *
                                    (theta + 2 * M_PI * turns) * 0.35);
          CHECK(rot_error(p.at(0.7).rotation, mid) <= 1e-12);
        }
      }
    }
  // A three-key smooth path whose middle segment goes the long way stays C2.
  const std::vector<rigidd> keys{{a, vec3<double>(0)}, {a * quatd::from_axis_angle(axis, 2.0), vec3<double>(1, 0, 0)},
                                 {a * quatd::from_axis_angle(axis, 2.5), vec3<double>(2, 1, 0)}};
  path_options<double> o;
  o.kind = path_kind::smooth;
  o.turns = {0, -1};
  const auto p = make_path(keys, std::vector<double>{0, 1, 2}, o);
  REQUIRE(p);
  CHECK(detail::norm(p.angular_velocity(1) - p.angular_velocity(before(1))) <= 1e-9 * (1 + detail::norm(p.angular_velocity(1))));
  CHECK(rot_error(p.at(2).rotation, keys[2].rotation) <= 1e-12);
}

TEST_CASE("path: easing starts and stops each segment at its key", "[path]") {
  const auto [keys, times] = adversarial_sets()[0];
  for (path_kind kind : {path_kind::linear, path_kind::smooth}) {
    path_options<double> o;
    o.kind = kind;
    o.ease = easingd::ease_in_out();
    o.pivot = random_vector(1);
    const auto p = make_path(keys, times, o);
    REQUIRE(p);
    for (std::size_t i = 0; i < times.size(); ++i) {
      CHECK(rot_error(p.at(times[i]).rotation, keys[i].rotation) <= 1e-12);
      CHECK(detail::norm(p.angular_velocity(times[i])) <= 1e-9);
      CHECK(detail::norm(p.pivot_velocity(times[i])) <= 1e-9);
      if (i > 0) CHECK(detail::norm(p.angular_velocity(before(times[i]))) <= 1e-6);
    }
    // In between it moves, with the warp's shape: linear segments reach the
    // eased fraction of their turn.
    if (kind == path_kind::linear) {
      const double t = times[0] + 0.25 * (times[1] - times[0]);
      const rigidd want = interpolate(keys[0], keys[1], easingd::ease_in_out()(0.25), motion::decoupled, o.pivot);
      CHECK(rot_error(p.at(t).rotation, want.rotation) <= 1e-14);
    }
  }
}

TEST_CASE("path: t is clamped outside the keys' times", "[path]") {
  const auto [keys, times] = adversarial_sets()[0];
  for (path_kind kind : {path_kind::linear, path_kind::smooth}) {
    path_options<double> o;
    o.kind = kind;
    const auto p = make_path(keys, times, o);
    CHECK(rot_error(p.at(times.front() - 5).rotation, keys.front().rotation) == 0);
    CHECK(rot_error(p.at(times.back() + 5).rotation, keys.back().rotation) <= 1e-15);
    CHECK(detail::norm(p.angular_velocity(times.back() + 5)) == 0);
    CHECK(detail::norm(p.pivot_velocity(times.front() - 1)) == 0);
  }
}

TEST_CASE("path: bad input comes back as a status", "[path]") {
  const rigidd a = random_pose<double>(), b = random_pose<double>();
  using v = std::vector<double>;
  CHECK(make_path<double>({a}, v{0}).status() == path_status::too_few_keys);
  CHECK(make_path<double>({}, v{}).status() == path_status::too_few_keys);
  CHECK(make_path<double>({a, b}, v{0}).status() == path_status::size_mismatch);
  CHECK(make_path<double>({a, b, a}, v{0, 1, 1}).status() == path_status::times_not_increasing);
  CHECK(make_path<double>({a, b}, v{1, 0}).status() == path_status::times_not_increasing);
  CHECK(make_path<double>({a, b}, v{0, NAN}).status() == path_status::non_finite);
  rigidd bad = b;
  bad.translation.y = INFINITY;
  CHECK(make_path<double>({a, bad}, v{0, 1}).status() == path_status::non_finite);
  path_options<double> o;
  o.turns = {1, 0};
  CHECK(make_path<double>({a, b}, v{0, 1}, o).status() == path_status::turns_mismatch);
  o.turns = {1};
  CHECK(make_path<double>({a, a}, v{0, 1}, o).status() == path_status::undefined_turn_axis);
  o.pivot.x = NAN;
  o.turns.clear();
  CHECK(make_path<double>({a, b}, v{0, 1}, o).status() == path_status::non_finite);
  // One Newton step is not enough for a hard smooth path.
  const auto [keys, times] = adversarial_sets()[0];
  path_options<double> s;
  s.kind = path_kind::smooth;
  s.max_iterations = 1;
  CHECK(make_path(keys, times, s).status() == path_status::not_converged);
  s.max_iterations = 50;
  const auto p = make_path(keys, times, s);
  CHECK(p.status() == path_status::ok);
  CHECK(p.iterations() <= 10);
  CHECK(std::string(to_string(path_status::not_converged)) == "not_converged");
  // Found by the fuzzer (fuzz/regressions/path): natural ends, keys near
  // half turns, times 0.01 s apart next to 10 s apart: 158 iterations, past
  // the old default of 50.
  {
    std::vector<rigidd> hard = {
        {quatd{0.653737128, -0.374125212, 0.657767534, 0}.normalized(), {-584.313721, -578.155518, -1000}},
        {quatd{-0.58941406, -0.552432299, 0.589414656, 0}.normalized(), {-239.215683, -239.222717, -239.215729}},
        {quatd{0.607242346, -0.512360692, 0.607242346, 0}.normalized(), {-579.901917, 1000, -1000}},
        {quatd{0.109998979, -0.703863978, 0.0690062791, -0.698365152}.normalized(), {1000, -1000, -999.963989}}};
    path_options<double> n;
    n.kind = path_kind::smooth;
    n.ends = end_condition::natural;
    const v at{-2.421875, -2.4118750095367432, 7.5881252288818359, 17.588125228881836};
    const auto hp = make_path(hard, at, n);
    REQUIRE(hp.status() == path_status::ok);
    CHECK(hp.iterations() > 50);
    for (std::size_t i = 0; i < hard.size(); ++i) CHECK(angle_between(hp.at(at[i]).rotation, hard[i].rotation) <= 1e-12);
  }
}

TEST_CASE("path: 10,000 smooth keys", "[path]") {
  std::vector<rigidd> keys{random_pose<double>()};
  for (int i = 1; i < 10000; ++i)
    keys.push_back({keys.back().rotation * quatd::from_axis_angle(random_unit(), uniform(0, 3)), random_vector(50)});
  const auto times = random_times(10000, 0.01, 2);
  path_options<double> o;
  o.kind = path_kind::smooth;
  const auto p = make_path(keys, times, o);
  REQUIRE(p);
  double rot = 0, jump = 0;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    rot = std::max(rot, rot_error(p.at(times[i]).rotation, keys[i].rotation));
    if (i > 0 && i + 1 < keys.size()) {
      const auto w = p.angular_velocity(times[i]);
      jump = std::max(jump, detail::norm(w - p.angular_velocity(before(times[i]))) / (1 + detail::norm(w)));
    }
  }
  INFO("iterations " << p.iterations());
  CHECK(rot <= 1e-12);
  CHECK(jump <= 1e-9);
}

TEST_CASE("path: the work of a smooth path is bounded", "[path]") {
  // Found by the fuzzer (fuzz/regressions/path/large-turns-at-uneven-rates):
  // thousands of extra turns made thousands of knots, each Newton iteration
  // over all of them, up to 1,000 iterations: 0.93 s to build 6 keys.
  const std::vector<rigidd> keys{rigidd::identity(), {quatd::from_axis_angle({0, 0, 1}, 1.0), {1, 0, 0}},
                                 {quatd::from_axis_angle({1, 0, 0}, 2.0), {2, 0, 0}}};
  const std::vector<double> times{0, 1, 30};
  path_options<double> o;
  o.kind = path_kind::smooth;
  o.turns = {1500, -1500};  // about 6,000 knots: more than max_turn_knots
  const auto refused = make_path(keys, times, o);
  CHECK(refused.status() == path_status::too_many_turns);
  CHECK(std::string(to_string(path_status::too_many_turns)) == "too_many_turns");
  o.turns = {900, 3};  // about 1,800 knots: built, through its keys, within the work bound
  const auto built = make_path(keys, times, o);
  REQUIRE(built.status() == path_status::ok);
  CHECK(built.knots() > 1800);
  CHECK(std::size_t(built.iterations()) * built.knots() <= o.max_work);
  for (std::size_t i = 0; i < keys.size(); ++i)
    CHECK(angle_between(built.at(times[i]).rotation, keys[i].rotation) <= 1e-9);
  // a linear path takes any number of turns (no knots)
  o.kind = path_kind::linear;
  o.turns = {1000000, -1000000};
  CHECK(make_path(keys, times, o).status() == path_status::ok);
  CHECK(make_path(keys, times, o).knots() == 0);
}
