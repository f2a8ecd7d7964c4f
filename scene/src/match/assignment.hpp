#pragma once
// The assignment problem: pair n rows with n columns at the least total cost
// (the Hungarian method with potentials, Kuhn 1955 / Munkres 1957, O(n^3)).

#include <cstddef>
#include <limits>
#include <vector>

namespace posetween::scene {

/// A cost that forbids a pair.
constexpr double assignment_forbidden = std::numeric_limits<double>::infinity();

/// cost[i * n + j] for row i and column j; the column of each row in the
/// cheapest complete pairing, or an empty vector if every complete pairing
/// needs a forbidden pair.
std::vector<std::size_t> solve_assignment(const std::vector<double>& cost, std::size_t n);

}  // namespace posetween::scene
