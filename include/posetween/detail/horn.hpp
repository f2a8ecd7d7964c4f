#pragma once
/// \file detail/horn.hpp
/// Not API. Horn's symmetric 4x4 matrix: the rotation that best aligns two
/// point sets, or that is nearest to a given 3x3 matrix, is its top
/// eigenvector (B. K. P. Horn, "Closed-form solution of absolute orientation
/// using unit quaternions", JOSA A 4(4), 1987, section 4).

#include <array>
#include <cmath>

#include <posetween/detail/sym_eigen.hpp>

namespace posetween::detail {

/// s[i][j] = sum over points of a_i * b_j (a: source, b: target), row-major.
template <class T> using cross_covariance = std::array<std::array<T, 3>, 3>;

/// Horn's matrix N(S) (Horn 1987, eq. 40 and the matrix after it), upper
/// triangle. For a unit quaternion q = (w, x, y, z),
/// q^T N q = sum b . R(q) a = trace(R(q)^T B) with B = S^T, so the top
/// eigenvector maximises the alignment over proper rotations only: a mirror
/// image gets the best rotation, never a reflection.
template <class T> std::array<std::array<T, 4>, 4> horn_matrix(const cross_covariance<T>& s) {
  const T sxx = s[0][0], sxy = s[0][1], sxz = s[0][2];
  const T syx = s[1][0], syy = s[1][1], syz = s[1][2];
  const T szx = s[2][0], szy = s[2][1], szz = s[2][2];
  std::array<std::array<T, 4>, 4> n{};
  n[0][0] = sxx + syy + szz;
  n[0][1] = n[1][0] = syz - szy;
  n[0][2] = n[2][0] = szx - sxz;
  n[0][3] = n[3][0] = sxy - syx;
  n[1][1] = sxx - syy - szz;
  n[1][2] = n[2][1] = sxy + syx;
  n[1][3] = n[3][1] = szx + sxz;
  n[2][2] = -sxx + syy - szz;
  n[2][3] = n[3][2] = syz + szy;
  n[3][3] = -sxx - syy + szz;
  return n;
}

/// The top of Horn's eigenproblem: the unit quaternion q (w, x, y, z order)
/// and the two largest eigenvalues.
template <class T> struct horn_top_result {
  std::array<T, 4> q;
  T lambda1, lambda2;
};

/// The full decomposition by Jacobi (the reference path, and the fallback
/// when the top eigenvalues are close).
template <class T> horn_top_result<T> horn_top_jacobi(const std::array<std::array<T, 4>, 4>& n) {
  const auto e = sym_eigen<T, 4>(n);
  return {e.vectors[0], e.values[0], e.values[1]};
}

/// One refinement step for an approximate top eigenvector v of N: in the
/// orthonormal basis L(v) (the columns v, v i, v j, v k of the quaternion
/// left-multiplication matrix) N is nearly block-diagonal; the first-order
/// correction c = (l1 I - B)^-1 b, with b the small off-diagonal column and
/// B the trailing 3x3 block, removes the error of v to eps / gap (the error
/// after the step is the square of the error before, plus rounding).
template <class T>
std::array<T, 4> polish(const std::array<std::array<T, 4>, 4>& n, const std::array<T, 4>& v, T& rayleigh) {
  const T w = v[0], x = v[1], y = v[2], z = v[3];
  // Columns of L(v), (w, x, y, z) order: v * 1, v * i, v * j, v * k.
  const T l[4][4] = {{w, -x, -y, -z}, {x, w, -z, y}, {y, z, w, -x}, {z, -y, x, w}};  // l[row][col]
  T nl[4][4];
  for (std::size_t r = 0; r < 4; ++r)
    for (std::size_t c = 0; c < 4; ++c) nl[r][c] = n[r][0] * l[0][c] + n[r][1] * l[1][c] + n[r][2] * l[2][c] + n[r][3] * l[3][c];
  T m[4][4];  // L^T N L
  for (std::size_t r = 0; r < 4; ++r)
    for (std::size_t c = r; c < 4; ++c)
      m[r][c] = m[c][r] = l[0][r] * nl[0][c] + l[1][r] * nl[1][c] + l[2][r] * nl[2][c] + l[3][r] * nl[3][c];
  const T l1 = m[0][0];  // the Rayleigh quotient: exact to eps + O(|v error|^2)
  rayleigh = l1;
  // (l1 I - B) c = b by Cramer's rule; l1 I - B is positive definite (its
  // eigenvalues are the gaps l1 - l2, l1 - l3, l1 - l4).
  const T a00 = l1 - m[1][1], a11 = l1 - m[2][2], a22 = l1 - m[3][3];
  const T a01 = -m[1][2], a02 = -m[1][3], a12 = -m[2][3];
  const T b0 = m[1][0], b1 = m[2][0], b2 = m[3][0];
  const T k00 = a11 * a22 - a12 * a12, k01 = a02 * a12 - a01 * a22, k02 = a01 * a12 - a02 * a11;
  const T k11 = a00 * a22 - a02 * a02, k12 = a01 * a02 - a00 * a12, k22 = a00 * a11 - a01 * a01;
  const T det = a00 * k00 + a01 * k01 + a02 * k02;
  if (!(det > T(0))) return v;
  const T c0 = (k00 * b0 + k01 * b1 + k02 * b2) / det;
  const T c1 = (k01 * b0 + k11 * b1 + k12 * b2) / det;
  const T c2 = (k02 * b0 + k12 * b1 + k22 * b2) / det;
  // v' = L(v) (1, c0, c1, c2), normalised.
  std::array<T, 4> out;
  T n2 = 0;
  for (std::size_t r = 0; r < 4; ++r) {
    out[r] = l[r][0] + l[r][1] * c0 + l[r][2] * c1 + l[r][3] * c2;
    n2 += out[r] * out[r];
  }
  const T inv = T(1) / std::sqrt(n2);
  for (auto& e : out) e *= inv;
  return out;
}

/// The 2x2 minors of rows 0-1 (a) and rows 2-3 (b) of a 4x4 matrix, from
/// which its determinant and every cofactor follow (Laplace expansion;
/// Eberly, "The Laplace Expansion Theorem: Computing the Determinants and
/// Inverses of Matrices").
template <class T> struct laplace_minors {
  T a0, a1, a2, a3, a4, a5, b0, b1, b2, b3, b4, b5;
  explicit laplace_minors(const std::array<std::array<T, 4>, 4>& m)
      : a0(m[0][0] * m[1][1] - m[0][1] * m[1][0]), a1(m[0][0] * m[1][2] - m[0][2] * m[1][0]),
        a2(m[0][0] * m[1][3] - m[0][3] * m[1][0]), a3(m[0][1] * m[1][2] - m[0][2] * m[1][1]),
        a4(m[0][1] * m[1][3] - m[0][3] * m[1][1]), a5(m[0][2] * m[1][3] - m[0][3] * m[1][2]),
        b0(m[2][0] * m[3][1] - m[2][1] * m[3][0]), b1(m[2][0] * m[3][2] - m[2][2] * m[3][0]),
        b2(m[2][0] * m[3][3] - m[2][3] * m[3][0]), b3(m[2][1] * m[3][2] - m[2][2] * m[3][1]),
        b4(m[2][1] * m[3][3] - m[2][3] * m[3][1]), b5(m[2][2] * m[3][3] - m[2][3] * m[3][2]) {}
  T det() const { return a0 * b5 - a1 * b4 + a2 * b3 + a3 * b2 - a4 * b1 + a5 * b0; }
};

/// The largest root of a real-rooted polynomial by Newton's method from x,
/// an upper bound of it (the iterates then fall monotonically onto the
/// root). `p(x, value, slope)` evaluates the polynomial; the iteration stops
/// when a step is below 4 eps (|x| + scale).
template <class T, class P> T largest_root(P&& p, T x, T scale) {
  for (int it = 0; it < 60; ++it) {
    T value, slope;
    p(x, value, slope);
    if (!(slope > T(0))) break;
    const T step = value / slope;
    x -= step;
    if (std::abs(step) <= T(4) * eps<T>() * (std::abs(x) + scale)) break;
  }
  return x;
}

/// The top eigenpair of Horn's matrix of `s`, given an upper bound of its
/// largest eigenvalue (sqrt(3) |s|_F always is one; for covariances
/// normalised by both RMS radii, 1 is).
/// Method: QCP (Theobald 2005, Acta Cryst. A61; Liu, Agrafiotis & Theobald
/// 2010): Newton's method on the characteristic polynomial from above the
/// largest root (monotone for a real-rooted polynomial), then the
/// eigenvector as the largest column of adj(N - lambda I). The adjugate's
/// columns are v v^T times the product of the gaps to the other eigenvalues;
/// when that product is small (two top eigenvalues close, the rotation
/// barely determined) cancellation would cost digits, so the cyclic Jacobi
/// solver takes over. Numerics: eigenvector error about eps / gap on both
/// paths. No allocation.
template <class T> horn_top_result<T> horn_top(const cross_covariance<T>& s, T upper_bound) {
  const auto n = horn_matrix(s);
  // det(N - l I) = l^4 + c2 l^2 + c1 l + c0 (N is traceless).
  T f2 = 0;
  for (const auto& row : s)
    for (const T v : row) f2 += v * v;
  const T c2 = T(-2) * f2;
  const T det_s = s[0][0] * (s[1][1] * s[2][2] - s[1][2] * s[2][1]) -
                  s[0][1] * (s[1][0] * s[2][2] - s[1][2] * s[2][0]) +
                  s[0][2] * (s[1][0] * s[2][1] - s[1][1] * s[2][0]);
  const T c1 = T(-8) * det_s;
  const T c0 = laplace_minors<T>(n).det();
  const T l = largest_root(
      [&](T x, T& value, T& slope) {
        const T x2 = x * x;
        value = (x2 + c2) * x2 + c1 * x + c0;
        slope = (T(4) * x2 + T(2) * c2) * x + c1;
      },
      upper_bound, T(0));

  // adj(N - l I) = prod(gaps) v v^T: symmetric, every column a multiple of
  // v, and its diagonal prod(gaps) v_c^2 names the largest column (the c
  // with the largest |v_c|).
  std::array<std::array<T, 4>, 4> m = n;
  for (std::size_t i = 0; i < 4; ++i) m[i][i] -= l;
  const laplace_minors<T> mm(m);
  const T a0 = mm.a0, a1 = mm.a1, a2 = mm.a2, a3 = mm.a3, a4 = mm.a4, a5 = mm.a5;
  const T b0 = mm.b0, b1 = mm.b1, b2 = mm.b2, b3 = mm.b3, b4 = mm.b4, b5 = mm.b5;
  const T adj[4][4] = {
      {m[1][1] * b5 - m[1][2] * b4 + m[1][3] * b3, -m[0][1] * b5 + m[0][2] * b4 - m[0][3] * b3,
       m[3][1] * a5 - m[3][2] * a4 + m[3][3] * a3, -m[2][1] * a5 + m[2][2] * a4 - m[2][3] * a3},
      {-m[1][0] * b5 + m[1][2] * b2 - m[1][3] * b1, m[0][0] * b5 - m[0][2] * b2 + m[0][3] * b1,
       -m[3][0] * a5 + m[3][2] * a2 - m[3][3] * a1, m[2][0] * a5 - m[2][2] * a2 + m[2][3] * a1},
      {m[1][0] * b4 - m[1][1] * b2 + m[1][3] * b0, -m[0][0] * b4 + m[0][1] * b2 - m[0][3] * b0,
       m[3][0] * a4 - m[3][1] * a2 + m[3][3] * a0, -m[2][0] * a4 + m[2][1] * a2 - m[2][3] * a0},
      {-m[1][0] * b3 + m[1][1] * b1 - m[1][2] * b0, m[0][0] * b3 - m[0][1] * b1 + m[0][2] * b0,
       -m[3][0] * a3 + m[3][1] * a1 - m[3][2] * a0, m[2][0] * a3 - m[2][1] * a1 + m[2][2] * a0}};
  std::size_t best = 0;
  for (std::size_t c = 1; c < 4; ++c)
    if (std::abs(adj[c][c]) > std::abs(adj[best][best])) best = c;
  std::array<T, 4> column{};
  T best2 = 0;
  for (std::size_t r = 0; r < 4; ++r) {
    column[r] = adj[r][best];
    best2 += column[r] * column[r];
  }
  // The largest column is at least half the product of the three gaps; below
  // this (relative to |N|^3) the gaps are too small for the adjugate.
  const T scale = std::sqrt(f2);
  const T gate = T(1e-2) * scale * scale * scale;
  if (!(best2 > gate * gate) || !std::isfinite(best2)) return horn_top_jacobi(n);

  const T inv = T(1) / std::sqrt(best2);
  T lambda1 = l;  // polish replaces it by the Rayleigh quotient, exact to rounding
  std::array<T, 4> q{column[0] * inv, column[1] * inv, column[2] * inv, column[3] * inv};
  // The column's rounding is about eps |N|^3, its length the product of the
  // gaps (times |v_c| >= 1/2): where that product exceeds |S|^3 the column
  // is already exact to a few eps (measured: 1.3e-15 rad on exact data, 1.2e-15
  // polished), and the polishing step (a third of the fit at 8 points) is
  // left out; between the Jacobi gate and here it is needed.
  const T cube = scale * scale * scale;
  if (!(best2 > cube * cube)) q = polish(n, q, lambda1);
  // lambda2: the largest root of the deflated cubic p(x) / (x - l), by
  // Newton from l downward.
  const T d2 = l, d1 = c2 + l * l, d0 = c1 + l * (c2 + l * l);
  const T lambda2 = largest_root(
      [&](T x, T& value, T& slope) {
        value = ((x + d2) * x + d1) * x + d0;
        slope = (T(3) * x + T(2) * d2) * x + d1;
      },
      l, scale);
  horn_top_result<T> out{q, lambda1, std::min(lambda2, lambda1)};
  return out;
}

}  // namespace posetween::detail
