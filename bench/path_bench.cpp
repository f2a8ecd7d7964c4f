// Smooth pose paths: building one through 10,000 keys and evaluating it,
// beside the cost of one slerp (what each frame of a linear path costs).
// scipy's RotationSpline, the Python alternative, is timed beside it by
// bench/path_scipy_bench.py. Run: build/bench/path_bench
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include <posetween/path.hpp>

namespace {

using namespace posetween;

struct keys_set {
  std::vector<rigidd> keys;
  std::vector<double> times;
};

const keys_set& keys_of(std::size_t n) {
  static std::vector<std::pair<std::size_t, keys_set>> cache;
  for (const auto& c : cache)
    if (c.first == n) return c.second;
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1, 1);
  keys_set k;
  quatd q = quatd::identity();
  double t = 0;
  for (std::size_t i = 0; i < n; ++i) {
    q = q * quatd::from_axis_angle({u(rng), u(rng), u(rng) + 1e-3}, 1.5 * u(rng));
    k.keys.push_back({q, {10 * u(rng), 10 * u(rng), 10 * u(rng)}});
    k.times.push_back(t);
    t += 1 + 0.9 * u(rng);
  }
  cache.emplace_back(n, std::move(k));
  return cache.back().second;
}

void build(benchmark::State& state, path_kind kind) {
  const keys_set& k = keys_of(std::size_t(state.range(0)));
  path_options<double> o;
  o.kind = kind;
  int iterations = 0;
  for (auto _ : state) {
    const auto p = make_path(k.keys, k.times, o);
    iterations = p.iterations();
    benchmark::DoNotOptimize(p);
  }
  state.counters["newton_iterations"] = iterations;
}

/// 4096 random times within the keys' span.
std::vector<double> sample_times(const keys_set& k) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(k.times.front(), k.times.back());
  std::vector<double> ts(4096);
  for (auto& t : ts) t = u(rng);
  return ts;
}

void evaluate(benchmark::State& state, path_kind kind) {
  const keys_set& k = keys_of(std::size_t(state.range(0)));
  path_options<double> o;
  o.kind = kind;
  const auto p = make_path(k.keys, k.times, o);
  const std::vector<double> ts = sample_times(k);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(p.at(ts[i++ & 4095]));
  }
}

void evaluate_velocity(benchmark::State& state) {
  const keys_set& k = keys_of(std::size_t(state.range(0)));
  path_options<double> o;
  o.kind = path_kind::smooth;
  const auto p = make_path(k.keys, k.times, o);
  const std::vector<double> ts = sample_times(k);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(p.angular_velocity(ts[i++ & 4095]));
}

void one_slerp(benchmark::State& state) {
  const keys_set& k = keys_of(2);
  double t = 0.3;
  for (auto _ : state) {
    benchmark::DoNotOptimize(slerp(k.keys[0].rotation, k.keys[1].rotation, t));
    t = t > 0.9 ? 0.1 : t + 1e-3;
  }
}

BENCHMARK_CAPTURE(build, smooth, path_kind::smooth)->Arg(100)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(build, linear, path_kind::linear)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(evaluate, smooth, path_kind::smooth)->Arg(10000);
BENCHMARK_CAPTURE(evaluate, linear, path_kind::linear)->Arg(10000);
BENCHMARK(evaluate_velocity)->Arg(10000);
BENCHMARK(one_slerp);

}  // namespace

BENCHMARK_MAIN();
