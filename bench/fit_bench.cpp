// fit_rigid against Eigen::umeyama (the library a C++ user would reach for)
// on the same data, plus a plain read of the same arrays as the memory
// floor. Run: build/bench/fit_bench --benchmark_min_time=0.5
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>

#include <random>
#include <vector>

#include <posetween/fit.hpp>

namespace {

using namespace posetween;

template <class T> struct data_set {
  std::vector<vec3<T>> from, to;
  // Eigen wants 3 x N matrices; the same numbers, copied once here.
  Eigen::Matrix<T, 3, Eigen::Dynamic> efrom, eto;
};

template <class T> const data_set<T>& data(std::size_t n) {
  static std::vector<std::pair<std::size_t, data_set<T>>> cache;
  for (const auto& c : cache)
    if (c.first == n) return c.second;
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1, 1);
  const rigid<double> x{quat<double>::from_axis_angle({1, 2, 3}, 0.7), {3, -2, 1}};
  data_set<T> d;
  d.efrom.resize(3, Eigen::Index(n));
  d.eto.resize(3, Eigen::Index(n));
  for (std::size_t i = 0; i < n; ++i) {
    const vec3<double> p(u(rng), u(rng), u(rng));
    const vec3<double> q = x.apply(p) + vec3<double>(u(rng), u(rng), u(rng)) * 1e-3;
    d.from.emplace_back(T(p.x), T(p.y), T(p.z));
    d.to.emplace_back(T(q.x), T(q.y), T(q.z));
    d.efrom.col(Eigen::Index(i)) << T(p.x), T(p.y), T(p.z);
    d.eto.col(Eigen::Index(i)) << T(q.x), T(q.y), T(q.z);
  }
  cache.emplace_back(n, std::move(d));
  return cache.back().second;
}

template <class T> void bm_posetween(benchmark::State& state) {
  const auto& d = data<T>(std::size_t(state.range(0)));
  for (auto _ : state) {
    auto f = fit_rigid(d.from, d.to);
    benchmark::DoNotOptimize(f);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

template <class T> void bm_posetween_no_residuals(benchmark::State& state) {
  const auto& d = data<T>(std::size_t(state.range(0)));
  fit_options<T> o;
  o.residuals = false;
  for (auto _ : state) {
    auto f = fit_rigid(d.from, d.to, o);
    benchmark::DoNotOptimize(f);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

template <class T> void bm_eigen_umeyama(benchmark::State& state) {
  const auto& d = data<T>(std::size_t(state.range(0)));
  for (auto _ : state) {
    auto m = Eigen::umeyama(d.efrom, d.eto, false);
    benchmark::DoNotOptimize(m);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

// The floor: read every coordinate of both arrays once, into six
// independent sums (one chain of adds would measure add latency, not memory).
template <class T> void bm_read_floor(benchmark::State& state) {
  const auto& d = data<T>(std::size_t(state.range(0)));
  for (auto _ : state) {
    T s[6] = {};
    for (std::size_t i = 0; i < d.from.size(); ++i) {
      s[0] += d.from[i].x; s[1] += d.from[i].y; s[2] += d.from[i].z;
      s[3] += d.to[i].x; s[4] += d.to[i].y; s[5] += d.to[i].z;
    }
    benchmark::DoNotOptimize(s);
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void sizes(benchmark::internal::Benchmark* b) {
  for (long n : {3L, 8L, 100L, 1000L, 10000L, 1000000L}) b->Arg(n);
}

}  // namespace

BENCHMARK_TEMPLATE(bm_posetween, double)->Apply(sizes);
BENCHMARK_TEMPLATE(bm_posetween_no_residuals, double)->Apply(sizes);
BENCHMARK_TEMPLATE(bm_eigen_umeyama, double)->Apply(sizes);
BENCHMARK_TEMPLATE(bm_read_floor, double)->Arg(1000000);
BENCHMARK_TEMPLATE(bm_posetween, float)->Apply(sizes);
BENCHMARK_TEMPLATE(bm_posetween_no_residuals, float)->Apply(sizes);
BENCHMARK_TEMPLATE(bm_eigen_umeyama, float)->Apply(sizes);
BENCHMARK_TEMPLATE(bm_read_floor, float)->Arg(1000000);
BENCHMARK_MAIN();
