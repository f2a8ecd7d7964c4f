#pragma once
/// \file path.hpp
/// Pose paths through K >= 2 key poses at increasing times: linear (the
/// two-pose motion of interpolate.hpp on each segment) or smooth (C2: the
/// angular velocity and acceleration, and the pivot's velocity and
/// acceleration, are continuous at every key), with easing and extra turns
/// per segment.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include <posetween/detail/rotation_spline.hpp>
#include <posetween/ease.hpp>
#include <posetween/interpolate.hpp>

namespace posetween {

/// The shape of a path between its keys.
enum class path_kind {
  /// On each segment the motion of `interpolate` (decoupled about the pivot,
  /// or screw): constant angular speed within a segment; continuous, not
  /// smooth, at the keys. With two keys, exactly `interpolate`.
  linear,
  /// An interpolating C2 path: the rotation is scipy's RotationSpline
  /// construction (a cubic in the body-frame rotation vector on each
  /// segment, the key angular rates solved so that the angular acceleration
  /// is continuous), the pivot follows a C2 cubic spline through its key
  /// positions, and the body turns about the pivot (decoupled).
  smooth
};

/// Why a path could not be built.
enum class path_status {
  ok,
  too_few_keys,          ///< fewer than 2 keys
  size_mismatch,         ///< times and keys differ in number
  times_not_increasing,  ///< key times not strictly increasing
  non_finite,            ///< a NaN or infinity in the keys, times or pivot
  turns_mismatch,        ///< `turns` is neither empty nor one per segment
  undefined_turn_axis,   ///< extra turns on a segment that does not rotate (no axis)
  not_converged,         ///< the smooth path's rates did not converge (within its work bound)
  too_many_turns         ///< a smooth path's extra turns need more than max_turn_knots knots
};

/// A short English name of the status ("not_converged").
inline const char* to_string(path_status s) {
  switch (s) {
    case path_status::ok: return "ok";
    case path_status::too_few_keys: return "too_few_keys";
    case path_status::size_mismatch: return "size_mismatch";
    case path_status::times_not_increasing: return "times_not_increasing";
    case path_status::non_finite: return "non_finite";
    case path_status::turns_mismatch: return "turns_mismatch";
    case path_status::undefined_turn_axis: return "undefined_turn_axis";
    case path_status::not_converged: return "not_converged";
    case path_status::too_many_turns: return "too_many_turns";
  }
  return "unknown";
}

/// How make_path builds a path.
template <class T> struct path_options {
  path_kind kind = path_kind::linear;
  /// The motion on each segment of a linear path (a smooth path is always
  /// decoupled about `pivot`).
  motion segment_motion = motion::decoupled;
  /// The body point (in the coordinates the keys map from) that moves on a
  /// straight line (linear, decoupled) or on the C2 spline (smooth).
  vec3<T> pivot = vec3<T>(T(0));
  /// The end condition of a smooth path.
  end_condition ends = end_condition::chord;
  /// The time warp of every segment: segments start and end at their keys.
  easing<T> ease = easing<T>::linear();
  /// Extra full turns per segment (empty: none). Segment i turns by
  /// theta + 2 pi turns[i] about its own axis, theta in [0, pi] the shortest
  /// angle: 1 adds a full turn, -1 goes the long way round (2 pi - theta the
  /// other way).
  std::vector<int> turns;
  /// Newton iterations allowed for a smooth path's key rates. Random keys
  /// take about 5; the fuzzer found natural ends with keys half a turn
  /// apart at times 1000 to 1 that take 158 (an iteration costs a few
  /// microseconds per key).
  int max_iterations = 1000;
  /// A smooth path's bounded work. A segment that turns by more than pi
  /// gets auxiliary knots (one per half turn), so its knots grow with its
  /// extra turns: beyond max_turn_knots of them in all the path is refused
  /// (too_many_turns; the keys themselves are not counted). Each Newton iteration costs a few block operations
  /// per knot: iterations stop at max_work / knots (at least 8, at most
  /// max_iterations), so that no path costs more than about max_work knot
  /// iterations (measured: 100,000 take 25 ms in a release build, 1 s in
  /// an unoptimised ASan build).
  std::size_t max_turn_knots = 4096;
  std::size_t max_work = 100000;
};

template <class T> class pose_path;

/// Builds the path through `keys` at strictly increasing `times`.
/// Returns: a path whose status says why it could not be built (fewer than
/// 2 keys, sizes, times, non-finite values, turns, non-convergence); evaluate
/// only a path whose status is ok.
/// Precondition: unit key rotations.
/// Numerics: computed in double for float; a smooth segment that turns by
/// more than pi (extra turns) gets auxiliary knots along its own geodesic,
/// so that no spline segment turns by more than pi (the caller never sees
/// them); Newton's method solves the key rates to 1e-13 relative.
/// Known limit (found by fuzzing): when segments turn by large angles at
/// very different rates (2.3 rad in 0.14 s next to 1.2 rad in 10 s), the
/// key rates may not converge; the status is then not_converged (scipy's
/// RotationSpline stops after 10 steps and returns whatever it has).
/// Work: bounded by options.max_knots and options.max_work (a smooth path
/// with thousands of extra turns is refused, not built for seconds).
template <class T>
pose_path<T> make_path(const std::vector<rigid<T>>& keys, const std::vector<T>& times,
                       const path_options<T>& options = {});

/// A path of poses through keys. Build it with make_path; evaluate it at any
/// t: t is clamped to [first key time, last key time], so before the first
/// key the path holds the first pose and after the last the last (with zero
/// velocity there).
template <class T> class pose_path {
 public:
  using W = detail::wide<T>;

  path_status status() const { return status_; }
  explicit operator bool() const { return status_ == path_status::ok; }
  /// Newton iterations a smooth path took (0 for a linear one).
  int iterations() const { return iterations_; }
  /// Knots of a smooth path's rotation spline (the keys and the auxiliary
  /// knots of segments that turn by more than pi; 0 for a linear path).
  std::size_t knots() const { return rotation_.knots.size(); }
  const std::vector<rigid<T>>& keys() const { return keys_; }

  /// The pose at time t. Exactly key i at its time; for a linear path, on
  /// segment i, interpolate(key i, key i+1, ease(u)) with u the fraction of
  /// the segment's time.
  rigid<T> at(detail::scalar_of<T> t) const;
  /// The world position of the pivot at t.
  vec3<T> pivot_at(detail::scalar_of<T> t) const { return at(t).apply(options_.pivot); }
  /// The angular velocity at t, in the world frame, in radians per unit of
  /// time (a point x of the body moves at angular_velocity x (x - pivot) +
  /// pivot_velocity). At a key of a linear path, the rate of the segment
  /// that starts there (of the last segment at the last key).
  vec3<T> angular_velocity(detail::scalar_of<T> t) const { return derivative(t, 1, false); }
  /// The angular acceleration at t, in the world frame.
  vec3<T> angular_acceleration(detail::scalar_of<T> t) const { return derivative(t, 2, false); }
  /// The velocity of the pivot at t.
  vec3<T> pivot_velocity(detail::scalar_of<T> t) const { return derivative(t, 1, true); }
  /// The acceleration of the pivot at t.
  vec3<T> pivot_acceleration(detail::scalar_of<T> t) const { return derivative(t, 2, true); }

 private:
  template <class U>
  friend pose_path<U> make_path(const std::vector<rigid<U>>&, const std::vector<U>&, const path_options<U>&);

  /// Where t falls: segment i, fraction u of its time, eased fraction e and
  /// (with `rates`) the warp's derivatives in the path's time: each is a
  /// solve of the ease's cubic, which at() does not need.
  struct place {
    std::size_t i;
    W u, e, de, dde;
    bool inside;  // strictly between the first and the last key time
  };
  place locate(W t, bool rates) const;
  rigid<T> linear_at(const place& p) const;
  // make_path's steps over keys_ and times_ (checked).
  path_status fit_segments();
  path_status build_smooth();
  vec3<T> derivative(W t, int order, bool of_pivot) const;

  path_status status_ = path_status::ok;
  int iterations_ = 0;
  std::vector<rigid<T>> keys_;
  std::vector<W> times_;
  path_options<T> options_;
  std::vector<vec3<W>> rotvec_;     // per segment: body rotation vector, turns included
  std::vector<twist<W>> screw_;     // per segment (screw motion): the twist, turns included
  detail::rotation_spline<W> rotation_;  // smooth only
  std::vector<std::size_t> first_knot_;  // smooth: the rotation knot of each key
  detail::point_spline<W> pivot_;        // smooth only
  /// The rotation spline's segment of spline time ts on path segment i.
  std::size_t knot_segment(std::size_t i, W ts) const {
    std::size_t j = first_knot_[i];
    while (j + 1 < first_knot_[i + 1] && rotation_.knots[j + 1] <= ts) ++j;
    return j;
  }
};

namespace detail {

template <class W, class T> quat<W> widen(const quat<T>& q) { return {W(q.x), W(q.y), W(q.z), W(q.w)}; }
template <class T, class W> quat<T> narrow(const quat<W>& q) { return {T(q.x), T(q.y), T(q.z), T(q.w)}; }

/// The twist of x whose rotation vector is `omega` (any length below 2 pi
/// times a whole number away from a multiple of 2 pi): V(omega)^-1 times
/// x's translation.
template <class W> twist<W> twist_with(const vec3<W>& omega, const vec3<W>& translation) {
  const W th = detail::norm(omega);
  const vec3<W> wp = detail::cross(omega, translation);
  return {omega, translation - wp / W(2) + detail::cross(omega, wp) * detail::se3_c(th)};
}

}  // namespace detail

namespace detail {

/// make_path's checks of its arguments: ok, or the first problem.
template <class T>
path_status check_keys(const std::vector<rigid<T>>& keys, const std::vector<T>& times, const path_options<T>& options) {
  if (keys.size() < 2) return path_status::too_few_keys;
  if (times.size() != keys.size()) return path_status::size_mismatch;
  if (!options.turns.empty() && options.turns.size() != keys.size() - 1) return path_status::turns_mismatch;
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const auto& q = keys[i].rotation;
    if (!std::isfinite(times[i]) || !finite(keys[i].translation) ||
        !(std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(q.w)))
      return path_status::non_finite;
    POSETWEEN_ASSERT(is_unit(q), "make_path: non-unit key rotation");
    if (i > 0 && !(times[i] > times[i - 1])) return path_status::times_not_increasing;
  }
  return finite(options.pivot) ? path_status::ok : path_status::non_finite;
}

}  // namespace detail

/// Each segment's body rotation vector (its turns included) and, for a
/// linear screw path, its twist.
template <class T> path_status pose_path<T>::fit_segments() {
  for (std::size_t i = 0; i + 1 < keys_.size(); ++i) {
    const quat<W> qa = detail::widen<W>(keys_[i].rotation), qb = detail::widen<W>(keys_[i + 1].rotation);
    vec3<W> r = posetween::log(qa.conjugate() * qb);
    const int k = options_.turns.empty() ? 0 : options_.turns[i];
    if (k != 0) {
      const W th = detail::norm(r);
      if (!(th > W(0))) return path_status::undefined_turn_axis;
      r *= (th + W(2) * detail::pi<W>() * W(k)) / th;
    }
    rotvec_.push_back(r);
    if (options_.segment_motion == motion::screw && options_.kind == path_kind::linear) {
      const rigid<W> a{qa, detail::cast<W>(keys_[i].translation)}, b{qb, detail::cast<W>(keys_[i + 1].translation)};
      screw_.push_back(detail::twist_with(r, (a.inverse() * b).translation));
    }
  }
  return path_status::ok;
}

/// Smooth: the rotation spline over the keys plus auxiliary knots that cut
/// segments of more than a half turn, and the pivot's spline over the keys.
/// Their number first: bounded before anything is allocated.
template <class T> path_status pose_path<T>::build_smooth() {
  const std::size_t segments = keys_.size() - 1;
  std::size_t knot_count = 1, turn_knots = 0;
  for (std::size_t i = 0; i < segments; ++i) {
    const W angle = detail::norm(rotvec_[i]);
    const W parts = angle > detail::pi<W>() ? std::ceil(angle / detail::pi<W>()) : W(1);
    if (!(parts <= W(options_.max_turn_knots) + W(1))) return path_status::too_many_turns;
    knot_count += std::size_t(parts);
    turn_knots += std::size_t(parts) - 1;
    if (turn_knots > options_.max_turn_knots) return path_status::too_many_turns;
  }
  std::vector<W> knots{times_[0]};
  first_knot_.push_back(0);
  std::vector<quat<W>> q{detail::widen<W>(keys_[0].rotation)};
  std::vector<vec3<W>> pieces, pivots;
  for (const rigid<T>& key : keys_) pivots.push_back(detail::cast<W>(key.apply(options_.pivot)));
  for (std::size_t i = 0; i < segments; ++i) {
    const vec3<W>& r = rotvec_[i];
    const W angle = detail::norm(r);
    const std::size_t parts = angle > detail::pi<W>() ? std::size_t(std::ceil(angle / detail::pi<W>())) : 1;
    const quat<W> qa = detail::widen<W>(keys_[i].rotation);
    const W t0 = times_[i], dt = times_[i + 1] - t0;
    for (std::size_t j = 1; j <= parts; ++j) {
      pieces.push_back(r / W(parts));
      knots.push_back(j == parts ? times_[i + 1] : t0 + dt * W(j) / W(parts));
      q.push_back(j == parts ? detail::widen<W>(keys_[i + 1].rotation) : qa * posetween::exp(r * (W(j) / W(parts))));
    }
    first_knot_.push_back(knots.size() - 1);
  }
  const std::size_t by_work = std::max<std::size_t>(8, options_.max_work / knot_count);
  const int iterations = int(std::min<std::size_t>(std::size_t(std::max(0, options_.max_iterations)), by_work));
  rotation_.build(std::move(knots), std::move(q), pieces, options_.ends, iterations, W(512) * detail::eps<W>());
  iterations_ = rotation_.iterations;
  if (!rotation_.converged) return path_status::not_converged;
  pivot_.build(times_, std::move(pivots), options_.ends);
  return path_status::ok;
}

template <class T>
pose_path<T> make_path(const std::vector<rigid<T>>& keys, const std::vector<T>& times,
                       const path_options<T>& options) {
  pose_path<T> path;
  path.options_ = options;
  path.status_ = detail::check_keys(keys, times, options);
  if (path.status_ != path_status::ok) return path;
  path.keys_ = keys;
  path.times_.assign(times.begin(), times.end());
  path.status_ = path.fit_segments();
  if (path.status_ == path_status::ok && options.kind != path_kind::linear) path.status_ = path.build_smooth();
  return path;
}

template <class T> typename pose_path<T>::place pose_path<T>::locate(W t, bool rates) const {
  place p{};
  const std::size_t last = times_.size() - 1;
  if (!(t > times_[0])) {
    p = {0, W(0), W(0), W(0), W(0), false};
  } else if (!(t < times_[last])) {
    p = {last - 1, W(1), W(1), W(0), W(0), false};
  } else {
    p.i = detail::segment_of(times_, t);
    p.u = (t - times_[p.i]) / (times_[p.i + 1] - times_[p.i]);
    p.inside = true;
  }
  const auto& e = options_.ease;
  p.e = e.is_linear() ? p.u : W(e(T(p.u)));
  if (!rates) {
    p.de = p.dde = W(0);
  } else if (p.inside) {
    p.de = W(e.derivative(T(p.u)));
    p.dde = W(e.second_derivative(T(p.u)));
  } else if (t == times_[0] || t == times_[last]) {
    // At the first and the last key: the one-sided rate of the path.
    p.de = W(e.derivative(T(p.u)));
    p.dde = W(e.second_derivative(T(p.u)));
  }
  return p;
}

template <class T> rigid<T> pose_path<T>::linear_at(const place& p) const {
  const rigid<T>& a = keys_[p.i];
  const rigid<T>& b = keys_[p.i + 1];
  const int k = options_.turns.empty() ? 0 : options_.turns[p.i];
  if (k == 0) return interpolate(a, b, T(p.e), options_.segment_motion, options_.pivot);
  if (p.e == W(0)) return a;
  if (p.e == W(1)) return b;
  const quat<W> qa = detail::widen<W>(a.rotation);
  if (options_.segment_motion == motion::screw) {
    const twist<W>& xi = screw_[p.i];
    const rigid<W> step = posetween::exp(twist<W>{xi.omega * p.e, xi.v * p.e});
    const rigid<W> x = rigid<W>{qa, detail::cast<W>(a.translation)} * step;
    return {detail::narrow<T>(x.rotation), detail::cast<T>(x.translation)};
  }
  const quat<W> r = qa * posetween::exp(rotvec_[p.i] * p.e);
  const vec3<W> ca = detail::cast<W>(a.apply(options_.pivot)), cb = detail::cast<W>(b.apply(options_.pivot));
  const vec3<W> c = ca + (cb - ca) * p.e;
  return {detail::narrow<T>(r), detail::cast<T>(c - r.rotate(detail::cast<W>(options_.pivot)))};
}

template <class T> rigid<T> pose_path<T>::at(detail::scalar_of<T> t) const {
  POSETWEEN_ASSERT(status_ == path_status::ok, "pose_path::at: the path was not built");
  const place p = locate(W(t), false);
  if (options_.kind == path_kind::linear) return linear_at(p);
  if (p.e == W(0)) return keys_[p.i];
  if (p.e == W(1)) return keys_[p.i + 1];
  const W ts = options_.ease.is_linear() ? W(t) : times_[p.i] + (times_[p.i + 1] - times_[p.i]) * p.e;
  const quat<W> r = rotation_.at(knot_segment(p.i, ts), ts, false).rotation;
  vec3<W> c;
  pivot_.at(p.i, ts, c, nullptr, nullptr);
  return {detail::narrow<T>(r), detail::cast<T>(c - r.rotate(detail::cast<W>(options_.pivot)))};
}

template <class T> vec3<T> pose_path<T>::derivative(W t, int order, bool of_pivot) const {
  POSETWEEN_ASSERT(status_ == path_status::ok, "pose_path: the path was not built");
  const place p = locate(t, true);
  if (p.de == W(0) && p.dde == W(0)) return vec3<T>(T(0));  // outside the keys' times: at rest
  const W h = times_[p.i + 1] - times_[p.i];
  const W d1 = p.de / h, d2 = p.dde / (h * h);  // de/dt and d2e/dt2 (e in segment fractions)
  vec3<W> rate, accel;  // d/de and d2/de2 of the quantity
  if (options_.kind == path_kind::smooth) {
    // The spline runs in time: d/de = h d/ds.
    const W ts = times_[p.i] + h * p.e;
    if (of_pivot) {
      vec3<W> pos;
      pivot_.at(p.i, ts, pos, &rate, &accel);
    } else {
      const auto s = rotation_.at(knot_segment(p.i, ts), ts, true);
      rate = s.rate;
      accel = s.acceleration;
    }
    rate *= h;
    accel *= h * h;
  } else {
    const rigid<T>& a = keys_[p.i];
    const quat<W> qa = detail::widen<W>(a.rotation);
    const vec3<W> w = qa.rotate(rotvec_[p.i]);  // world angular velocity per unit e
    if (!of_pivot) {
      rate = w;
      accel = vec3<W>(W(0));
    } else if (options_.segment_motion == motion::screw) {
      const twist<W>& xi = screw_[p.i];
      const vec3<W> y = posetween::exp(twist<W>{xi.omega * p.e, xi.v * p.e}).apply(detail::cast<W>(options_.pivot));
      const vec3<W> v = detail::cross(xi.omega, y) + xi.v;
      rate = qa.rotate(v);
      accel = qa.rotate(detail::cross(xi.omega, v));
    } else {
      rate = detail::cast<W>(keys_[p.i + 1].apply(options_.pivot) - a.apply(options_.pivot));
      accel = vec3<W>(W(0));
    }
  }
  if (order == 1) return detail::cast<T>(rate * d1);
  return detail::cast<T>(accel * (d1 * d1) + rate * d2);
}

}  // namespace posetween
