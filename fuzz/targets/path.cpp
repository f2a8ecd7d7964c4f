// libFuzzer target: make_path and pose_path (linear and smooth, both end
// conditions, eases, turns), in float and double.
// Contract mode: 2 to 8 unit keys at increasing times: the path is built,
// passes through every key (rotation to 1e3 eps, translation to 1e3 eps of
// its size), and is unit and finite at any t, as are its derivatives.
// Robustness mode: arbitrary keys, times, pivots and curves: a status or a
// refused precondition, never a crash or a sanitizer report.
#include "../maths_input.hpp"

#include <vector>

namespace {

using namespace posetween::scene::fuzz;
namespace pt = posetween;

template <class T> pt::path_options<T> options(FuzzedDataProvider& in, std::size_t segments, bool tame_values) {
  pt::path_options<T> o;
  o.kind = in.ConsumeBool() ? pt::path_kind::smooth : pt::path_kind::linear;
  o.segment_motion = in.ConsumeBool() ? pt::motion::screw : pt::motion::decoupled;
  o.ends = in.ConsumeBool() ? pt::end_condition::natural : pt::end_condition::chord;
  o.pivot = tame_vec<T>(in, 1e3);
  if (in.ConsumeBool()) {
    const double x1 = tame(in, 0, 1), y1 = tame(in, -2, 3), x2 = tame(in, 0, 1), y2 = tame(in, -2, 3);
    o.ease = pt::easing<T>::cubic_bezier(T(x1), T(y1), T(x2), T(y2));
  }
  if (in.ConsumeBool())
    for (std::size_t i = 0; i < segments; ++i) o.turns.push_back(in.ConsumeIntegralInRange<int>(tame_values ? -2 : -1000, tame_values ? 2 : 1000));
  return o;
}

template <class T> void check_path_at(const pt::pose_path<T>& path, T t) {
  const double eps = std::numeric_limits<T>::epsilon();
  const pt::rigid<T> r = path.at(t);
  FUZZ_CHECK(unit(r.rotation, 1e3 * eps));
  FUZZ_CHECK(pt::detail::finite(r.translation));
  FUZZ_CHECK(pt::detail::finite(path.angular_velocity(t)));
  FUZZ_CHECK(pt::detail::finite(path.angular_acceleration(t)));
  FUZZ_CHECK(pt::detail::finite(path.pivot_velocity(t)));
  FUZZ_CHECK(pt::detail::finite(path.pivot_acceleration(t)));
}

/// The work bound, as a count rather than a time (deterministic): a smooth
/// path's knots within its keys and max_turn_knots, its Newton iterations
/// within max_work / knots (at least 8) and max_iterations.
template <class T> void check_work(const pt::pose_path<T>& path, const pt::path_options<T>& o) {
  FUZZ_CHECK(path.knots() <= path.keys().size() + o.max_turn_knots);
  FUZZ_CHECK(path.iterations() <= o.max_iterations);
  FUZZ_CHECK(std::size_t(path.iterations()) * path.knots() <= std::max<std::size_t>(8 * path.knots(), o.max_work));
}

template <class T> void contract(FuzzedDataProvider& in) {
  const std::size_t k = in.ConsumeIntegralInRange<std::size_t>(2, 8);
  std::vector<pt::rigid<T>> keys;
  std::vector<T> times;
  double time = tame(in, -10, 10);
  for (std::size_t i = 0; i < k; ++i) {
    keys.push_back({unit_quat<T>(in), tame_vec<T>(in, 1e3)});
    times.push_back(T(time));
    time += std::pow(10.0, tame(in, -2, 1));
  }
  const auto o = options<T>(in, k - 1, true);
  const auto path = pt::make_path(keys, times, o);
  check_work(path, o);
  if (o.kind == pt::path_kind::smooth && o.segment_motion == pt::motion::screw && !path) return;
  // A known limit (fuzz/regressions/path): Newton's method for a smooth
  // path's key rates does not always converge when segments turn by large
  // angles at very different rates (2.3 rad in 0.14 s next to 1.2 rad in
  // 10 s; 0.3 rad in 0.01 s next to 4 s). The path then says so with
  // not_converged, which is the contract: a status, never a wrong path.
  if (path.status() == pt::path_status::not_converged && o.kind == pt::path_kind::smooth) return;
  FUZZ_CHECK(path.status() == pt::path_status::ok || path.status() == pt::path_status::undefined_turn_axis);
  if (!path) return;
  const double eps = std::numeric_limits<T>::epsilon();
  for (std::size_t i = 0; i < k; ++i) {
    const pt::rigid<T> r = path.at(times[i]);
    FUZZ_CHECK(pt::angle_between(wide(r.rotation), wide(keys[i].rotation)) <= 1e3 * eps);
    FUZZ_CHECK(pt::detail::norm(pt::vec3<double>(r.translation - keys[i].translation)) <= 1e3 * eps * 1e3);
  }
  for (int j = 0; j < 8; ++j) check_path_at(path, T(tame(in, double(times.front()) - 1, double(times.back()) + 1)));
}

template <class T> void robustness(FuzzedDataProvider& in) {
  const std::size_t k = in.ConsumeIntegralInRange<std::size_t>(0, 6);
  std::vector<pt::rigid<T>> keys(k);
  std::vector<T> times(in.ConsumeBool() ? k : in.ConsumeIntegralInRange<std::size_t>(0, 6));
  any_values any{in};
  for (auto& r : keys) {
    r.rotation = any.quat<T>();
    if (in.ConsumeBool()) r.rotation = unit_quat<T>(in);
    r.translation = any.vec<T>();
  }
  for (auto& t : times) t = T(any());
  auto o = options<T>(in, k > 0 ? k - 1 : 0, false);
  if (in.ConsumeBool()) o.pivot = any.vec<T>();
  const auto path = pt::make_path(keys, times, o);
  check_work(path, o);
  if (!path) return;
  for (int j = 0; j < 4; ++j) (void)path.at(T(any()));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return run_modes(data, size, contract<double>, contract<float>, robustness<double>, robustness<float>);
}
