#pragma once
/// \file detail/sym_eigen.hpp
/// Not API. The one eigen solver of posetween: cyclic Jacobi for small dense
/// symmetric matrices (N = 3 for point spreads, N = 4 for Horn's matrix).

#include <array>
#include <cmath>
#include <cstddef>

#include <posetween/types.hpp>

namespace posetween::detail {

/// Eigen decomposition of a symmetric N x N matrix: values sorted from
/// largest to smallest, vectors[k] the unit eigenvector of values[k].
template <class T, std::size_t N> struct sym_eigen_result {
  std::array<T, N> values;
  std::array<std::array<T, N>, N> vectors;
};

/// Eigen decomposition of the symmetric matrix `a` (only its upper triangle
/// is read) by cyclic Jacobi rotations (Golub & Van Loan, Matrix
/// Computations, 4th ed., Alg. 8.5.3, with Rutishauser's update formulas).
/// Numerics: backward stable; every eigenvalue is exact to about
/// eps * ||a||, and an eigenvector to eps * ||a|| / gap, where gap is the
/// distance to the nearest other eigenvalue. Converges quadratically; the
/// sweep limit is never reached for finite input. No allocation.
template <class T, std::size_t N>
sym_eigen_result<T, N> sym_eigen(std::array<std::array<T, N>, N> a) {
  std::array<std::array<T, N>, N> v{};
  for (std::size_t i = 0; i < N; ++i) v[i][i] = T(1);
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = 0; j < i; ++j) a[i][j] = a[j][i];

  T scale = T(0);
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = 0; j < N; ++j) scale += a[i][j] * a[i][j];
  // Off-diagonal mass below this changes no eigenvalue by more than rounding.
  const T negligible = scale * eps<T>() * eps<T>() / T(4);

  for (int sweep = 0; sweep < 64; ++sweep) {
    T off = T(0);
    for (std::size_t p = 0; p < N; ++p)
      for (std::size_t q = p + 1; q < N; ++q) off += a[p][q] * a[p][q];
    if (!(off > negligible)) break;
    for (std::size_t p = 0; p < N; ++p) {
      for (std::size_t q = p + 1; q < N; ++q) {
        const T apq = a[p][q];
        if (apq == T(0)) continue;
        // The rotation that zeroes a[p][q]: t = tan(angle), the smaller root.
        const T theta = (a[q][q] - a[p][p]) / (T(2) * apq);
        const T t = (theta >= T(0) ? T(1) : T(-1)) /
                    (std::abs(theta) + std::sqrt(theta * theta + T(1)));
        const T c = T(1) / std::sqrt(t * t + T(1));
        const T s = t * c;
        const T tau = s / (T(1) + c);
        a[p][p] -= t * apq;
        a[q][q] += t * apq;
        a[p][q] = a[q][p] = T(0);
        for (std::size_t r = 0; r < N; ++r) {
          if (r != p && r != q) {
            const T arp = a[r][p], arq = a[r][q];
            a[r][p] = a[p][r] = arp - s * (arq + tau * arp);
            a[r][q] = a[q][r] = arq + s * (arp - tau * arq);
          }
          const T vrp = v[r][p], vrq = v[r][q];
          v[r][p] = vrp - s * (vrq + tau * vrp);
          v[r][q] = vrq + s * (vrp - tau * vrq);
        }
      }
    }
  }

  sym_eigen_result<T, N> out{};
  std::array<std::size_t, N> order{};
  for (std::size_t i = 0; i < N; ++i) order[i] = i;
  for (std::size_t i = 1; i < N; ++i)  // insertion sort, largest first
    for (std::size_t j = i; j > 0 && a[order[j]][order[j]] > a[order[j - 1]][order[j - 1]]; --j)
      std::swap(order[j], order[j - 1]);
  for (std::size_t k = 0; k < N; ++k) {
    out.values[k] = a[order[k]][order[k]];
    for (std::size_t r = 0; r < N; ++r) out.vectors[k][r] = v[r][order[k]];
  }
  return out;
}

}  // namespace posetween::detail
