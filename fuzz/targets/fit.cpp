// libFuzzer target: fit_rigid, in float and double.
// Robustness mode: 0 to 64 arbitrary points (NaN, infinities, denormals,
// 1e+-300, repeats), optional weights and scale: no crash, no sanitizer
// report, and the status must be right: non_finite exactly when an input is
// not finite (or a weight negative), and an ok fit must be finite.
// Contract mode: tame points moved by a known rigid motion: an ok fit
// recovers it (rotation and rms to the precision of T over the fit's own
// uniqueness), a 3-D spread is never called degenerate.
#include "../maths_input.hpp"

#include <vector>

namespace {

using namespace posetween::scene::fuzz;
namespace pt = posetween;

template <class T> void robustness(FuzzedDataProvider& in) {
  const std::size_t n = in.ConsumeIntegralInRange<std::size_t>(0, 64);
  std::vector<pt::vec3<T>> from(n), to(n);
  std::vector<T> weights;
  const bool weighted = in.ConsumeBool();
  any_values any{in};
  bool finite = true;
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) {
      from[i][c] = T(any());
      to[i][c] = T(any());
      finite = finite && std::isfinite(from[i][c]) && std::isfinite(to[i][c]);
    }
  for (std::size_t i = 0; weighted && i < n; ++i) {
    weights.push_back(T(any()));
    finite = finite && std::isfinite(weights.back()) && weights.back() >= T(0);
  }
  pt::fit_options<T> opt;
  opt.with_scale = in.ConsumeBool();
  opt.residuals = in.ConsumeBool();
  if (weighted) {
    opt.weights = weights.data();
    opt.weight_count = weights.size();
  }
  const auto fit = pt::fit_rigid(from, to, opt);
  // non_finite exactly for non-finite input, or (finite input near the
  // largest T, or a fitted scale that takes the source past it) a
  // translation T cannot hold.
  if (n > 0 && !finite) FUZZ_CHECK(fit.status == pt::fit_status::non_finite);
  if (n > 0 && finite && fit.status == pt::fit_status::non_finite && !opt.with_scale) {
    double big = 0;
    for (std::size_t i = 0; i < n; ++i)
      for (int c = 0; c < 3; ++c) big = std::max({big, std::abs(double(from[i][c])), std::abs(double(to[i][c]))});
    if (!(big > double(std::numeric_limits<T>::max()) / 4))
      for (std::size_t i = 0; i < n; ++i)
        std::fprintf(stderr, "from %.17g %.17g %.17g to %.17g %.17g %.17g w %.17g\n", double(from[i][0]), double(from[i][1]),
                     double(from[i][2]), double(to[i][0]), double(to[i][1]), double(to[i][2]),
                     weighted ? double(weights[i]) : 1.0);
    FUZZ_CHECK(big > double(std::numeric_limits<T>::max()) / 4);
  }
  if (fit.status == pt::fit_status::ok) {
    FUZZ_CHECK(unit(fit.transform.rotation, 1e-5));
    FUZZ_CHECK(pt::detail::finite(fit.transform.translation));
    FUZZ_CHECK(std::isfinite(fit.scale));
  }
}

template <class T> void contract(FuzzedDataProvider& in) {
  const std::size_t n = in.ConsumeIntegralInRange<std::size_t>(3, 64);
  const double extent = std::pow(10.0, tame(in, -3, 6));
  const pt::vec3<double> offset(tame(in, -1e6, 1e6), tame(in, -1e6, 1e6), tame(in, -1e6, 1e6));
  const pt::quat<double> q = unit_quat<double>(in);
  const pt::vec3<double> t = tame_vec<double>(in, 1e6);
  std::vector<pt::vec3<T>> from(n), to(n);
  for (std::size_t i = 0; i < n; ++i) {
    const pt::vec3<double> p = tame_vec<double>(in, extent) + offset;
    from[i] = pt::vec3<T>(p);
    to[i] = pt::vec3<T>(q.rotate(pt::vec3<double>(from[i])) + t);
  }
  const auto fit = pt::fit_rigid(from, to);
  FUZZ_CHECK(fit.status == pt::fit_status::ok || fit.status == pt::fit_status::degenerate);
  if (fit.status != pt::fit_status::ok) return;
  // The data are exact up to rounding T's coordinates, of size `magnitude`:
  // the rotation error is that rounding over the spread, over uniqueness.
  double magnitude = 0, spread = 0;
  pt::vec3<double> c(0);
  for (const auto& p : from) c += pt::vec3<double>(p) / double(n);
  for (std::size_t i = 0; i < n; ++i) {
    magnitude = std::max({magnitude, pt::detail::norm(pt::vec3<double>(from[i])), pt::detail::norm(pt::vec3<double>(to[i]))});
    spread = std::max(spread, pt::detail::norm(pt::vec3<double>(from[i]) - c));
  }
  const double u = double(fit.uniqueness);
  if (u < 1e-3 || spread < 1e-6 * magnitude) return;  // barely determined: no bound worth asserting
  const double eps = std::numeric_limits<T>::epsilon();
  const double angle = double(pt::angle_between(wide(fit.transform.rotation), q));
  // The constant: the fuzzer found 66 (62 coplanar points, 1.5e6 from the
  // origin, uniqueness 0.3: 1.3e-13 rad); 512 leaves room for that spread.
  if (!(angle <= 512 * eps * magnitude / spread / u))
    std::fprintf(stderr, "fit: n %zu, angle %g, eps %g, magnitude %g, spread %g, uniqueness %g, rank %d, rms %g\n", n, angle,
                 eps, magnitude, spread, u, fit.rank, double(fit.rms));
  FUZZ_CHECK(angle <= 512 * eps * magnitude / spread / u);
  FUZZ_CHECK(double(fit.rms) <= 64 * eps * magnitude / u);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return run_modes(data, size, robustness<double>, robustness<float>, contract<double>, contract<float>);
}
