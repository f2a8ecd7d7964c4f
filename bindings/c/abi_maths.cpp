// The C ABI's maths: pt_fit, pt_fit_batch, pt_slerp, pt_interpolate_at, pt_path_*.

#include "internal.hpp"

#include <cmath>
#include <cstring>
#include <thread>

#include <posetween/fit.hpp>
#include <posetween/interpolate.hpp>
#include <posetween/path.hpp>
#include <posetween/scene/motion.hpp>
#include <posetween/scene/options.hpp>
#include <posetween/slerp.hpp>

struct pt_path {
  posetween::pose_path<double> p;
};

namespace {

using namespace pt_abi;
using posetween::fit_status;

/// The first point of a set that is not finite, or -1.
template <class T> std::int64_t first_non_finite(const T* p, std::size_t n, std::size_t stride) {
  for (std::size_t i = 0; i < n; ++i)
    if (!(std::isfinite(p[i * stride]) && std::isfinite(p[i * stride + 1]) && std::isfinite(p[i * stride + 2])))
      return std::int64_t(i);
  return -1;
}

template <class T> void fill(const posetween::fit_result<T>& r, pt_fit_result& out) {
  std::memset(&out, 0, sizeof out);
  out.rank = r.rank;
  if (r.status == fit_status::too_few_points) {
    out.status = PT_TOO_FEW_POINTS;
    return;
  }
  if (r.status == fit_status::non_finite) {
    out.status = PT_NON_FINITE;
    return;
  }
  const posetween::rigidd x{{double(r.transform.rotation.x), double(r.transform.rotation.y),
                             double(r.transform.rotation.z), double(r.transform.rotation.w)},
                            vec3d(r.transform.translation)};
  write_matrix(x, double(r.scale), out.matrix);
  const double sign = x.rotation.w < 0 ? -1.0 : 1.0;
  out.quaternion[0] = sign * x.rotation.x, out.quaternion[1] = sign * x.rotation.y;
  out.quaternion[2] = sign * x.rotation.z, out.quaternion[3] = sign * x.rotation.w;
  for (int i = 0; i < 3; ++i) out.translation[i] = x.translation[i];
  out.scale = double(r.scale), out.rms = double(r.rms), out.max_error = double(r.max_error);
  out.uniqueness = double(r.uniqueness);
  out.status = r.status == fit_status::degenerate ? PT_DEGENERATE : PT_OK;
}

template <class T>
posetween::fit_result<T> fit_one(const T* a, const T* b, std::size_t n, std::size_t sa, std::size_t sb,
                                 const double* weights, std::vector<T>& w, bool scale) {
  posetween::fit_options<T> o;
  o.with_scale = scale;
  if (weights) {
    if constexpr (std::is_same_v<T, double>) {
      o.weights = weights;
    } else {
      w.assign(weights, weights + n);
      o.weights = w.data();
    }
    o.weight_count = n;
  }
  return posetween::fit_rigid(posetween::point_view<T>{a, n, sa}, posetween::point_view<T>{b, n, sb}, o);
}

void check_weights(const double* w, std::size_t n) {
  if (!w) return;
  for (std::size_t i = 0; i < n; ++i)
    if (!(w[i] >= 0) || !std::isfinite(w[i]))
      bad("weights", std::isfinite(w[i]) ? "must not be negative" : "holds a NaN or an infinity");
}

template <class T>
int fit_typed(const T* a, const T* b, std::size_t n, std::size_t sa, std::size_t sb, const double* weights, bool scale,
              pt_fit_result* out) {
  if (n == 0) return fail(PT_TOO_FEW_POINTS, "source: a fit needs at least 1 point");
  check_weights(weights, n);
  std::vector<T> w;
  const posetween::fit_result<T> r = fit_one(a, b, n, sa, sb, weights, w, scale);
  if (r.status == fit_status::non_finite) {
    const std::int64_t ia = first_non_finite(a, n, sa), ib = first_non_finite(b, n, sb);
    if (ia >= 0) return fail(PT_NON_FINITE, "source: point " + std::to_string(ia) + " holds a NaN or an infinity");
    if (ib >= 0) return fail(PT_NON_FINITE, "target: point " + std::to_string(ib) + " holds a NaN or an infinity");
    return fail(PT_NON_FINITE, "source: the fit overflows (coordinates near the largest double)");
  }
  if (r.status == fit_status::too_few_points)  // every weight 0
    return fail(PT_TOO_FEW_POINTS, "weights: all are 0: a fit needs at least one point of positive weight");
  if (r.status != fit_status::ok && r.status != fit_status::degenerate)
    return fail(PT_INTERNAL, std::string("source: cannot fit: ") + posetween::to_string(r.status));
  fill(r, *out);
  if (r.status == fit_status::degenerate)
    return fail(PT_DEGENERATE, r.rank == 0 ? "all points coincide: the rotation is undetermined"
                                           : "the points are collinear: their roll is undetermined (the smallest "
                                             "rotation that fits was written)");
  return PT_OK;
}

template <class T>
void fit_batch_typed(const T* a, const T* b, std::size_t batch, std::size_t n, const double* weights, bool scale,
                     pt_fit_result* out) {
  // Sets are independent: big batches on two threads or more.
  const auto run = [&](std::size_t from, std::size_t to) {
    std::vector<T> w;
    for (std::size_t s = from; s < to; ++s)
      fill(fit_one(a + 3 * n * s, b + 3 * n * s, n, 3, 3, weights ? weights + n * s : nullptr, w, scale), out[s]);
  };
  const std::size_t work = batch * n;
  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t threads = work < 65536 ? 1 : std::min<std::size_t>(cores, 8);
  std::vector<std::thread> pool;
  for (std::size_t k = 1; k < threads; ++k) pool.emplace_back(run, batch * k / threads, batch * (k + 1) / threads);
  run(0, batch / threads);
  for (std::thread& t : pool) t.join();
}

posetween::quatd unit_quat(const double* q, const char* name) {
  need(q, name);
  for (int i = 0; i < 4; ++i)
    if (!std::isfinite(q[i])) bad(name, "holds a NaN or an infinity");
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (!(n > 0)) bad(name, "a zero quaternion is no rotation");
  return {q[0] / n, q[1] / n, q[2] / n, q[3] / n};
}

void check_times(const double* t, std::size_t n) {
  if (n) need(t, "t");
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(t[i])) throw status_error(PT_NON_FINITE, "t: holds a NaN or an infinity");
}

vec3d pivot_of(const double* p) {
  if (!p) return vec3d(0);
  const vec3d c(p[0], p[1], p[2]);
  if (!(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z)))
    throw status_error(PT_NON_FINITE, "pivot: holds a NaN or an infinity");
  return c;
}

posetween::path_options<double> path_options_of(const char* interp, const char* ease, const std::int64_t* turns,
                                                std::size_t turn_count, const double* pivot, const char* ends,
                                                const char* motion) {
  namespace ps = posetween::scene;
  posetween::path_options<double> o;
  o.kind = ps::parse_interp(text_or(interp, "linear"));
  o.segment_motion = ps::parse_motion(text_or(motion, "decoupled"));
  o.ends = ps::parse_end_condition(text_or(ends, "chord"));
  o.ease = ps::parse_ease(text_or(ease, "linear")).curve;
  o.pivot = pivot_of(pivot);
  if (o.kind == posetween::path_kind::smooth && o.segment_motion == posetween::motion::screw)
    throw ps::usage_error("motion: screw applies to interp linear; a smooth path turns about its pivot (decoupled)");
  if (turn_count) need(turns, "turns");
  for (std::size_t i = 0; i < turn_count; ++i) o.turns.push_back(int(turns[i]));
  return o;
}

}  // namespace

extern "C" {

int pt_fit(const void* source, const void* target, size_t count, size_t source_stride, size_t target_stride,
           int32_t dtype, const double* weights, int32_t with_scale, pt_fit_result* out) {
  return guarded([&] {
    need(source, "source"), need(target, "target"), need(out, "out");
    const std::size_t sa = source_stride ? source_stride : 3, sb = target_stride ? target_stride : 3;
    if (sa < 3 || sb < 3) bad("stride", "a stride must be 0 or at least 3");
    if (dtype == PT_FLOAT32)
        return fit_typed(static_cast<const float*>(source), static_cast<const float*>(target), count, sa, sb, weights,
                       with_scale != 0, out);
    if (dtype != PT_FLOAT64) bad("dtype", "must be PT_FLOAT64 (0) or PT_FLOAT32 (1)");
    return fit_typed(static_cast<const double*>(source), static_cast<const double*>(target), count, sa, sb, weights,
                     with_scale != 0, out);
  });
}

int pt_fit_batch(const void* source, const void* target, size_t batch, size_t count, int32_t dtype,
                 const double* weights, int32_t with_scale, pt_fit_result* out) {
  return guarded([&] {
    if (batch == 0) return int(PT_OK);
    need(source, "source"), need(target, "target"), need(out, "out");
    if (count == 0) return fail(PT_TOO_FEW_POINTS, "source: a fit needs at least 1 point");
    check_weights(weights, batch * count);
    if (dtype == PT_FLOAT32)
      fit_batch_typed(static_cast<const float*>(source), static_cast<const float*>(target), batch, count, weights,
                      with_scale != 0, out);
    else if (dtype == PT_FLOAT64)
      fit_batch_typed(static_cast<const double*>(source), static_cast<const double*>(target), batch, count, weights,
                      with_scale != 0, out);
    else
      bad("dtype", "must be PT_FLOAT64 (0) or PT_FLOAT32 (1)");
    return int(PT_OK);
  });
}

int pt_slerp(const double q0[4], const double q1[4], const double* t, size_t n, double* out) {
  return guarded([&] {
    const posetween::quatd a = unit_quat(q0, "q0"), b = unit_quat(q1, "q1");
    check_times(t, n);
    if (n) need(out, "out");
    for (std::size_t i = 0; i < n; ++i) {
      const posetween::quatd q = posetween::slerp(a, b, t[i]);
      out[4 * i] = q.x, out[4 * i + 1] = q.y, out[4 * i + 2] = q.z, out[4 * i + 3] = q.w;
    }
  });
}

int pt_interpolate_at(const double a[16], const double b[16], const double* t, size_t n, const char* motion,
                      const double pivot[3], double* out) {
  return guarded([&] {
    const posetween::rigidd x0 = rigid_of(a, "a"), x1 = rigid_of(b, "b");
    const posetween::motion m = posetween::scene::parse_motion(text_or(motion, "decoupled"));
    const vec3d c = pivot_of(pivot);
    check_times(t, n);
    if (n) need(out, "out");
    for (std::size_t i = 0; i < n; ++i) write_matrix(posetween::interpolate(x0, x1, t[i], m, c), 1.0, out + 16 * i);
  });
}

int pt_path_new(const double* keys, size_t k, const double* times, const char* interp, const char* ease,
                const int64_t* turns, size_t turn_count, const double pivot[3], const char* end_condition,
                const char* motion, pt_path** out) {
  return guarded([&] {
    need(out, "out");
    *out = nullptr;
    if (k) need(keys, "keys"), need(times, "times");
    std::vector<posetween::rigidd> poses;
    for (std::size_t i = 0; i < k; ++i) poses.push_back(rigid_of(keys + 16 * i, "keys[" + std::to_string(i) + "]"));
    for (std::size_t i = 0; i < k; ++i)
      if (!std::isfinite(times[i])) throw status_error(PT_NON_FINITE, "times: holds a NaN or an infinity");
    const std::vector<double> knots(times, times + k);
    const auto o = path_options_of(interp, ease, turns, turn_count, pivot, end_condition, motion);
    auto p = std::make_unique<pt_path>(pt_path{posetween::make_path(poses, knots, o)});
    if (!p->p) bad("keys", std::string("cannot build the path: ") + posetween::to_string(p->p.status()));
    *out = p.release();
  });
}

int pt_path_eval(const pt_path* path, int32_t quantity, const double* t, size_t n, double* out) {
  return guarded([&] {
    need(path, "path");
    check_times(t, n);
    if (n) need(out, "out");
    if (quantity < PT_PATH_POSE || quantity > PT_PATH_PIVOT_VELOCITY)
      bad("quantity", "must be PT_PATH_POSE, PT_PATH_ANGULAR_VELOCITY or PT_PATH_PIVOT_VELOCITY");
    for (std::size_t i = 0; i < n; ++i) {
      if (quantity == PT_PATH_POSE) {
        write_matrix(path->p.at(t[i]), 1.0, out + 16 * i);
        continue;
      }
      const vec3d v = quantity == PT_PATH_ANGULAR_VELOCITY ? path->p.angular_velocity(t[i]) : path->p.pivot_velocity(t[i]);
      out[3 * i] = v.x, out[3 * i + 1] = v.y, out[3 * i + 2] = v.z;
    }
  });
}

void pt_path_free(pt_path* path) { delete path; }

}  // extern "C"
