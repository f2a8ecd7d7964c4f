#include "plan/motion_plan.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "common/console.hpp"
#include "plan/part_groups.hpp"
#include "plan/schedule.hpp"

namespace posetween::scene {
namespace {

/// all[index[i]] for every i; no copy when index is 0, 1, ..., all.size() - 1
/// (a whole mesh: ten million vertices are 240 MB).
class gather {
 public:
  gather(const std::vector<vec3d>& all, const std::vector<std::uint32_t>& index) : all_(all) {
    bool identity = index.size() == all.size();
    for (std::size_t i = 0; identity && i < index.size(); ++i) identity = index[i] == i;
    if (identity) return;
    copy_.reserve(index.size());
    for (const std::uint32_t i : index) copy_.push_back(all[i]);
    copied_ = true;
  }
  operator const std::vector<vec3d>&() const { return copied_ ? copy_ : all_; }
  bool operator==(const std::vector<vec3d>& o) const { return static_cast<const std::vector<vec3d>&>(*this) == o; }

 private:
  const std::vector<vec3d>& all_;
  std::vector<vec3d> copy_;
  bool copied_ = false;
};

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

motion_plan::motion_plan(const mesh& start, std::vector<part> parts, std::vector<matched_pose> keys,
                         const plan_settings& settings, std::vector<std::string>& warnings)
    : start_(start), parts_(std::move(parts)), ease_(settings.ease) {
  diagonal_ = bbox_diagonal(start.positions);
  relative_tolerance_ = settings.tolerance;
  tolerance_ = settings.tolerance * diagonal_;
  for (std::size_t j = 0; j < keys.size(); ++j)
    keys_.push_back({keys[j].path, settings.key_frames[j], std::move(keys[j].positions), std::move(keys[j].normals)});
  fit_parts(warnings);
  // A schedule times bodies one by one, so nodes no longer move in their
  // parents' frames: parts that move as one still form one body.
  if (settings.schedule.mode != schedule_mode::together || !follow_hierarchy(settings)) {
    group_parts();
    for (body& b : bodies_) make_body(b, settings);
  }
  vertex_body_.assign(start.positions.size(), 0);
  for (std::size_t b = 0; b < bodies_.size(); ++b)
    for (const std::uint32_t v : bodies_[b].vertices) vertex_body_[v] = std::uint32_t(b);
}

void motion_plan::fit_parts(std::vector<std::string>& warnings) {
  part_fits_.assign(parts_.size(), std::vector<posetween::fit_result<double>>(keys_.size()));
  const std::string& start_path = keys_[0].path;
  for (std::size_t p = 0; p < parts_.size(); ++p) {
    const gather from_all(start_.positions, parts_[p].vertices);
    const std::vector<vec3d>& from = from_all;
    auto& fits = part_fits_[p];
    fits[0].status = posetween::fit_status::ok;
    fits[0].rms = fits[0].max_error = 0;
    for (std::size_t j = 1; j < keys_.size(); ++j) {
      const gather to_all(key_positions(j), parts_[p].vertices);
      const std::vector<vec3d>& to = to_all;
      fits[j] = posetween::fit_rigid(from, to);
      const auto& fit = fits[j];
      const std::string who = parts_.size() > 1 ? "part '" + parts_[p].name + "' of " : std::string();
      if (fit.status != posetween::fit_status::ok && fit.status != posetween::fit_status::degenerate)
        throw run_error(start_path + " -> " + keys_[j].path + ": cannot fit " + who + "the pose: " +
                        posetween::to_string(fit.status));
      if (from == to) {  // a part that does not move stays still, to the last bit
        fits[j].transform = rigidd::identity();
        fits[j].rms = fits[j].max_error = 0;
      }
      if (parts_.size() == 1)
        warn_about(fit, keys_.size() > 2 ? keys_[j].path + ": " : std::string(), warnings);
      else if (fit.status == posetween::fit_status::ok && fit.uniqueness < 1e-6)
        warn_about(fit, keys_[j].path + ": part '" + parts_[p].name + "': ", warnings);
    }
  }
}

void motion_plan::group_parts() {
  body_of_.assign(parts_.size(), 0);
  if (parts_.size() == 1) {  // one body: nothing to compare
    bodies_.emplace_back();
    bodies_[0].parts = {0};
    bodies_[0].vertices = parts_[0].vertices;
    bodies_[0].name = parts_[0].name;
    return;
  }
  // Every part's vertices at every key (0: START).
  std::vector<std::vector<std::vector<vec3d>>> at(keys_.size(), std::vector<std::vector<vec3d>>(parts_.size()));
  for (std::size_t j = 0; j < keys_.size(); ++j)
    for (std::size_t p = 0; p < parts_.size(); ++p) at[j][p] = gather(key_positions(j), parts_[p].vertices);
  body_of_ = group_by_motion(at, part_fits_, tolerance_);
  for (std::size_t p = 0; p < parts_.size(); ++p) {
    if (body_of_[p] == bodies_.size()) bodies_.emplace_back();
    bodies_[body_of_[p]].parts.push_back(p);
  }
  for (body& b : bodies_) {
    for (const std::size_t p : b.parts) b.vertices.insert(b.vertices.end(), parts_[p].vertices.begin(), parts_[p].vertices.end());
    std::sort(b.vertices.begin(), b.vertices.end());
    b.name = parts_[b.parts[0]].name;
    if (b.parts.size() > 1) b.name += " (+" + std::to_string(b.parts.size() - 1) + " parts)";
  }
}

posetween::path_options<double> motion_plan::path_options(const plan_settings& settings) const {
  posetween::path_options<double> o;
  o.kind = settings.interp;
  o.segment_motion = settings.motion;
  o.ends = settings.ends;
  o.ease = settings.ease;
  o.turns = settings.turns;
  return o;
}

/// The residual d = X^-1(key) - START of every key of body b, computed
/// about the pivot as R^T (key - X(c)) - (p - c): its terms (stored) and its
/// largest size; and whether the body stays still.
void motion_plan::residuals(body& b, const std::vector<vec3d>& from) {
  b.still = true;
  for (std::size_t j = 1; j < keys_.size(); ++j) {
    key_fit& k = b.keys[j];
    const gather to_all(key_positions(j), b.vertices);
    const std::vector<vec3d>& to = to_all;
    b.still = b.still && from == to;
    k.rt = glm::transpose(k.fit.transform.rotation.matrix());
    k.xc = k.fit.transform.apply(b.pivot);
    const std::vector<vec3d>& key = key_positions(j);
    for (std::size_t i = 0; i < from.size(); ++i)
      k.largest_residual = std::max(k.largest_residual, posetween::detail::norm(residual(k, key, b.vertices[i], from[i] - b.pivot)));
  }
}

void motion_plan::make_body(body& b, const plan_settings& settings) {
  const gather from_all(start_.positions, b.vertices);
  const std::vector<vec3d>& from = from_all;
  b.pivot = settings.pivot ? *settings.pivot : centroid(from);
  b.keys.resize(keys_.size());
  b.keys[0].fit = part_fits_[b.parts[0]][0];
  b.keys[0].fit.transform = rigidd::identity();
  for (std::size_t j = 1; j < keys_.size(); ++j) {
    key_fit& k = b.keys[j];
    const bool one_part = b.parts.size() == 1;
    if (one_part) {
      k.fit = part_fits_[b.parts[0]][j];
      continue;
    }
    const gather to_all(key_positions(j), b.vertices);
    const std::vector<vec3d>& to = to_all;
    k.fit = posetween::fit_rigid(from, to);
    if (from == to) {
      k.fit.transform = rigidd::identity();
      k.fit.rms = k.fit.max_error = 0;
    }
  }
  residuals(b, from);
  std::vector<rigidd> poses;
  std::vector<double> times;
  for (std::size_t j = 0; j < keys_.size(); ++j) {
    poses.push_back(b.keys[j].fit.transform);
    times.push_back(double(keys_[j].frame));
  }
  posetween::path_options<double> o = path_options(settings);
  o.pivot = b.pivot;
  b.path = posetween::make_path(poses, times, o);
  if (!b.path) {
    const std::string who = bodies_.size() > 1 ? " (" + b.name + ")" : std::string();
    const std::string why =
        b.path.status() == posetween::path_status::undefined_turn_axis
            ? "--turns asks for extra turns on a segment whose poses do not rotate (no axis to turn about)"
        : b.path.status() == posetween::path_status::not_converged
            ? "the smooth path's key rates did not converge (segments of very different durations next to fast "
              "turns); make --key-frames more even, or use --interp linear"
        : b.path.status() == posetween::path_status::too_many_turns
            ? "--turns asks a smooth path for more extra turns than it can take (about 2,000 in all); use "
              "fewer turns, or --interp linear (which takes any number)"
            : std::string("cannot build the path: ") + posetween::to_string(b.path.status());
    throw run_error(keys_.front().path + " ... " + keys_.back().path + who + ": " + why);
  }
}

/// Hierarchy mode, when the keys share START's glTF node hierarchy and every
/// part's mesh is the same in every key (its vertices follow its node's
/// world motion within the tolerance): one body per part, moved by its
/// node's world motion. False (and nothing changed) otherwise.
bool motion_plan::follow_hierarchy(const plan_settings& settings) {
  if (!settings.hierarchy || parts_.size() < 2) return false;
  for (const part& p : parts_)
    if (p.node < 0) return false;
  std::vector<std::string> paths;
  std::vector<double> times;
  for (const auto& k : keys_) {
    paths.push_back(k.path);
    times.push_back(double(k.frame));
  }
  posetween::path_options<double> o = path_options(settings);
  node_tracks tracks(*settings.hierarchy, paths, times, parts_, start_.positions, o);
  std::vector<body> bodies(parts_.size());
  for (std::size_t p = 0; p < parts_.size(); ++p) {
    body& b = bodies[p];
    b.name = parts_[p].name;
    b.parts = {p};
    b.vertices = parts_[p].vertices;
    const gather from_all(start_.positions, b.vertices);
    const std::vector<vec3d>& from = from_all;
    b.pivot = centroid(from);
    b.keys.resize(keys_.size());
    b.keys[0].fit = part_fits_[p][0];
    b.keys[0].fit.transform = rigidd::identity();
    for (std::size_t j = 1; j < keys_.size(); ++j) {
      key_fit& k = b.keys[j];
      k.fit = part_fits_[p][j];
      k.fit.transform = tracks.key_motion(std::size_t(parts_[p].node), j);
      k.fit.rms = rms_under(k.fit.transform, from, gather(key_positions(j), b.vertices));
      if (k.fit.rms > tolerance_) return false;  // the mesh itself changed: fit the world motions instead
    }
    residuals(b, from);
  }
  tracks_.emplace(std::move(tracks));
  bodies_ = std::move(bodies);
  body_of_.resize(parts_.size());
  for (std::size_t p = 0; p < parts_.size(); ++p) body_of_[p] = p;
  return true;
}

void motion_plan::check_rigidity() const {
  for (std::size_t j = 1; j < keys_.size(); ++j)
    for (std::size_t p = 0; p < parts_.size(); ++p) {
      const auto& fit = part_fits_[p][j];
      if (!(fit.rms > tolerance_)) continue;
      const std::string what = parts_.size() > 1 ? ": part '" + parts_[p].name + "' is not a rigid motion of its match in "
                                                 : ": not a rigid motion of ";
      throw run_error(keys_[j].path + what + keys_[0].path + ": rms " + fmt(fit.rms) + " exceeds the tolerance " +
                      fmt(tolerance_) + " (" + fmt(relative_tolerance_) + " of the bounding-box diagonal " +
                      fmt(diagonal_) +
                      "); the poses are different shapes or list their vertices in different orders (--tolerance to relax)");
    }
}

void motion_plan::schedule(const plan_settings& settings, const std::function<bool()>& cancelled,
                           std::vector<std::string>& warnings) {
  if (settings.schedule.mode == schedule_mode::together) return;
  schedule_outcome s = make_schedule(*this, settings.schedule, cancelled);
  timings_ = std::move(s.timings);
  schedule_ = std::move(s.record);
  warnings.insert(warnings.end(), s.warnings.begin(), s.warnings.end());
}

motion_plan::timed motion_plan::timed_at(std::size_t b, double k) const {
  if (timings_.empty()) return {k, vec3d(0)};
  const place at = locate(k);
  const double f0 = double(keys_[at.segment].frame), df = double(keys_[at.segment + 1].frame) - f0;
  const body_timing::place p = timings_[at.segment][b].at((k - f0) / df);
  return {p.u == 1 ? f0 + df : f0 + p.u * df, p.offset};
}

rigidd motion_plan::pose(std::size_t b, double k) const {
  if (bodies_[b].still) return rigidd::identity();
  if (tracks_) return tracks_->world_motion(std::size_t(parts_[bodies_[b].parts[0]].node), k);
  if (timings_.empty()) return bodies_[b].path.at(k);
  const timed t = timed_at(b, k);
  rigidd x = bodies_[b].path.at(t.k);
  x.translation += t.offset;
  return x;
}

motion_plan::place motion_plan::locate(double k) const {
  place p;
  for (std::size_t j = 0; j < keys_.size(); ++j)
    if (double(keys_[j].frame) == k) p.key = j;
  std::size_t i = 0;
  while (i + 2 < keys_.size() && double(keys_[i + 1].frame) <= k) ++i;
  p.segment = i;
  const double f0 = double(keys_[i].frame), f1 = double(keys_[i + 1].frame);
  const double u = std::min(1.0, std::max(0.0, (k - f0) / (f1 - f0)));
  p.e = ease_.is_linear() ? u : ease_(u);
  return p;
}

void motion_plan::body_frame(const body& b, const place& p, double k, std::vector<vec3d>& pos,
                             std::vector<vec3d>& nrm) const {
  const std::size_t n = b.vertices.size();
  if (b.still) {
    for (const std::uint32_t v : b.vertices) pos[v] = start_.positions[v];
    for (const std::uint32_t v : b.vertices)
      if (v < nrm.size()) nrm[v] = start_.normals[v];
    return;
  }
  const rigidd x = tracks_ ? pose(std::size_t(&b - bodies_.data()), k) : b.path.at(k);
  const posetween::mat3<double> r = x.rotation.matrix();
  const vec3d center = x.apply(b.pivot);
  const std::size_t s = p.segment;
  const key_fit& k0 = b.keys[s];
  const key_fit& k1 = b.keys[s + 1];
  const std::vector<vec3d>& p0 = key_positions(s);  // resolved once, not per vertex
  const std::vector<vec3d>& p1 = key_positions(s + 1);
  const double e = p.e;
  if (s == 0) {  // d0 = 0
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t v = b.vertices[i];
      const vec3d local = start_.positions[v] - b.pivot;
      pos[v] = r * (local + residual(k1, p1, v, local) * e) + center;
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t v = b.vertices[i];
      const vec3d local = start_.positions[v] - b.pivot;
      pos[v] = r * (local + (residual(k0, p0, v, local) * (1 - e) + residual(k1, p1, v, local) * e)) + center;
    }
  }
  for (std::size_t i = 0; i < n; ++i)
    if (b.vertices[i] < nrm.size()) nrm[b.vertices[i]] = r * start_.normals[b.vertices[i]];
}

/// Each body at its own time: a body in a key pose takes that key's own
/// vertices (plus its offset), the others as body_frame moves them.
void motion_plan::scheduled_frame(double k, std::vector<vec3d>& pos, std::vector<vec3d>& nrm) const {
  pos.resize(start_.positions.size());
  nrm.resize(start_.normals.size());
  for (std::size_t b = 0; b < bodies_.size(); ++b) {
    const body& bd = bodies_[b];
    const timed t = timed_at(b, k);
    const place p = locate(t.k);
    if (p.key && !bd.still) {
      const std::vector<vec3d>& key = key_positions(*p.key);
      const auto r = bd.keys[*p.key].fit.transform.rotation.matrix();
      for (const std::uint32_t v : bd.vertices) pos[v] = key[v] + t.offset;
      for (const std::uint32_t v : bd.vertices)
        if (v < nrm.size()) nrm[v] = r * start_.normals[v];
      continue;
    }
    body_frame(bd, p, t.k, pos, nrm);
    if (!bd.still)
      for (const std::uint32_t v : bd.vertices) pos[v] += t.offset;
  }
}

void motion_plan::frame(double k, std::vector<vec3d>& pos, std::vector<vec3d>& nrm) const {
  const place p = locate(k);
  if (!timings_.empty()) {
    bool all_keyed = p.key.has_value();
    for (std::size_t b = 0; b < bodies_.size() && all_keyed; ++b) {
      const timed t = timed_at(b, k);
      all_keyed = t.k == k && t.offset == vec3d(0);
    }
    if (!all_keyed) return scheduled_frame(k, pos, nrm);
  }
  if (p.key) {
    const plan_key& key = keys_[*p.key];
    pos = key_positions(*p.key);
    if (!start_.normals.empty()) {
      if (*p.key == 0 && key.positions.empty()) {
        nrm = start_.normals;
      } else if (key.normals.size() == start_.normals.size()) {
        nrm = key.normals;
      } else {
        nrm.resize(start_.normals.size());
        for (const body& b : bodies_) {
          const auto r = b.keys[*p.key].fit.transform.rotation.matrix();
          for (const std::uint32_t v : b.vertices) nrm[v] = r * start_.normals[v];
        }
      }
    }
    return;
  }
  pos.resize(start_.positions.size());
  nrm.resize(start_.normals.size());
  for (const body& b : bodies_) body_frame(b, p, k, pos, nrm);
}

std::size_t motion_plan::morph_target_count(std::size_t b) const {
  const body& bd = bodies_[b];
  double largest = 0;
  for (const auto& k : bd.keys) largest = std::max(largest, k.largest_residual);
  // A residual below float resolution needs no morph target.
  return largest > 1e-7 * diagonal_ ? bd.keys.size() - 1 : 0;
}

const std::vector<vec3d>& motion_plan::key_positions(std::size_t j) const {
  return j == 0 && keys_[0].positions.empty() ? start_.positions : keys_[j].positions;
}

void motion_plan::morph_weights(std::size_t b, double k, std::vector<double>& weights) const {
  const place p = locate(timed_at(b, k).k);
  weights.assign(keys_.size() - 1, 0.0);
  if (p.segment > 0) weights[p.segment - 1] = 1 - p.e;  // target j - 1 carries key j's residual
  weights[p.segment] = p.e;
}

}  // namespace posetween::scene
