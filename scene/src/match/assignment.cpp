#include "match/assignment.hpp"

#include <algorithm>
#include <cmath>

namespace posetween::scene {

namespace {

/// The Hungarian method's state: potentials u (rows) and v (columns), the
/// row matched to each column (row_of[0] is the row being added), all
/// numbered from 1.
struct hungarian {
  std::size_t n;
  std::vector<double> u, v;
  std::vector<std::size_t> row_of, way;
  explicit hungarian(std::size_t size) : n(size), u(size + 1, 0), v(size + 1, 0), row_of(size + 1, 0), way(size + 1, 0) {}

  /// Adds row i along the cheapest augmenting path (Dijkstra on the
  /// reduced costs c(i, j) - u[i] - v[j]).
  template <class C> void add_row(std::size_t i, C&& c) {
    const double inf = std::numeric_limits<double>::infinity();
    row_of[0] = i;
    std::size_t j0 = 0;
    std::vector<double> minv(n + 1, inf);
    std::vector<bool> used(n + 1, false);
    do {
      used[j0] = true;
      const std::size_t i0 = row_of[j0];
      double delta = inf;
      std::size_t j1 = 0;
      for (std::size_t j = 1; j <= n; ++j) {
        if (used[j]) continue;
        const double cur = c(i0 - 1, j - 1) - u[i0] - v[j];
        if (cur < minv[j]) minv[j] = cur, way[j] = j0;
        if (minv[j] < delta) delta = minv[j], j1 = j;
      }
      for (std::size_t j = 0; j <= n; ++j) {
        if (used[j]) u[row_of[j]] += delta, v[j] -= delta;
        else minv[j] -= delta;
      }
      j0 = j1;
    } while (row_of[j0] != 0);
    do {  // flip the path
      const std::size_t j1 = way[j0];
      row_of[j0] = row_of[j1];
      j0 = j1;
    } while (j0);
  }
};

}  // namespace

std::vector<std::size_t> solve_assignment(const std::vector<double>& cost, std::size_t n) {
  // Forbidden pairs get a cost larger than any complete pairing of allowed
  // ones; a result that uses one means there is no allowed pairing.
  double largest = 0;
  for (const double c : cost)
    if (std::isfinite(c)) largest = std::max(largest, c);
  const double big = (largest + 1) * double(n + 1) * 4;
  auto c = [&](std::size_t i, std::size_t j) {
    const double v = cost[i * n + j];
    return std::isfinite(v) ? v : big;
  };
  hungarian h(n);
  for (std::size_t i = 1; i <= n; ++i) h.add_row(i, c);
  std::vector<std::size_t> column(n);
  for (std::size_t j = 1; j <= n; ++j) column[h.row_of[j] - 1] = j - 1;
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(cost[i * n + column[i]])) return {};
  return column;
}

}  // namespace posetween::scene
