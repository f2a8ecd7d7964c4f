#include "motion_plan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include "console.hpp"

namespace tween {
namespace {

double bbox_diagonal(const std::vector<vec3d>& p) {
  vec3d lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (const auto& v : p) {
    lo = glm::min(lo, v);
    hi = glm::max(hi, v);
  }
  return posetween::detail::norm(hi - lo);
}

vec3d centroid(const std::vector<vec3d>& p) {
  vec3d sum(0);
  for (const auto& v : p) sum += v;
  return sum / double(p.size());
}

/// The warnings a fit that succeeded may still deserve.
void warn_about(const posetween::fit_result<double>& fit, const std::string& prefix, std::vector<std::string>& warnings) {
  using posetween::fit_status;
  if (fit.status == fit_status::ok && fit.uniqueness < 1e-6)
    warnings.push_back(prefix + "the rotation is barely determined (uniqueness " + fmt(fit.uniqueness, 2) +
                       "): the mesh is nearly collinear, so noise in the poses moves its roll about itself");
  if (fit.status == fit_status::degenerate)
    warnings.push_back(prefix + (fit.rank == 0 ? std::string("all vertices of the mesh coincide: its rotation is "
                                                             "undetermined; moving it without turning")
                                 : fit.rank == 1 ? std::string("the mesh is collinear: its roll about itself is "
                                                               "undetermined; using the smallest rotation that fits")
                                                 : std::string("the end pose collapses to a point: its rotation is "
                                                               "undetermined")));
}

}  // namespace

motion_plan::motion_plan(const mesh& start, std::vector<matched_pose> keys, const plan_settings& settings,
                         std::vector<std::string>& warnings)
    : start_(start), ease_(settings.ease) {
  diagonal_ = bbox_diagonal(start.positions);
  relative_tolerance_ = settings.tolerance;
  tolerance_ = settings.tolerance * diagonal_;
  pivot_ = settings.pivot ? *settings.pivot : centroid(start.positions);
  local_.resize(start.positions.size());
  for (std::size_t i = 0; i < local_.size(); ++i) local_[i] = start.positions[i] - pivot_;
  for (std::size_t j = 0; j < keys.size(); ++j) {
    plan_key k;
    k.path = keys[j].path;
    k.frame = settings.key_frames[j];
    k.positions = std::move(keys[j].positions);
    k.normals = std::move(keys[j].normals);
    keys_.push_back(std::move(k));
  }
  fit_keys(warnings);
  build_path(settings);
}

void motion_plan::fit_keys(std::vector<std::string>& warnings) {
  const std::string& start_path = keys_[0].path;
  keys_[0].fit.status = posetween::fit_status::ok;
  keys_[0].fit.transform = rigidd::identity();
  keys_[0].fit.rms = keys_[0].fit.max_error = 0;
  keys_[0].residual.assign(start_.positions.size(), vec3d(0));
  for (std::size_t j = 1; j < keys_.size(); ++j) {
    plan_key& k = keys_[j];
    k.fit = posetween::fit_rigid(start_.positions, k.positions);
    const auto& fit = k.fit;
    if (fit.status != posetween::fit_status::ok && fit.status != posetween::fit_status::degenerate)
      throw run_error(start_path + " -> " + k.path + ": cannot fit: " + posetween::to_string(fit.status));
    warn_about(fit, keys_.size() > 2 ? k.path + ": " : std::string(), warnings);
    // d = X^-1(key) - START, computed about the pivot as R^T (key - X(c)) - (p - c).
    const posetween::mat3<double> rt = glm::transpose(fit.transform.rotation.matrix());
    const vec3d xc = fit.transform.apply(pivot_);
    k.residual.resize(local_.size());
    for (std::size_t i = 0; i < local_.size(); ++i) {
      k.residual[i] = rt * (k.positions[i] - xc) - local_[i];
      k.largest_residual = std::max(k.largest_residual, posetween::detail::norm(k.residual[i]));
    }
  }
}

void motion_plan::check_rigidity() const {
  for (std::size_t j = 1; j < keys_.size(); ++j) {
    const auto& fit = keys_[j].fit;
    if (fit.rms > tolerance_)
      throw run_error(keys_[j].path + ": not a rigid motion of " + keys_[0].path + ": rms " + fmt(fit.rms) +
                      " exceeds the tolerance " + fmt(tolerance_) + " (" + fmt(relative_tolerance_) +
                      " of the bounding-box diagonal " + fmt(diagonal_) +
                      "); the poses are different shapes or list their vertices in different orders (--tolerance to relax)");
  }
}

void motion_plan::build_path(const plan_settings& settings) {
  std::vector<rigidd> poses;
  std::vector<double> times;
  for (const auto& k : keys_) {
    poses.push_back(k.fit.transform);
    times.push_back(double(k.frame));
  }
  posetween::path_options<double> o;
  o.kind = settings.interp;
  o.segment_motion = settings.motion;
  o.pivot = pivot_;
  o.ends = settings.ends;
  o.ease = settings.ease;
  o.turns = settings.turns;
  path_ = posetween::make_path(poses, times, o);
  if (!path_) {
    const std::string why = path_.status() == posetween::path_status::undefined_turn_axis
                                ? "--turns asks for extra turns on a segment whose poses do not rotate (no axis to turn about)"
                                : std::string("cannot build the path: ") + posetween::to_string(path_.status());
    throw run_error(keys_.front().path + " ... " + keys_.back().path + ": " + why);
  }
}

motion_plan::place motion_plan::locate(long k) const {
  place p;
  for (std::size_t j = 0; j < keys_.size(); ++j)
    if (keys_[j].frame == k) p.key = j;
  std::size_t i = 0;
  while (i + 2 < keys_.size() && keys_[i + 1].frame <= k) ++i;
  p.segment = i;
  const double f0 = double(keys_[i].frame), f1 = double(keys_[i + 1].frame);
  const double u = std::min(1.0, std::max(0.0, (double(k) - f0) / (f1 - f0)));
  p.e = ease_.is_linear() ? u : ease_(u);
  return p;
}

void motion_plan::frame(long k, std::vector<vec3d>& pos, std::vector<vec3d>& nrm) const {
  const place p = locate(k);
  if (p.key) {
    const plan_key& key = keys_[*p.key];
    pos = key.positions;
    if (!start_.normals.empty()) {
      if (key.normals.size() == start_.normals.size()) {
        nrm = key.normals;
      } else {
        const auto r = key.fit.transform.rotation.matrix();
        nrm.resize(start_.normals.size());
        for (std::size_t i = 0; i < nrm.size(); ++i) nrm[i] = r * start_.normals[i];
      }
    }
    return;
  }
  const rigidd x = pose(k);
  const posetween::mat3<double> r = x.rotation.matrix();
  const vec3d center = x.apply(pivot_);
  const std::vector<vec3d>& d0 = keys_[p.segment].residual;
  const std::vector<vec3d>& d1 = keys_[p.segment + 1].residual;
  const double e = p.e;
  pos.resize(local_.size());
  if (p.segment == 0) {  // d0 = 0
    for (std::size_t i = 0; i < local_.size(); ++i) pos[i] = r * (local_[i] + d1[i] * e) + center;
  } else {
    for (std::size_t i = 0; i < local_.size(); ++i) pos[i] = r * (local_[i] + (d0[i] * (1 - e) + d1[i] * e)) + center;
  }
  nrm.resize(start_.normals.size());
  for (std::size_t i = 0; i < nrm.size(); ++i) nrm[i] = r * start_.normals[i];
}

std::vector<std::vector<vec3d>> motion_plan::morph_targets() const {
  double largest = 0;
  for (const auto& k : keys_) largest = std::max(largest, k.largest_residual);
  // A residual below float resolution needs no morph target.
  if (!(largest > 1e-7 * diagonal_)) return {};
  std::vector<std::vector<vec3d>> targets;
  for (std::size_t j = 1; j < keys_.size(); ++j) targets.push_back(keys_[j].residual);
  return targets;
}

void motion_plan::morph_weights(long k, std::vector<double>& weights) const {
  const place p = locate(k);
  weights.assign(keys_.size() - 1, 0.0);
  if (p.segment > 0) weights[p.segment - 1] = 1 - p.e;  // target j - 1 carries key j's residual
  weights[p.segment] = p.e;
}

}  // namespace tween
