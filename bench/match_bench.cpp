// match_rigid against the floor any kd-tree correspondence pays: building
// nanoflann's tree over END and one nearest-neighbour query per START point
// with the motion already known. Points: a bumpy sphere (asymmetric, like a
// scan) at 1e4, 1e5 and 1e6 points, and the Stanford dragon when
// POSETWEEN_DRAGON names its PLY (bench/get_dragon.sh); every copy moved,
// rounded to float and shuffled; the tolerance is tween_cli's default
// (1e-4 of the bounding-box diagonal). Each run checks its own answer: the
// counters give the rotation error and the share of correct partners.
//   match_bench [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>
#include <numeric>
#include <random>
#include <sstream>
#include <string>

#include <posetween/match_rigid.hpp>

namespace {

using namespace posetween;

struct problem {
  std::vector<vec3<double>> from, to;
  std::vector<std::uint32_t> inverse;  // the right partner of each from point
  rigidd x;
  double tolerance = 0;
};

double diagonal(const std::vector<vec3<double>>& p) {
  vec3<double> lo(1e300), hi(-1e300);
  for (const auto& v : p) lo = glm::min(lo, v), hi = glm::max(hi, v);
  return detail::norm(hi - lo);
}

problem make(std::vector<vec3<double>> from, unsigned seed) {
  std::mt19937_64 g(seed);
  std::normal_distribution<double> n(0, 1);
  problem p;
  for (auto& v : from) v = vec3<double>(vec3<float>(v));  // as a float file holds them
  p.x = {quatd{n(g), n(g), n(g), n(g)}.normalized(), {n(g), n(g), n(g)}};
  std::vector<std::uint32_t> perm(from.size());
  std::iota(perm.begin(), perm.end(), 0u);
  std::shuffle(perm.begin(), perm.end(), g);
  p.to.resize(from.size());
  p.inverse.resize(from.size());
  for (std::uint32_t k = 0; k < perm.size(); ++k) {
    p.to[k] = vec3<double>(vec3<float>(p.x.apply(from[perm[k]])));
    p.inverse[perm[k]] = k;
  }
  p.tolerance = 1e-4 * diagonal(from);
  p.from = std::move(from);
  return p;
}

std::vector<vec3<double>> bumpy_sphere(std::size_t count) {
  std::mt19937_64 g(count);
  std::normal_distribution<double> n(0, 1);
  std::vector<vec3<double>> v(count);
  for (auto& p : v) {
    vec3<double> d(n(g), n(g), n(g));
    d /= detail::norm(d);
    const double r = 1 + 0.1 * std::sin(5 * d.x + 1) * std::cos(3 * d.y) + 0.05 * std::sin(7 * d.z);
    p = d * r;
  }
  return v;
}

/// The dragon's vertices from its ASCII PLY (dragon_vrip.ply), or nothing.
std::vector<vec3<double>> dragon() {
  const char* path = std::getenv("POSETWEEN_DRAGON");
  if (!path) return {};
  std::ifstream in(path);
  std::string line;
  std::size_t count = 0;
  while (std::getline(in, line) && line != "end_header")
    if (line.rfind("element vertex ", 0) == 0) count = std::stoul(line.substr(15));
  std::vector<vec3<double>> v(count);
  for (auto& p : v) in >> p.x >> p.y >> p.z;
  return in ? v : std::vector<vec3<double>>{};
}

const problem& cached(long n) {
  static std::map<long, problem> cache;
  auto it = cache.find(n);
  if (it == cache.end()) it = cache.emplace(n, make(n > 0 ? bumpy_sphere(std::size_t(n)) : dragon(), 7)).first;
  return it->second;
}

void check(benchmark::State& state, const problem& p, const match_result<double>& m) {
  std::size_t right = 0;
  // Right: the true partner, or one at the same position (the dragon has
  // 3,790 vertices with an exact duplicate: either is right).
  for (std::size_t i = 0; i < p.from.size(); ++i)
    right += m.partner.size() == p.from.size() &&
             (m.partner[i] == p.inverse[i] || p.to[m.partner[i]] == p.to[p.inverse[i]]);
  state.counters["correct_%"] = 100.0 * double(right) / double(p.from.size());
  state.counters["rot_err_rad"] = double(angle_between(m.transform.rotation, p.x.rotation));
  state.counters["frames_tried"] = double(m.tried);
  if (m.status != match_status::ok) state.SkipWithError(to_string(m.status));
}

void bm_match_rigid(benchmark::State& state) {
  const problem& p = cached(state.range(0));
  if (p.from.empty()) return state.SkipWithError("set POSETWEEN_DRAGON to dragon_vrip.ply (bench/get_dragon.sh)");
  match_result<double> m;
  for (auto _ : state) {
    m = match_rigid(p.from, p.to, match_options<double>{p.tolerance});
    benchmark::DoNotOptimize(m.partner.data());
  }
  state.counters["points"] = double(p.from.size());
  check(state, p, m);
}

void bm_kdtree_floor(benchmark::State& state) {
  const problem& p = cached(state.range(0));
  if (p.from.empty()) return state.SkipWithError("set POSETWEEN_DRAGON to dragon_vrip.ply (bench/get_dragon.sh)");
  for (auto _ : state) {
    const detail::match_cloud cloud{p.to};
    detail::match_tree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16));
    tree.buildIndex();
    std::uint32_t sum = 0;
    for (const auto& a : p.from) {
      const vec3<double> y = p.x.apply(a);
      const double q[3] = {y.x, y.y, y.z};
      std::uint32_t idx;
      double d2;
      tree.knnSearch(q, 1, &idx, &d2);
      sum += idx;
    }
    benchmark::DoNotOptimize(sum);
  }
  state.counters["points"] = double(p.from.size());
}

// 0: the dragon (POSETWEEN_DRAGON).
BENCHMARK(bm_match_rigid)->Arg(10000)->Arg(100000)->Arg(1000000)->Arg(0)->Unit(benchmark::kMillisecond);
BENCHMARK(bm_kdtree_floor)->Arg(10000)->Arg(100000)->Arg(1000000)->Arg(0)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
