#pragma once
// --match-parts nearest: each START part paired with a part of the pose of
// the same shape, at the least total travel of their centroids.
//
// "The same shape": the same faces over the part's own vertices, and a
// rigid fit within the tolerance (rms, in START's units). Parts are sorted
// into classes of the same faces, and within a class into clusters of
// congruent parts (each within tolerance / 1024 of its cluster's first
// part), so that one fit between two clusters' first parts decides every
// pair across them (the fit's rms is a metric: the triangle inequality
// bounds each pair by that fit and the two distances to the clusters'
// first parts); only pairs the bounds leave undecided are fitted on their
// own. The pairing is then the exact optimum of the assignment problem over
// the allowed pairs (match/assignment.hpp), whose costs are asked row by
// row: n parts of one shape take O(n) memory, not O(n^2).

#include <cstddef>
#include <vector>

#include "match/match.hpp"

namespace posetween::scene {

/// What the pairing did, for tests and benchmarks.
struct nearest_stats {
  std::size_t classes = 0;   // classes of the same faces
  std::size_t clusters = 0;  // clusters of congruent parts
  std::size_t fits = 0;      // rigid fits made
};

/// For each START part, the index of its partner among the pose's parts;
/// throws io_error (naming the files and a part) when there is no complete
/// pairing of parts of the same shape.
std::vector<std::size_t> pair_nearest(const scene_parts& start, const scene_parts& pose, double tolerance,
                                      nearest_stats* stats = nullptr);

}  // namespace posetween::scene
