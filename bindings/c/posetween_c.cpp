// posetween's C ABI (include/posetween_c.h): what its parts share (the
// calling thread's message, statuses, matrices), the functions of ABI 1
// (pt_fit_rigid_d/_f, pt_interpolate, pt_tween_vertices_d/_f) and the
// statuses. The rest: abi_maths.cpp, abi_scene.cpp, abi_plan.cpp. Every entry
// point catches everything: no C++ exception crosses the boundary.

#include "internal.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

#include <posetween/fit.hpp>
#include <posetween/interpolate.hpp>
#include <posetween/scene/errors.hpp>
#include <posetween/scene/plan.hpp>
#include <posetween/version.hpp>

namespace pt_abi {

namespace {
thread_local std::string last_error;
}

int fail(int status, std::string why) {
  last_error = why.empty() ? pt_status_string(status) : std::move(why);
  return status;
}

int status_of_current_exception() noexcept {
  namespace ps = posetween::scene;
  try {
    throw;
  } catch (const status_error& e) {
    return fail(e.status, e.what());
  } catch (const ps::usage_error& e) {
    return fail(PT_USAGE, e.what());
  } catch (const ps::interrupted_error& e) {
    return fail(PT_INTERRUPTED, e.what());
  } catch (const ps::output_error& e) {
    return fail(PT_OUTPUT, e.what());
  } catch (const ps::io_error& e) {
    return fail(PT_INPUT, e.what());
  } catch (const ps::run_error& e) {
    return fail(PT_NOT_RIGID, e.what());
  } catch (const std::bad_alloc&) {
    return fail(PT_INTERNAL, "out of memory");
  } catch (const std::exception& e) {
    return fail(PT_INTERNAL, e.what());
  } catch (...) {
    return fail(PT_INTERNAL, "unknown failure");
  }
}

void write_matrix(const posetween::rigidd& x, double scale, double* m) {
  const posetween::mat3<double> r = x.rotation.matrix();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m[4 * i + j] = scale * r[j][i];
    m[4 * i + 3] = x.translation[i];
  }
  m[12] = m[13] = m[14] = 0;
  m[15] = 1;
}

namespace {
/// Why a row-major matrix is not rigid (to 1e-6), or empty.
std::string not_rigid_because(const double* m, posetween::mat3<double>& r) {
  for (int i = 0; i < 16; ++i)
    if (!std::isfinite(m[i])) return "holds a NaN or an infinity";
  if (m[12] != 0 || m[13] != 0 || m[14] != 0 || m[15] != 1) return "not a rigid transform: the bottom row must be 0 0 0 1";
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[j][i] = m[4 * i + j];  // GLM: r[column][row]
  const posetween::mat3<double> rtr = glm::transpose(r) * r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (std::abs(rtr[i][j] - (i == j ? 1.0 : 0.0)) > 1e-6)
        return "not a rigid transform: its upper 3x3 is not a rotation (orthonormal, determinant 1, to 1e-6)";
  if (glm::determinant(r) < 0) return "not a rigid transform: its upper 3x3 is not a rotation (orthonormal, determinant 1, to 1e-6)";
  return {};
}
}  // namespace

posetween::rigidd rigid_of(const double* m, const std::string& name) {
  need(m, name.c_str());
  posetween::mat3<double> r;
  const std::string why = not_rigid_because(m, r);
  if (!why.empty()) throw status_error(PT_NOT_A_RIGID_MATRIX, name + ": " + why);
  return {posetween::quatd::from_matrix(r), vec3d(m[3], m[7], m[11])};
}

std::string json_strings(const std::vector<std::string>& v) {
  return nlohmann::json(v).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::vector<std::string> texts(const char* const* args, std::size_t n, const char* name) {
  if (n) need(args, name);
  std::vector<std::string> out;
  for (std::size_t i = 0; i < n; ++i) {
    if (!args[i]) throw status_error(PT_NULL_POINTER, std::string(name) + "[" + std::to_string(i) + "] is null");
    out.emplace_back(args[i]);
  }
  return out;
}

std::vector<vec3d> finite_points(const double* xyz, std::size_t n, const std::string& name) {
  if (n) need(xyz, name.c_str());
  std::vector<vec3d> v(n);
  for (std::size_t i = 0; i < n; ++i) {
    v[i] = vec3d(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
    if (!(std::isfinite(v[i].x) && std::isfinite(v[i].y) && std::isfinite(v[i].z)))
      throw status_error(PT_NON_FINITE, name + ": point " + std::to_string(i) + " holds a NaN or an infinity");
  }
  return v;
}

std::function<bool()> cancelled_by(const pt_cancel* cancel) {
  if (!cancel) return {};
  return [cancel] { return cancel->raised.load(std::memory_order_relaxed); };
}

}  // namespace pt_abi

namespace {

using namespace pt_abi;

/// A row-major rigid matrix; false if it is not one (to 1e-6).
bool read_matrix(const double* m, posetween::rigidd& out) {
  posetween::mat3<double> r;
  if (!not_rigid_because(m, r).empty()) return false;
  out = {posetween::quatd::from_matrix(r), vec3d(m[3], m[7], m[11])};
  return true;
}

template <class T>
int fit(const T* from, const T* to, std::size_t count, double* out_matrix, double* out_rms, double* out_max) {
  if (!from || !to || !out_matrix) return fail(PT_NULL_POINTER);
  if (count == 0) return fail(PT_TOO_FEW_POINTS);
  const posetween::fit_result<T> r =
      posetween::fit_rigid(posetween::point_view<T>{from, count, 3}, posetween::point_view<T>{to, count, 3});
  using posetween::fit_status;
  if (r.status == fit_status::non_finite) return fail(PT_NON_FINITE);
  if (r.status != fit_status::ok && r.status != fit_status::degenerate) return fail(PT_INTERNAL, posetween::to_string(r.status));
  const posetween::rigidd x{{double(r.transform.rotation.x), double(r.transform.rotation.y),
                             double(r.transform.rotation.z), double(r.transform.rotation.w)},
                            vec3d(r.transform.translation)};
  write_matrix(x, 1.0, out_matrix);
  if (out_rms) *out_rms = double(r.rms);
  if (out_max) *out_max = double(r.max_error);
  if (r.status == fit_status::degenerate)
    return fail(PT_DEGENERATE, r.rank == 0 ? "all points coincide: the rotation is undetermined (none written)"
                                           : "the points are collinear: their roll is undetermined (the smallest "
                                             "rotation that fits was written)");
  return PT_OK;
}

template <class T>
int tween(const T* start, const T* end, std::size_t count, double t, double tolerance, T* out) {
  if (!start || !end || !out) return fail(PT_NULL_POINTER);
  if (count == 0) return fail(PT_TOO_FEW_POINTS);
  if (!(t >= 0 && t <= 1)) return fail(PT_T_OUT_OF_RANGE, "t = " + std::to_string(t) + " is outside [0, 1]");
  if (!(tolerance >= 0)) return fail(PT_BAD_TOLERANCE);
  std::vector<vec3d> a(count), b(count);
  for (std::size_t i = 0; i < count; ++i) {
    a[i] = vec3d(double(start[3 * i]), double(start[3 * i + 1]), double(start[3 * i + 2]));
    b[i] = vec3d(double(end[3 * i]), double(end[3 * i + 1]), double(end[3 * i + 2]));
    if (!(std::isfinite(a[i].x) && std::isfinite(a[i].y) && std::isfinite(a[i].z) && std::isfinite(b[i].x) &&
          std::isfinite(b[i].y) && std::isfinite(b[i].z)))
      return fail(PT_NON_FINITE, std::string(std::isfinite(a[i].x + a[i].y + a[i].z) ? "END" : "START") + " vertex " +
                                     std::to_string(i) + " is not finite");
  }
  posetween::scene::mesh m;
  m.positions = a;
  posetween::scene::motion_settings how;
  how.frames = 2;
  how.tolerance = tolerance;
  const posetween::scene::plan plan(std::move(m), {}, {std::move(a), std::move(b)}, how, {"START", "END"});
  std::vector<double> xyz(3 * count);
  plan.positions(t, xyz.data());
  for (std::size_t i = 0; i < 3 * count; ++i) out[i] = T(xyz[i]);
  return PT_OK;
}

}  // namespace

extern "C" {

int pt_fit_rigid_d(const double* from_xyz, const double* to_xyz, size_t count, double out_matrix[16], double* out_rms,
                   double* out_max_error) {
  return guarded([&] { return fit(from_xyz, to_xyz, count, out_matrix, out_rms, out_max_error); });
}

int pt_fit_rigid_f(const float* from_xyz, const float* to_xyz, size_t count, double out_matrix[16], double* out_rms,
                   double* out_max_error) {
  return guarded([&] { return fit(from_xyz, to_xyz, count, out_matrix, out_rms, out_max_error); });
}

int pt_interpolate(const double a[16], const double b[16], double t, int motion, const double pivot[3],
                   double out_matrix[16]) {
  return guarded([&] {
    if (!a || !b || !out_matrix) return fail(PT_NULL_POINTER);
    if (motion != 0 && motion != 1) return fail(PT_BAD_MOTION);
    if (!std::isfinite(t)) return fail(PT_NON_FINITE, "t is not finite");
    const vec3d c = pivot ? vec3d(pivot[0], pivot[1], pivot[2]) : vec3d(0);
    if (!(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z))) return fail(PT_NON_FINITE, "the pivot is not finite");
    posetween::rigidd x0, x1;
    if (!read_matrix(a, x0)) return fail(PT_NOT_A_RIGID_MATRIX, "a is not a rigid matrix (rotation, translation, 0 0 0 1)");
    if (!read_matrix(b, x1)) return fail(PT_NOT_A_RIGID_MATRIX, "b is not a rigid matrix (rotation, translation, 0 0 0 1)");
    const posetween::motion m = motion == 1 ? posetween::motion::screw : posetween::motion::decoupled;
    write_matrix(posetween::interpolate(x0, x1, t, m, c), 1.0, out_matrix);
    return int(PT_OK);
  });
}

int pt_tween_vertices_d(const double* start_xyz, const double* end_xyz, size_t count, double t, double tolerance,
                        double* out_xyz) {
  return guarded([&] { return tween(start_xyz, end_xyz, count, t, tolerance, out_xyz); });
}

int pt_tween_vertices_f(const float* start_xyz, const float* end_xyz, size_t count, double t, double tolerance,
                        float* out_xyz) {
  return guarded([&] { return tween(start_xyz, end_xyz, count, t, tolerance, out_xyz); });
}

const char* pt_status_string(int status) {
  switch (status) {
    case PT_OK: return "ok";
    case PT_NULL_POINTER: return "a required pointer is null";
    case PT_TOO_FEW_POINTS: return "no points: a fit needs at least one";
    case PT_NON_FINITE: return "a coordinate or a parameter is NaN or infinite";
    case PT_DEGENERATE: return "the points are collinear or coincide: the rotation is undetermined";
    case PT_NOT_RIGID: return "the poses are not one rigid motion within the tolerance (different shapes, or vertices in another order)";
    case PT_T_OUT_OF_RANGE: return "t is outside [0, 1]";
    case PT_BAD_MOTION: return "motion must be 0 (decoupled) or 1 (screw)";
    case PT_NOT_A_RIGID_MATRIX: return "a matrix is not a rigid transform (a rotation, a translation, bottom row 0 0 0 1)";
    case PT_BAD_TOLERANCE: return "the tolerance must be a number >= 0";
    case PT_INTERNAL: return "an unexpected failure (see pt_last_error)";
    case PT_USAGE: return "options that cannot work (an unknown option or a bad value)";
    case PT_INPUT: return "a file missing, unreadable or corrupt, or poses that cannot be paired";
    case PT_OUTPUT: return "an output cannot be written (nothing was left behind)";
    case PT_INTERRUPTED: return "interrupted: nothing was written";
    case PT_BAD_ARGUMENT: return "an argument is out of range";
    default: return "unknown status";
  }
}

const char* pt_last_error(void) { return pt_abi::last_error.c_str(); }

uint32_t pt_abi_version(void) { return PT_ABI_VERSION; }

const char* pt_version(void) { return posetween::version_string(); }

}  // extern "C"
