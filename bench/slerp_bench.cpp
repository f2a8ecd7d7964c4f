// posetween::slerp against glm::slerp (what a GLM user calls) on the same
// 65,536 random pairs of unit quaternions, each with its own t spread over
// [0, 1], in one process; and the batched slerp over arrays against a loop
// of glm::slerp.
// Built at -O2 and at -O3 (slerp_bench_O2, slerp_bench_O3; no -march).
// Run: build/bench/slerp_bench_O2 --benchmark_repetitions=9 ...
#include <benchmark/benchmark.h>

#include <glm/gtc/quaternion.hpp>

#include <random>
#include <vector>

#include <posetween/slerp.hpp>

namespace {

using namespace posetween;

constexpr std::size_t pairs = 65536;

template <class Q> struct data_set {
  std::vector<Q> a, b, out;
  std::vector<decltype(Q::x)> t;
};

quatd random_rotation(std::mt19937_64& g) {
  std::uniform_real_distribution<double> u(0, 1);
  const double u1 = u(g), u2 = 2 * M_PI * u(g), u3 = 2 * M_PI * u(g);
  const double s = std::sqrt(1 - u1), c = std::sqrt(u1);
  return {s * std::sin(u2), s * std::cos(u2), c * std::sin(u3), c * std::cos(u3)};
}

template <class T> const data_set<quat<T>>& ours() {
  static data_set<quat<T>> d = [] {
    data_set<quat<T>> s;
    std::mt19937_64 g(42);
    for (std::size_t i = 0; i < pairs; ++i) {
      const quatd a = random_rotation(g), b = random_rotation(g);
      s.a.push_back({T(a.x), T(a.y), T(a.z), T(a.w)});
      s.b.push_back({T(b.x), T(b.y), T(b.z), T(b.w)});
      s.t.push_back(T(std::uniform_real_distribution<double>(0, 1)(g)));
    }
    s.out.resize(pairs);
    return s;
  }();
  return d;
}

template <class T> void posetween_slerp(benchmark::State& state) {
  auto& d = const_cast<data_set<quat<T>>&>(ours<T>());
  for (auto _ : state) {
    for (std::size_t i = 0; i < pairs; ++i) d.out[i] = slerp(d.a[i], d.b[i], d.t[i]);
    benchmark::DoNotOptimize(d.out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(pairs));
}

template <class T> void glm_slerp(benchmark::State& state) {
  const auto& src = ours<T>();
  std::vector<glm::qua<T>> a, b, out(pairs);
  for (std::size_t i = 0; i < pairs; ++i) {
    a.push_back(src.a[i].to_glm());
    b.push_back(src.b[i].to_glm());
  }
  for (auto _ : state) {
    for (std::size_t i = 0; i < pairs; ++i) out[i] = glm::slerp(a[i], b[i], src.t[i]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(pairs));
}

// The batched form: every pair with its own t, as the writers call it.
template <class T> void posetween_slerp_batch(benchmark::State& state) {
  auto& d = const_cast<data_set<quat<T>>&>(ours<T>());
  for (auto _ : state) {
    slerp(d.a.data(), d.b.data(), d.t.data(), d.out.data(), pairs);
    benchmark::DoNotOptimize(d.out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * std::int64_t(pairs));
}

BENCHMARK_TEMPLATE(posetween_slerp, double)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(glm_slerp, double)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(posetween_slerp_batch, double)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(posetween_slerp, float)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(glm_slerp, float)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(posetween_slerp_batch, float)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
