// libFuzzer target: slerp, nlerp, pow and interpolate, in float and double.
// Contract mode, on unit quaternions (axis-aligned, half turns, near the
// identity, q against -q): unit results; exactly a at t = 0 and +-b at
// t = 1; slerp at constant angular speed (the angle from a is t times the
// whole angle); interpolate lands on both ends and keeps unit rotations.
// Robustness mode: arbitrary quaternions and t: a refused precondition or
// any result, but no crash or sanitizer report.
#include "../maths_input.hpp"

namespace {

using namespace posetween::scene::fuzz;
namespace pt = posetween;

template <class T> void contract(FuzzedDataProvider& in) {
  const pt::quat<T> a = unit_quat<T>(in);
  pt::quat<T> b = in.ConsumeBool() ? unit_quat<T>(in) : -a;
  if (in.ConsumeBool()) b = -b;
  const T t = T(in.ConsumeBool() ? tame(in, 0, 1) : tame(in, -2, 3));
  const double eps = std::numeric_limits<T>::epsilon();
  const pt::quat<T> s = pt::slerp(a, b, t);
  FUZZ_CHECK(unit(s, 16 * eps));
  FUZZ_CHECK(pt::slerp(a, b, T(0)) == a);
  const pt::quat<T> end = pt::slerp(a, b, T(1));
  FUZZ_CHECK(end == b || end == -b);
  // Constant speed, measured in double from the results in T.
  const double whole = double(pt::angle_between(wide(a), wide(b)));
  if (t >= T(0) && t <= T(1) && whole < 3.1) {
    const double part = double(pt::angle_between(wide(a), wide(s)));
    FUZZ_CHECK(std::abs(part - double(t) * whole) <= 64 * eps);
  }
  FUZZ_CHECK(unit(pt::nlerp(a, b, t), 16 * eps));
  FUZZ_CHECK(unit(pt::pow(a, t), 64 * eps));
  const pt::rigid<T> ra{a, tame_vec<T>(in, 1e3)}, rb{b, tame_vec<T>(in, 1e3)};
  const pt::vec3<T> pivot = tame_vec<T>(in, 1e3);
  for (const pt::motion m : {pt::motion::decoupled, pt::motion::screw}) {
    const pt::rigid<T> r = pt::interpolate(ra, rb, t, m, pivot);
    FUZZ_CHECK(unit(r.rotation, 1e3 * eps));
    FUZZ_CHECK(pt::detail::finite(r.translation));
    FUZZ_CHECK(pt::interpolate(ra, rb, T(0), m, pivot).rotation == a);
    const pt::rigid<T> e = pt::interpolate(ra, rb, T(1), m, pivot);
    FUZZ_CHECK((e.rotation == b || e.rotation == -b) && e.translation == rb.translation);
  }
}

template <class T> void robustness(FuzzedDataProvider& in) {
  any_values any{in};
  const pt::quat<T> a = any.quat<T>(), b = any.quat<T>();
  const T t = T(any());
  const pt::vec3<T> v = any.vec<T>();
  switch (in.ConsumeIntegralInRange<int>(0, 4)) {
    case 0: (void)pt::slerp(a, b, t); break;
    case 1: (void)pt::nlerp(a, b, t); break;
    case 2: (void)pt::pow(a, t); break;
    case 3: (void)pt::interpolate(pt::rigid<T>{a, v}, pt::rigid<T>{b, -v}, t, pt::motion::screw, v); break;
    default: (void)pt::interpolate(pt::rigid<T>{a, v}, pt::rigid<T>{b, -v}, t, pt::motion::decoupled, v); break;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return run_modes(data, size, contract<double>, contract<float>, robustness<double>, robustness<float>);
}
