#include "plan/part_groups.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>

namespace posetween::scene {
namespace {

using rigidd = posetween::rigidd;

/// A lower bound of l2 + l3, the two smaller eigenvalues of the covariance
/// of p about its centroid c: with e2 the sum of the 2x2 principal minors,
/// e2 = l1 (l2 + l3) + l2 l3 <= 1.25 trace (l2 + l3).
double spread_across(const std::vector<vec3d>& p, const vec3d& c) {
  double xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
  for (const vec3d& v : p) {
    const vec3d d = v - c;
    xx += d.x * d.x, xy += d.x * d.y, xz += d.x * d.z, yy += d.y * d.y, yz += d.y * d.z, zz += d.z * d.z;
  }
  const double n = double(std::max<std::size_t>(p.size(), 1));
  xx /= n, xy /= n, xz /= n, yy /= n, yz /= n, zz /= n;
  const double trace = xx + yy + zz;
  const double e2 = xx * yy - xy * xy + xx * zz - xz * xz + yy * zz - yz * yz;
  return trace > 0 && e2 > 0 ? e2 / (2 * trace) : 0;  // 2: margin for the rounding of e2
}

double size(const vec3d& x) { return std::abs(x.x) + std::abs(x.y) + std::abs(x.z); }

class grouping {
 public:
  grouping(const std::vector<std::vector<std::vector<vec3d>>>& at,
           const std::vector<std::vector<posetween::fit_result<double>>>& fits, double tolerance)
      : at_(at), fits_(fits), tolerance_(tolerance), parts_(fits.size()) {
    mean_.assign(at.size(), std::vector<vec3d>(parts_));
    for (std::size_t j = 0; j < at.size(); ++j)
      for (std::size_t p = 0; p < parts_; ++p) mean_[j][p] = centroid(at[j][p]);
    measure_reach();
  }

  std::vector<std::size_t> run() {
    std::vector<std::size_t> body_of(parts_, 0);
    std::vector<std::size_t> nearby;
    for (std::size_t p = 0; p < parts_; ++p) {
      candidates(p, nearby);
      std::size_t b = representative_.size();
      for (const std::size_t c : nearby)
        if (agree(p, representative_[c])) {
          b = c;
          break;
        }
      if (b == representative_.size()) add_body(p);
      body_of[p] = b;
    }
    return body_of;
  }

 private:
  /// Does r's motion carry p through every key within the tolerance? The
  /// centroid alone decides most pairs: the rms is at least the distance
  /// between the mean of the moved points and the mean of their targets.
  bool carries(std::size_t r, std::size_t p) const {
    for (std::size_t j = 1; j < at_.size(); ++j)
      if (posetween::detail::norm(fits_[r][j].transform.apply(mean_[0][p]) - mean_[j][p]) > tolerance_) return false;
    for (std::size_t j = 1; j < at_.size(); ++j)
      if (rms_under(fits_[r][j].transform, at_[0][p], at_[j][p]) > tolerance_) return false;
    return true;
  }

  /// p joins r's body when r's motion carries p and (unless p's own
  /// rotation is undetermined) p's motion carries r.
  bool agree(std::size_t p, std::size_t r) const {
    if (!carries(r, p)) return false;
    bool determined = true;
    for (std::size_t j = 1; j < at_.size(); ++j) determined = determined && fits_[p][j].status == fit_status::ok;
    return !determined || carries(p, r);
  }

  /// Each part's anchor (its motion's image of the scene's centre at key 1)
  /// and reach rho_p (see group_by_motion; infinite: no bound), and the
  /// grid's cell: the median reach.
  void measure_reach() {
    anchor_.assign(parts_, vec3d(0));
    reach_.assign(parts_, std::numeric_limits<double>::infinity());
    if (at_.size() < 2) return;
    vec3d c0(0);
    for (std::size_t p = 0; p < parts_; ++p) c0 += mean_[0][p] / double(parts_);
    std::vector<double> finite;
    for (std::size_t p = 0; p < parts_; ++p) {
      anchor_[p] = fits_[p][1].transform.apply(c0);
      const double spread = spread_across(at_[0][p], mean_[0][p]);
      const double e = tolerance_ + fits_[p][1].rms;
      if (!(spread > 0) || !std::isfinite(e) || !std::isfinite(size(anchor_[p]))) continue;
      const double lever = posetween::detail::norm(c0 - mean_[0][p]) / std::sqrt(spread);
      // Plus rounding: the centroids, the anchors and the motions' images
      // are each exact to a few ulps of their size.
      reach_[p] = e * (1 + lever) + 1e-12 * (size(c0) + size(mean_[0][p]) + size(mean_[1][p]) + size(anchor_[p])) * (1 + lever);
      finite.push_back(reach_[p]);
    }
    if (finite.empty()) return;
    std::nth_element(finite.begin(), finite.begin() + std::ptrdiff_t(finite.size() / 2), finite.end());
    cell_ = std::max(finite[finite.size() / 2], tolerance_ > 0 ? tolerance_ : std::numeric_limits<double>::min());
  }

  using cell_key = std::uint64_t;
  /// The cell of coordinate x (clamped: far cells may share a key; the
  /// exact distance test then sorts them out).
  std::int64_t cell_of(double x) const {
    const double c = std::floor(x / cell_);
    return std::int64_t(std::max(-1e6, std::min(1e6, c)));
  }
  static cell_key key_of(std::int64_t x, std::int64_t y, std::int64_t z) {
    const auto u = [](std::int64_t v) { return std::uint64_t(v + (std::int64_t(1) << 20)) & ((1u << 21) - 1); };
    return u(x) << 42 | u(y) << 21 | u(z);
  }

  void add_body(std::size_t p) {
    const std::size_t b = representative_.size();
    representative_.push_back(p);
    if (!(cell_ > 0) || !std::isfinite(size(anchor_[p]))) {
      unplaced_.push_back(b);
      return;
    }
    grid_[key_of(cell_of(anchor_[p].x), cell_of(anchor_[p].y), cell_of(anchor_[p].z))].push_back(b);
  }

  /// The bodies p could agree with, ascending.
  void candidates(std::size_t p, std::vector<std::size_t>& out) const {
    out.clear();
    const std::size_t bodies = representative_.size();
    const double rho = reach_[p];
    std::int64_t lo[3], hi[3];
    double cells = 1;
    if (cell_ > 0 && std::isfinite(rho))
      for (int k = 0; k < 3; ++k) {
        lo[k] = cell_of(anchor_[p][k] - rho), hi[k] = cell_of(anchor_[p][k] + rho);
        cells *= double(hi[k] - lo[k] + 1);
      }
    if (!(cell_ > 0) || !std::isfinite(rho) || cells > double(bodies)) {
      for (std::size_t b = 0; b < bodies; ++b) out.push_back(b);
      return;
    }
    for (std::int64_t x = lo[0]; x <= hi[0]; ++x)
      for (std::int64_t y = lo[1]; y <= hi[1]; ++y)
        for (std::int64_t z = lo[2]; z <= hi[2]; ++z) {
          const auto it = grid_.find(key_of(x, y, z));
          if (it == grid_.end()) continue;
          for (const std::size_t b : it->second)
            if (!(posetween::detail::norm(anchor_[representative_[b]] - anchor_[p]) > rho)) out.push_back(b);
        }
    out.insert(out.end(), unplaced_.begin(), unplaced_.end());
    std::sort(out.begin(), out.end());
  }

  const std::vector<std::vector<std::vector<vec3d>>>& at_;
  const std::vector<std::vector<posetween::fit_result<double>>>& fits_;
  const double tolerance_;
  const std::size_t parts_;
  std::vector<std::vector<vec3d>> mean_;  // [key][part]
  std::vector<vec3d> anchor_;
  std::vector<double> reach_;
  double cell_ = 0;
  std::vector<std::size_t> representative_;  // of each body
  std::unordered_map<cell_key, std::vector<std::size_t>> grid_;
  std::vector<std::size_t> unplaced_;  // bodies whose anchor is not finite
};

}  // namespace

vec3d centroid(const std::vector<vec3d>& p) {
  vec3d sum(0);
  for (const auto& v : p) sum += v;
  return p.empty() ? sum : sum / double(p.size());
}

double rms_under(const posetween::rigidd& x, const std::vector<vec3d>& a, const std::vector<vec3d>& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const vec3d d = x.apply(a[i]) - b[i];
    s += posetween::detail::dot(d, d);
  }
  return a.empty() ? 0 : std::sqrt(s / double(a.size()));
}

std::vector<std::size_t> group_by_motion(const std::vector<std::vector<std::vector<vec3d>>>& at,
                                         const std::vector<std::vector<posetween::fit_result<double>>>& fits,
                                         double tolerance) {
  return grouping(at, fits, tolerance).run();
}

}  // namespace posetween::scene
