#include "match/assignment.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <utility>

namespace posetween::scene {

namespace {

constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
constexpr double inf = std::numeric_limits<double>::infinity();

/// The solver's state. Invariants: every allowed pair (i, j) has a
/// non-negative reduced cost c - u[i] - v[j] (to rounding): the candidates
/// checked one by one, the others through bound_[i], the least c - v[j] of
/// row i's other pairs when its candidates were last chosen (v only ever
/// decreases, so c - v of a pair only grows, and bound_[i] >= u[i] covers
/// them all); every pair (i, col_of[i]) has reduced cost 0 (to rounding).
class solver {
 public:
  solver(const assignment_costs& costs, std::size_t n, std::size_t per_row)
      : costs_(costs), n_(n), candidates_(n), keep_(n, std::max<std::size_t>(per_row, 2)), bound_(n, inf), u_(n, 0),
        v_(n, 0), col_of_(n, none), row_of_(n, none), d_(n, inf), pred_(n, none), seen_(n, 0) {}

  std::vector<std::size_t> solve(assignment_prices* prices) {
    largest_ = costs_.largest(n_);
    tolerance_ = 1e-12 * std::max(largest_, 1e-300);
    double epsilon = largest_ / 8;
    if (prices && prices->v.size() == n_) v_ = prices->v, epsilon = prices->epsilon;
    costs_.priced(v_);
    for (std::size_t i = 0; i < n_; ++i)
      if (!choose(i, false)) return {};
    auction(epsilon);
    start();
    while (!free_.empty()) {
      const std::uint32_t s = free_.back();
      free_.pop_back();
      if (!augment(s)) return {};
    }
    if (prices) prices->v = v_;
    return std::vector<std::size_t>(col_of_.begin(), col_of_.end());
  }

 private:
  double reduced(std::size_t i, const assignment_edge& e) const { return e.cost - u_[i] - v_[e.column]; }

  /// Chooses row i's candidates again: its keep_[i] pairs of least c - v,
  /// bound_[i] the least c - v of the rest; with `grow`, the next choice
  /// keeps twice as many. False if the row has no allowed pair.
  bool choose(std::size_t i, bool grow = true) {
    bound_[i] = costs_.cheapest(i, v_, keep_[i], candidates_[i]);
    if (grow && bound_[i] < inf) keep_[i] *= 2;
    return !candidates_[i].empty();
  }

  /// Prices (v = -price) from a forward auction with epsilon scaling
  /// (Bertsekas 1988), each bid over the row's candidates when bound_ shows
  /// that no other pair could win it, else over its candidates chosen
  /// again: duals near the optimum, so that the exact stage starts with
  /// most rows paired and its searches are short. A warm start only: the
  /// exact stage does not rely on it (and stops it on a problem with no
  /// complete pairing, where prices would rise for ever).
  void auction(double first) {
    std::vector<std::uint32_t> owner(n_), queue;
    // From an eighth of the largest cost down by fourths to 1e-7 of it
    // (measured on bench/parts_bench.py's scenes: smaller steps or a smaller
    // end save the exact stage little and cost the auction more).
    for (double eps = first; eps > largest_ * 1e-7; eps /= 4) {
      // A pair of the last phase that is within the new epsilon of its
      // row's best stays (epsilon complementary slackness holds for it);
      // the other rows bid again.
      costs_.paired(col_of_);
      std::fill(owner.begin(), owner.end(), none);
      queue.clear();
      for (std::size_t i = n_; i-- > 0;) {
        const std::uint32_t j = col_of_[i];
        double least = bound_[i], paired = inf;
        for (const auto& e : candidates_[i]) {
          least = std::min(least, e.cost - v_[e.column]);
          if (e.column == j) paired = e.cost - v_[e.column];
        }
        if (j != none && paired <= least + eps) owner[j] = std::uint32_t(i);
        else queue.push_back(std::uint32_t(i));
      }
      for (std::size_t bids = 0; !queue.empty(); ++bids) {
        if (bids > 64 * n_) return;
        const std::uint32_t i = queue.back();
        queue.pop_back();
        double w1 = inf, w2 = inf;
        std::uint32_t j1 = none;
        for (int pass = 0; pass < 2; ++pass) {
          w1 = w2 = inf;
          for (const auto& e : candidates_[i]) {
            const double w = e.cost - v_[e.column];
            if (w < w1) w2 = w1, w1 = w, j1 = e.column;
            else if (w < w2) w2 = w;
          }
          w2 = std::min(w2, bound_[i]);
          if (w2 < bound_[i] || bound_[i] == inf || pass == 1) break;
          // Another pair may be second (or first) now. A row that has to ask
          // again keeps 16 more candidates, up to 64 (on bench/parts_bench.py's
          // 16,384 boxes: a third fewer questions and tree nodes).
          keep_[i] = std::min<std::size_t>(keep_[i] + 16, std::max<std::size_t>(keep_[i], 64));
          choose(i, false);
        }
        if (w2 == inf) w2 = w1;  // the row's only pair
        v_[j1] -= w2 - w1 + eps;
        costs_.lowered(j1, v_);
        if (owner[j1] != none) queue.push_back(owner[j1]);
        owner[j1] = i;
      }
      col_of_.assign(owner.size(), none);
      for (std::size_t j = 0; j < n_; ++j)
        if (owner[j] != none) col_of_[owner[j]] = std::uint32_t(j);
    }
  }

  /// The exact stage's start: u from each row's least c - v, and the
  /// auction's pairs kept where they are at that least value.
  void start() {
    std::vector<std::uint32_t> from_auction(col_of_);
    std::fill(col_of_.begin(), col_of_.end(), none);
    for (std::size_t i = 0; i < n_; ++i) {
      double least = inf;
      for (const auto& e : candidates_[i]) least = std::min(least, e.cost - v_[e.column]);
      if (least > bound_[i]) {
        choose(i, false);
        least = inf;
        for (const auto& e : candidates_[i]) least = std::min(least, e.cost - v_[e.column]);
      }
      u_[i] = least;
      const std::uint32_t j = from_auction[i];
      if (j != none)
        for (const auto& e : candidates_[i])
          if (e.column == j && reduced(i, e) <= tolerance_) pair(std::uint32_t(i), j);
    }
    for (std::size_t i = n_; i-- > 0;)
      if (col_of_[i] == none) free_.push_back(std::uint32_t(i));
  }

  void pair(std::uint32_t i, std::uint32_t j) {
    col_of_[i] = j;
    row_of_[j] = i;
  }

  /// Dijkstra from row s over reduced costs; at the nearest free column,
  /// updates the duals and flips the path. A row's other pairs are asked
  /// for (its candidates chosen again) when the search reaches their lower
  /// bound. False if no free column is reachable over every allowed pair:
  /// then the rows reached prove (Hall) that no complete pairing exists.
  bool augment(std::uint32_t s) {
    using entry = std::pair<double, std::uint32_t>;  // (distance, column), or (bound, row | row_flag)
    constexpr std::uint32_t row_flag = 0x80000000u;
    std::priority_queue<entry, std::vector<entry>, std::greater<entry>> heap;
    for (const std::uint32_t j : touched_) d_[j] = inf, pred_[j] = none, seen_[j] = 0;
    touched_.clear();
    scanned_.clear();
    auto relax = [&](std::uint32_t i, double base) {
      for (const auto& e : candidates_[i]) {
        if (seen_[e.column]) continue;
        const double nd = base + std::max(0.0, reduced(i, e));
        if (nd < d_[e.column]) {
          if (d_[e.column] == inf) touched_.push_back(e.column);
          d_[e.column] = nd;
          pred_[e.column] = i;
          heap.emplace(nd, e.column);
        }
      }
      if (bound_[i] < inf) heap.emplace(base + std::max(0.0, bound_[i] - u_[i]), i | row_flag);
    };
    relax(s, 0);
    std::uint32_t end = none;
    while (!heap.empty()) {
      const auto [dj, j] = heap.top();
      heap.pop();
      if (j & row_flag) {  // the search reaches the row's other pairs
        const std::uint32_t i = j & ~row_flag;
        choose(i);
        relax(i, i == s ? 0 : d_[col_of_[i]]);
        continue;
      }
      if (seen_[j] || dj > d_[j]) continue;
      seen_[j] = 1;
      if (row_of_[j] == none) {
        end = j;
        break;
      }
      scanned_.push_back(j);
      relax(row_of_[j], dj);
    }
    if (end == none) return false;
    const double reach = d_[end];
    u_[s] += reach;
    for (const std::uint32_t j : scanned_) {
      u_[row_of_[j]] += reach - d_[j];
      v_[j] -= reach - d_[j];
      costs_.lowered(j, v_);
    }
    for (std::uint32_t j = end;;) {
      const std::uint32_t i = pred_[j];
      const std::uint32_t next = col_of_[i];
      pair(i, j);
      if (i == s) break;
      j = next;
    }
    return true;
  }

  const assignment_costs& costs_;
  std::size_t n_;
  std::vector<std::vector<assignment_edge>> candidates_;
  std::vector<std::size_t> keep_;
  std::vector<double> bound_, u_, v_;
  std::vector<std::uint32_t> col_of_, row_of_, free_;
  // One search's state (reset through touched_), and scratch.
  std::vector<double> d_;
  std::vector<std::uint32_t> pred_;
  std::vector<char> seen_;
  std::vector<std::uint32_t> touched_, scanned_;
  double tolerance_ = 0, largest_ = 0;
};

/// The dense form as rows.
class dense_costs final : public assignment_costs {
 public:
  dense_costs(const std::vector<double>& cost, std::size_t n) : cost_(cost), n_(n) {}
  void row(std::size_t i, std::vector<assignment_edge>& out) const override {
    out.clear();
    for (std::size_t j = 0; j < n_; ++j)
      if (std::isfinite(cost_[i * n_ + j])) out.push_back({std::uint32_t(j), cost_[i * n_ + j]});
  }

 private:
  const std::vector<double>& cost_;
  std::size_t n_;
};

}  // namespace

double assignment_costs::cheapest(std::size_t i, const std::vector<double>& v, std::size_t k,
                                  std::vector<assignment_edge>& out) const {
  row(i, out);
  if (out.size() <= k) return inf;
  // out[k] becomes the (k + 1)-th least: the least of the rest.
  std::nth_element(out.begin(), out.begin() + long(k), out.end(), [&](const assignment_edge& a, const assignment_edge& b) {
    return a.cost - v[a.column] < b.cost - v[b.column];
  });
  const double rest = out[k].cost - v[out[k].column];
  out.resize(k);
  return rest;
}

double assignment_costs::largest(std::size_t n) const {
  std::vector<assignment_edge> r;
  double out = 0;
  for (std::size_t i = 0; i < n; ++i) {
    row(i, r);
    for (const auto& e : r) out = std::max(out, std::abs(e.cost));
  }
  return out;
}

std::vector<std::size_t> solve_assignment(const assignment_costs& costs, std::size_t n, std::size_t per_row,
                                          assignment_prices* prices) {
  if (n == 0) return {};
  return solver(costs, n, per_row).solve(prices);
}

std::vector<std::size_t> solve_assignment(const std::vector<double>& cost, std::size_t n, std::size_t per_row) {
  return solve_assignment(dense_costs(cost, n), n, per_row);
}

}  // namespace posetween::scene
