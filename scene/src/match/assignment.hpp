#pragma once
// The assignment problem: pair n rows with n columns at the least total cost,
// where only some pairs are allowed (a sparse or dense bipartite graph).
//
// Two stages over a few candidate columns per row (those of least reduced
// cost), each row's other pairs covered by a lower bound and asked for only
// when a stage reaches that bound:
//  1. a forward auction with epsilon scaling (Bertsekas 1988), a warm start
//     for the duals;
//  2. successive shortest augmenting paths with dual potentials (Jonker and
//     Volgenant 1987; Crouse 2016, the method of scipy's
//     linear_sum_assignment) for every row the auction left unpaired or not
//     exactly at its optimum.
// The result is the optimum over every allowed pair (to rounding: reduced
// costs down to -1e-12 of the largest cost count as zero), and a problem
// with no complete pairing is found to have none (Hall's condition fails on
// the rows a search reaches). Memory is proportional to the candidates held,
// not to n^2.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace posetween::scene {

/// An allowed pair: a column and its cost.
struct assignment_edge {
  std::uint32_t column;
  double cost;
};

/// The problem, asked one row at a time (the solver never holds every pair).
class assignment_costs {
 public:
  virtual ~assignment_costs() = default;
  /// Replaces `out` with every allowed column of row `i` and its cost (any
  /// order; finite costs; no column twice).
  virtual void row(std::size_t i, std::vector<assignment_edge>& out) const = 0;
  /// Replaces `out` with the `k` allowed columns j of row i of least
  /// cost - v[j] (all of them if it has no more), and returns the least
  /// cost - v[j] of its other allowed columns (infinity if none). v only
  /// ever decreases between calls (the solver's column duals). This one
  /// asks for the whole row; a problem with structure (points in space)
  /// answers faster.
  virtual double cheapest(std::size_t i, const std::vector<double>& v, std::size_t k,
                          std::vector<assignment_edge>& out) const;
  /// The largest cost of an allowed pair, or a bound above it (it scales
  /// the solver's tolerance). This one asks for every row.
  virtual double largest(std::size_t n) const;
  /// Told each time v[j] has decreased (a problem may keep a copy of v).
  virtual void lowered(std::uint32_t /*j*/, const std::vector<double>& /*v*/) const {}
  /// Told the solver's pairs (the column of each row, or a number >= n for
  /// none) at the start of each auction phase, where a problem may tighten
  /// its bounds with them.
  virtual void paired(const std::vector<std::uint32_t>& /*column_of*/) const {}
  /// Told the solver's first v (zero, or a warm start's) before it asks
  /// for any row's candidates.
  virtual void priced(const std::vector<double>& /*v*/) const {}
};

/// Column duals (v: a column's price, negated). Given to the solver, a warm
/// start: the auction starts from these prices at `epsilon` (they should
/// be within about epsilon of an optimum's); handed back, the optimum's.
struct assignment_prices {
  std::vector<double> v;
  double epsilon = 0;
};

/// The column of each of the `n` rows in a cheapest complete pairing, or an
/// empty vector if there is no complete pairing of allowed pairs.
/// `per_row` is the number of candidates each row starts with.
/// With `prices`, its v (if of size n) is the warm start, and it is
/// replaced by the optimum's duals.
std::vector<std::size_t> solve_assignment(const assignment_costs& costs, std::size_t n, std::size_t per_row = 16,
                                          assignment_prices* prices = nullptr);

/// A cost that forbids a pair in the dense form below.
constexpr double assignment_forbidden = std::numeric_limits<double>::infinity();

/// The dense form: cost[i * n + j] for row i and column j, infinite where
/// the pair is forbidden (its rows asked through the generic cheapest()).
std::vector<std::size_t> solve_assignment(const std::vector<double>& cost, std::size_t n, std::size_t per_row = 16);

}  // namespace posetween::scene
