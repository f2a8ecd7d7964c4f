#pragma once
/// \file match_rigid.hpp
/// match_rigid: the rigid motion, and the one-to-one correspondence, between
/// two copies of the same point set listed in different orders (a model
/// written out again by another tool), found from the points alone. A
/// congruence test, exact and deterministic: the symmetric case (a cube fits
/// 24 motions) is counted and reported, never guessed.
///
/// Opt-in: this header needs nanoflann (Debian's libnanoflann-dev 1.4.3;
/// later versions too), and is not included by posetween.hpp, whose headers
/// need GLM alone. Why a header and not a second library: it is a template
/// over the scalar like the rest, and a kd-tree is the only thing it adds.
///
/// Method: START's anchors are the vertex whose distance to the centroid is
/// rarest, then the rarest of those away from its line; every pair of END
/// vertices at the same distances to END's centroid and to each other
/// (within the tolerance) proposes one rigid frame. A frame is rejected
/// early when one of 16 probe vertices has no END vertex near its image;
/// otherwise every START vertex takes the nearest unused END vertex within
/// three tolerances (a kd-tree), near-duplicates (the vertices that could
/// not take their nearest) are settled by swapping partners that are closer
/// crossed, and the motion refitted over all pairs
/// (fit_rigid) is kept when its rms is within the tolerance. Bounded: at
/// most max_hypotheses frames. Cost: O(n log n) for the sorts and the tree,
/// plus O(n log n) per frame that passes its probes (one per symmetry, for
/// an asymmetric shape about one).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <nanoflann.hpp>  // only knnSearch and the adaptor: the same API in 1.4 and 1.5+
#include <posetween/detail/sym_eigen.hpp>
#include <posetween/fit.hpp>
#include <posetween/slerp.hpp>

namespace posetween {

/// What match_rigid found.
enum class match_status {
  ok,                   ///< one rigid motion maps `from` onto `to`
  symmetric,            ///< several do (see symmetries); the result holds the one that turns least
  too_few_points,       ///< fewer than 3 points
  size_mismatch,        ///< the sets differ in size
  non_finite,           ///< NaN or infinity in a coordinate, or a tolerance that is not positive
  degenerate,           ///< collinear or coincident points: the frame is not determined
  mirror_image,         ///< `to` is a mirror image of `from`, not a rigid motion of it
  scaled,               ///< `to` is `from` scaled by `scale` (and moved)
  no_match,             ///< no rigid motion fits within the tolerance
  too_many_hypotheses   ///< max_hypotheses frames were tried without settling
};

/// The status as an identifier ("ok", "symmetric", ...).
inline const char* to_string(match_status s) {
  switch (s) {
    case match_status::ok: return "ok";
    case match_status::symmetric: return "symmetric";
    case match_status::too_few_points: return "too_few_points";
    case match_status::size_mismatch: return "size_mismatch";
    case match_status::non_finite: return "non_finite";
    case match_status::degenerate: return "degenerate";
    case match_status::mirror_image: return "mirror_image";
    case match_status::scaled: return "scaled";
    case match_status::no_match: return "no_match";
    case match_status::too_many_hypotheses: return "too_many_hypotheses";
  }
  return "unknown";
}

/// Options of match_rigid.
template <class T> struct match_options {
  /// How far a moved `from` point may be from its `to` point (absolute,
  /// positive): the precision the coordinates hold (a float file: a few ulps
  /// of the coordinates' size; text with 6 decimals: 5e-7 of its unit).
  T tolerance = T(0);
  /// Frames tried at most.
  std::size_t max_hypotheses = 200000;
  /// On no match, test whether `to` is a mirror image or a scaled copy.
  bool diagnose = true;
};

/// The result of match_rigid.
template <class T> struct match_result {
  match_status status = match_status::no_match;
  /// The `to` index of each `from` point (ok and symmetric).
  std::vector<std::uint32_t> partner;
  /// from -> to, refitted over all pairs; of several, the one that turns least.
  rigid<T> transform = rigid<T>::identity();
  /// Every proper rigid motion that fits (one when the match is unique).
  std::vector<rigid<T>> symmetries;
  /// Of `transform` over all pairs.
  T rms = std::numeric_limits<T>::quiet_NaN();
  T max_error = std::numeric_limits<T>::quiet_NaN();
  /// status scaled: the factor.
  T scale = T(1);
  /// Frames tried, and the most `from` points any frame matched.
  std::size_t tried = 0, best_matched = 0;
  /// no_match: the rms distance of `from`'s images to their nearest `to`
  /// points under the closest frame tried (what the tolerance would need),
  /// or, when no frame was tried (no `to` pair at the anchors' distances),
  /// under the best alignment of the principal axes.
  T best_rms = std::numeric_limits<T>::quiet_NaN();

  explicit operator bool() const { return status == match_status::ok; }
};

namespace detail {

/// nanoflann's view of a point array.
struct match_cloud {
  const std::vector<vec3<double>>& p;
  std::size_t kdtree_get_point_count() const { return p.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t d) const { return p[i][int(d)]; }
  template <class B> bool kdtree_get_bbox(B&) const { return false; }
};

using match_tree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, match_cloud>, match_cloud, 3, std::uint32_t>;

/// The congruence search of match_rigid, in double.
class congruence {
 public:
  congruence(const std::vector<vec3<double>>& a, const std::vector<vec3<double>>& b, double tol, std::size_t max)
      : a_(a), b_(b), tol_(tol), max_(max), cloud_{b}, tree_(3, cloud_, nanoflann::KDTreeSingleIndexAdaptorParams(32)) {
    ca_ = centroid(a_);
    cb_ = centroid(b_);
    tree_.buildIndex();
  }

  /// False if the points are collinear or coincident (no anchors).
  bool run() {
    std::vector<double> da(a_.size());
    for (std::size_t i = 0; i < a_.size(); ++i) da[i] = norm(a_[i] - ca_);
    if (!choose_anchors(da)) return false;
    choose_probes(da);
    search();
    return true;
  }

  std::vector<rigid<double>> motions;
  std::vector<std::vector<std::uint32_t>> partners;
  std::size_t tried = 0, best_matched = 0;
  bool exhausted = false;
  /// The smallest rms of a frame matched one to one (infinite if none was).
  double best_rms = std::numeric_limits<double>::infinity();

  /// With no motion found: the rms distance from every START vertex's image
  /// to its nearest END vertex under the frame whose probes came closest
  /// (or the best one-to-one rms, if smaller); what "nothing fits" reports.
  double best_rms_found() const {
    if (best_probe2_ < std::numeric_limits<double>::infinity()) return std::min(best_rms, rms_under(best_frame_));
    // No frame was tried (no END pair at the anchors' distances): the best
    // of the four proper alignments of the principal axes instead.
    const mat3<double> fa = principal_axes(a_, ca_), fb = principal_axes(b_, cb_);
    double best = best_rms;
    for (int flip = 0; flip < 4; ++flip) {
      const double sx = flip >= 2 ? -1 : 1, sy = flip % 2 ? -1 : 1;
      const mat3<double> signs(vec3<double>(sx, 0, 0), vec3<double>(0, sy, 0), vec3<double>(0, 0, sx * sy));
      best = std::min(best, rms_under(fb * signs * glm::transpose(fa)));
    }
    return best;
  }

 private:
  static vec3<double> centroid(const std::vector<vec3<double>>& p) {
    vec3<double> s(0);
    for (const auto& v : p) s += v;
    return s / double(p.size());
  }

  /// For every i, how many of `d` lie within tol of d[i]: one sweep of two
  /// pointers over the sorted values.
  static std::vector<std::uint32_t> counts_near(const std::vector<double>& d, double tol) {
    std::vector<std::pair<double, std::uint32_t>> by(d.size());
    for (std::uint32_t i = 0; i < d.size(); ++i) by[i] = {d[i], i};
    std::sort(by.begin(), by.end());
    std::vector<std::uint32_t> count(d.size());
    std::size_t lo = 0, hi = 0;
    for (std::size_t k = 0; k < by.size(); ++k) {
      while (by[lo].first < by[k].first - tol) ++lo;
      while (hi < by.size() && by[hi].first <= by[k].first + tol) ++hi;
      count[by[k].second] = std::uint32_t(hi - lo);
    }
    return count;
  }

  /// The first anchor: the rarest distance to the centroid (away from it);
  /// the second: the rarest of those away from the first one's line, the
  /// farthest from it on a tie.
  bool choose_anchors(const std::vector<double>& da) {
    const std::vector<std::uint32_t> count = counts_near(da, tol_);
    const double floor = 4 * tol_;
    std::size_t best = SIZE_MAX;
    bool have_p = false;
    for (std::size_t i = 0; i < a_.size(); ++i) {
      if (da[i] <= floor) continue;
      if (count[i] < best) best = count[i], p_ = i, have_p = true;
    }
    if (!have_p) return false;
    const vec3<double> u = a_[p_] - ca_;
    const double nu = norm(u);
    best = SIZE_MAX;
    double spread = 0;
    bool have_q = false;
    for (std::size_t i = 0; i < a_.size(); ++i) {
      if (count[i] > best) continue;
      const double side = norm(cross(u, a_[i] - ca_)) / nu;  // distance from the first anchor's line
      if (side <= floor) continue;
      if (count[i] < best || side > spread) best = count[i], spread = side, q_ = i, have_q = true;
    }
    return have_q;
  }

  /// 16 probes: the farthest vertex from the centroid (the most sensitive
  /// to a wrong frame) and 15 spread evenly through the file's order.
  void choose_probes(const std::vector<double>& da) {
    probes_.push_back(std::uint32_t(std::max_element(da.begin(), da.end()) - da.begin()));
    const std::size_t k = std::min<std::size_t>(15, a_.size());
    for (std::size_t j = 0; j < k; ++j) probes_.push_back(std::uint32_t(j * (a_.size() - 1) / std::max<std::size_t>(k - 1, 1)));
  }

  /// The rms distance from the images r (a - ca) + cb to their nearest END points.
  double rms_under(const mat3<double>& r) const {
    double s2 = 0;
    for (const auto& p : a_) {
      const vec3<double> x = r * (p - ca_) + cb_;
      const std::int64_t j = nearest(x, std::numeric_limits<double>::infinity(), nullptr);
      s2 += dot(b_[std::size_t(j)] - x, b_[std::size_t(j)] - x);
    }
    return std::sqrt(s2 / double(a_.size()));
  }

  /// The principal axes of points about c, as the columns of a rotation.
  static mat3<double> principal_axes(const std::vector<vec3<double>>& p, const vec3<double>& c) {
    std::array<std::array<double, 3>, 3> m{};
    for (const auto& v : p)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) m[std::size_t(i)][std::size_t(j)] += (v[i] - c[i]) * (v[j] - c[j]);
    const auto e = sym_eigen<double, 3>(m);
    mat3<double> f(vec3<double>(e.vectors[0][0], e.vectors[0][1], e.vectors[0][2]),
                   vec3<double>(e.vectors[1][0], e.vectors[1][1], e.vectors[1][2]),
                   vec3<double>(e.vectors[2][0], e.vectors[2][1], e.vectors[2][2]));
    if (glm::determinant(f) < 0) f[2] = -f[2];
    return f;
  }

  static mat3<double> frame(const vec3<double>& u, const vec3<double>& v) {
    const vec3<double> e1 = u / norm(u);
    const vec3<double> w = v - e1 * dot(v, e1);
    const vec3<double> e2 = w / norm(w);
    return mat3<double>(e1, e2, cross(e1, e2));
  }

  /// The nearest `to` point within `reach` of x that `used` does not hold
  /// (all of them when used is empty), or -1; `first` says whether it is
  /// the nearest of all.
  std::int64_t nearest(const vec3<double>& x, double reach, const std::vector<bool>* used, bool* first = nullptr) const {
    const double q[3] = {x.x, x.y, x.z};
    for (std::size_t k = 1;; k *= 8) {
      k = std::min(k, b_.size());
      idx_.resize(k);
      d2_.resize(k);
      const std::size_t found = tree_.knnSearch(q, k, idx_.data(), d2_.data());
      for (std::size_t i = 0; i < found; ++i) {
        if (d2_[i] > reach * reach) return -1;
        if (!used || !(*used)[idx_[i]]) {
          if (first) *first = i == 0 && k == 1;
          return idx_[i];
        }
      }
      if (found < k || k == b_.size()) return -1;
    }
  }

  void try_frame(std::uint32_t bp, std::uint32_t bq) {
    ++tried;
    const mat3<double> r = frame(b_[bp] - cb_, b_[bq] - cb_) * glm::transpose(frame(a_[p_] - ca_, a_[q_] - ca_));
    auto image = [&](std::size_t i) { return r * (a_[i] - ca_) + cb_; };
    // Slack for the frame's own error: anchors matched within tol turn the
    // frame by up to about tol / distance, which far vertices magnify.
    const double reach = 3 * tol_;
    double probe2 = 0;  // the probes' squared distances to their nearest END points
    bool near_all = true;
    for (const std::uint32_t i : probes_) {
      const vec3<double> x = image(i);
      const std::int64_t j = nearest(x, std::numeric_limits<double>::infinity(), nullptr);
      const double d2 = dot(b_[std::size_t(j)] - x, b_[std::size_t(j)] - x);
      probe2 += d2;
      near_all = near_all && d2 <= reach * reach;
    }
    if (probe2 < best_probe2_) best_probe2_ = probe2, best_frame_ = r;
    if (!near_all) return;
    std::vector<bool> used(b_.size(), false);
    std::vector<std::uint32_t> partner(a_.size()), crossed;
    for (std::size_t i = 0; i < a_.size(); ++i) {
      bool first = true;
      const std::int64_t j = nearest(image(i), reach, &used, &first);
      if (j < 0) {
        best_matched = std::max(best_matched, i);
        return;
      }
      used[std::size_t(j)] = true;
      partner[i] = std::uint32_t(j);
      if (!first) crossed.push_back(std::uint32_t(i));
    }
    settle(partner, crossed, image);
    std::vector<vec3<double>> to(a_.size());
    for (std::size_t i = 0; i < a_.size(); ++i) to[i] = b_[partner[i]];
    const auto fit = fit_rigid(a_, to);
    best_rms = std::min(best_rms, double(fit.rms));
    if (!(fit.rms <= tol_)) return;
    best_matched = a_.size();
    for (const auto& m : motions)  // the same symmetry, found from other anchors
      if (angle_between(m.rotation, fit.transform.rotation) < 1e-6 && norm(m.translation - fit.transform.translation) <= tol_)
        return;
    motions.push_back(fit.transform);
    partners.push_back(std::move(partner));
  }

  /// Near-duplicates (distinct points closer than the reach) may have been
  /// taken crossed by the greedy pass (`crossed`: the vertices that did not
  /// get the nearest point of their image): swap two partners when the
  /// nearest `to` point of a vertex's image belongs to another vertex and
  /// swapping shortens the two pairs together.
  template <class F>
  void settle(std::vector<std::uint32_t>& partner, const std::vector<std::uint32_t>& crossed, const F& image) const {
    if (crossed.empty()) return;
    std::vector<std::uint32_t> owner(b_.size());
    for (std::uint32_t i = 0; i < partner.size(); ++i) owner[partner[i]] = i;
    for (int pass = 0; pass < 2; ++pass)
      for (const std::uint32_t i : crossed) {
        const vec3<double> xi = image(i);
        const std::int64_t j = nearest(xi, 3 * tol_, nullptr);
        if (j < 0 || std::uint32_t(j) == partner[i]) continue;
        const std::uint32_t other = owner[std::size_t(j)];
        const vec3<double> xo = image(other);
        const auto d2 = [](const vec3<double>& x, const vec3<double>& y) { return dot(x - y, x - y); };
        if (d2(xi, b_[std::size_t(j)]) + d2(xo, b_[partner[i]]) < d2(xi, b_[partner[i]]) + d2(xo, b_[std::size_t(j)])) {
          std::swap(partner[i], partner[other]);
          owner[partner[i]] = i;
          owner[partner[other]] = other;
        }
      }
  }

  void search() {
    std::vector<std::pair<double, std::uint32_t>> by_distance(b_.size());
    for (std::uint32_t j = 0; j < b_.size(); ++j) by_distance[j] = {norm(b_[j] - cb_), j};
    std::sort(by_distance.begin(), by_distance.end());  // by distance, then index: deterministic
    std::vector<double> sorted(b_.size());
    std::vector<std::uint32_t> order(b_.size());
    for (std::size_t k = 0; k < by_distance.size(); ++k) sorted[k] = by_distance[k].first, order[k] = by_distance[k].second;
    auto near = [&](double d) {
      const auto lo = std::lower_bound(sorted.begin(), sorted.end(), d - tol_) - sorted.begin();
      const auto hi = std::upper_bound(sorted.begin(), sorted.end(), d + tol_) - sorted.begin();
      return std::vector<std::uint32_t>(order.begin() + lo, order.begin() + hi);
    };
    const double dp = norm(a_[p_] - ca_), dq = norm(a_[q_] - ca_), pq = norm(a_[q_] - a_[p_]);
    const std::vector<std::uint32_t> qs = near(dq);
    for (const std::uint32_t bp : near(dp))
      for (const std::uint32_t bq : qs) {
        if (std::abs(norm(b_[bq] - b_[bp]) - pq) > 2 * tol_) continue;
        if (norm(cross(b_[bp] - cb_, b_[bq] - cb_)) <= 1e-12 * dp * dq) continue;
        if (tried >= max_) {
          exhausted = true;
          return;
        }
        try_frame(bp, bq);
      }
  }

  const std::vector<vec3<double>>& a_;
  const std::vector<vec3<double>>& b_;
  double tol_;
  std::size_t max_;
  vec3<double> ca_{0}, cb_{0};
  std::size_t p_ = 0, q_ = 0;
  std::vector<std::uint32_t> probes_;
  double best_probe2_ = std::numeric_limits<double>::infinity();
  mat3<double> best_frame_{1.0};
  match_cloud cloud_;
  match_tree tree_;
  mutable std::vector<std::uint32_t> idx_;
  mutable std::vector<double> d2_;
};

}  // namespace detail

/// The rigid motion taking `from` onto `to`, two copies of one point set in
/// any order, with the one-to-one correspondence (partner[i] is the `to`
/// point of `from` point i) and every symmetry that fits.
/// Returns a status, never throws for bad data: ok or symmetric with the
/// match (of several symmetries, the one that turns least; the caller
/// decides whether that will do); otherwise why not: mirror_image and
/// scaled (with `scale`) when `to` is one, no_match with the most points
/// any frame matched, degenerate for collinear sets, too_many_hypotheses.
/// Deterministic: the same input gives the same output.
/// Numerics: in double; the final transform is fit_rigid's over all pairs,
/// so exact data are recovered to rounding (1e-15 rad in double).
template <class T>
match_result<T> match_rigid(const std::vector<vec3<T>>& from, const std::vector<vec3<T>>& to,
                            const match_options<T>& options = {}) {
  match_result<T> out;
  if (from.size() != to.size()) return out.status = match_status::size_mismatch, out;
  if (from.size() < 3) return out.status = match_status::too_few_points, out;
  if (!(options.tolerance > T(0)) || !std::isfinite(double(options.tolerance)))
    return out.status = match_status::non_finite, out;
  std::vector<vec3<double>> a(from.size()), b(to.size());
  for (std::size_t i = 0; i < from.size(); ++i) {
    a[i] = detail::cast<double>(from[i]);
    b[i] = detail::cast<double>(to[i]);
    if (!detail::finite(a[i]) || !detail::finite(b[i])) return out.status = match_status::non_finite, out;
  }
  const double tol = double(options.tolerance);
  detail::congruence c(a, b, tol, options.max_hypotheses);
  if (!c.run()) return out.status = match_status::degenerate, out;
  out.tried = c.tried;
  out.best_matched = c.best_matched;
  if (c.motions.empty()) {
    out.best_rms = T(c.best_rms_found());
    out.status = c.exhausted ? match_status::too_many_hypotheses : match_status::no_match;
    if (c.exhausted || !options.diagnose) return out;
    // A mirror image, or a scaled copy? Say so rather than "no match".
    std::vector<vec3<double>> other = b;
    for (auto& v : other) v.x = -v.x;
    detail::congruence m(a, other, tol, options.max_hypotheses);
    if (m.run() && !m.motions.empty()) return out.status = match_status::mirror_image, out;
    vec3<double> ca(0), cb(0);
    double ra = 0, rb = 0;
    for (std::size_t i = 0; i < a.size(); ++i) ca += a[i] / double(a.size()), cb += b[i] / double(b.size());
    for (std::size_t i = 0; i < a.size(); ++i) ra += detail::dot(a[i] - ca, a[i] - ca), rb += detail::dot(b[i] - cb, b[i] - cb);
    ra = std::sqrt(ra / double(a.size())), rb = std::sqrt(rb / double(b.size()));
    if (std::abs(rb - ra) > tol && rb > 0 && ra > 0) {
      for (std::size_t i = 0; i < b.size(); ++i) other[i] = cb + (b[i] - cb) * (ra / rb);
      detail::congruence s(a, other, tol, options.max_hypotheses);
      if (s.run() && !s.motions.empty()) {
        out.scale = T(rb / ra);
        return out.status = match_status::scaled, out;
      }
    }
    return out;
  }
  std::size_t pick = 0;
  for (std::size_t k = 1; k < c.motions.size(); ++k)
    if (c.motions[k].rotation.angle() < c.motions[pick].rotation.angle()) pick = k;
  out.status = c.motions.size() > 1 ? match_status::symmetric : match_status::ok;
  out.partner = std::move(c.partners[pick]);
  for (const auto& m : c.motions)
    out.symmetries.push_back({quat<T>{T(m.rotation.x), T(m.rotation.y), T(m.rotation.z), T(m.rotation.w)},
                              detail::cast<T>(m.translation)});
  out.transform = out.symmetries[pick];
  double s2 = 0, worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double d = detail::norm(c.motions[pick].apply(a[i]) - b[out.partner[i]]);
    s2 += d * d;
    worst = std::max(worst, d);
  }
  out.rms = T(std::sqrt(s2 / double(a.size())));
  out.max_error = T(worst);
  return out;
}

}  // namespace posetween
