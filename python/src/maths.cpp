// The header-only maths from Python: fit_rigid, slerp, interpolate, Path.

#include <cmath>

#include <posetween/fit.hpp>
#include <posetween/interpolate.hpp>
#include <posetween/path.hpp>
#include <posetween/scene/errors.hpp>
#include <posetween/scene/motion.hpp>
#include <posetween/scene/options.hpp>
#include <posetween/slerp.hpp>

#include "arrays.hpp"
#include "module.hpp"

namespace ptpy {
namespace {

namespace ps = posetween::scene;

/// A fit, as Python sees it; the arrays are made when asked for.
struct fit {
  posetween::fit_result<double> r;
};

template <class T>
posetween::fit_result<double> fit_as(const points& a, const points& b, const std::vector<T>& weights, bool scale) {
  using posetween::point_view;
  posetween::fit_options<T> o;
  o.with_scale = scale;
  if (!weights.empty()) o.weights = weights.data(), o.weight_count = weights.size();
  const auto view = [](const points& p) {
    return point_view<T>{static_cast<const T*>(p.data), p.count, p.stride};
  };
  std::optional<py::gil_scoped_release> unlocked;
  if (a.count >= 4096) unlocked.emplace();  // big arrays: let other threads run meanwhile
  const posetween::fit_result<T> r = posetween::fit_rigid(view(a), view(b), o);
  if constexpr (std::is_same_v<T, double>) {
    return r;
  } else {
    posetween::fit_result<double> d;
    d.status = r.status;
    d.transform = {{double(r.transform.rotation.x), double(r.transform.rotation.y), double(r.transform.rotation.z),
                    double(r.transform.rotation.w)},
                   vec3d(r.transform.translation)};
    d.scale = r.scale, d.rms = r.rms, d.max_error = r.max_error, d.rank = r.rank, d.uniqueness = r.uniqueness;
    return d;
  }
}

fit fit_rigid(py::handle source, py::handle target, py::handle weights, bool scale) {
  points a = points_arg(source, "source"), b = points_arg(target, "target");
  if (a.count != b.count)
    bad("target", std::to_string(b.count) + " points, but source has " + std::to_string(a.count));
  if (a.is_float != b.is_float) {  // one precision for both: the wider
    if (a.is_float) a = points_arg(py::array_t<double>(a.array), "source");
    if (b.is_float) b = points_arg(py::array_t<double>(b.array), "target");
  }
  std::vector<double> wd;
  if (!weights.is_none()) {
    const auto w = doubles_arg(weights, "weights", {py::ssize_t(a.count)});
    wd.assign(w.data(), w.data() + w.size());
    for (const double x : wd)
      if (x < 0) bad("weights", "must not be negative");
  }
  fit out;
  if (a.is_float) out.r = fit_as<float>(a, b, std::vector<float>(wd.begin(), wd.end()), scale);
  else out.r = fit_as<double>(a, b, wd, scale);
  using posetween::fit_status;
  if (out.r.status == fit_status::too_few_points) bad("source", "a fit needs at least 1 point");
  if (out.r.status == fit_status::non_finite) {
    const long ia = a.first_non_finite(), ib = b.first_non_finite();
    if (ia >= 0) bad("source", "point " + std::to_string(ia) + " holds a NaN or an infinity");
    if (ib >= 0) bad("target", "point " + std::to_string(ib) + " holds a NaN or an infinity");
    bad("source", "the fit overflows (coordinates near the largest double)");
  }
  if (out.r.status != fit_status::ok && out.r.status != fit_status::degenerate)
    bad("source", std::string("cannot fit: ") + posetween::to_string(out.r.status));
  return out;
}

py::array_t<double> quat_array(const posetween::quatd& q) {
  py::array_t<double> a({4});
  double* p = a.mutable_data();
  p[0] = q.x, p[1] = q.y, p[2] = q.z, p[3] = q.w;
  return a;
}

py::array slerp(py::handle q0, py::handle q1, py::handle t) {
  const posetween::quatd a = quat_arg(q0, "q0"), b = quat_arg(q1, "q1");
  const times ts = times_arg(t, "t");
  if (ts.scalar) return quat_array(posetween::slerp(a, b, ts.values[0]));
  py::array_t<double> out({py::ssize_t(ts.values.size()), py::ssize_t(4)});
  double* p = out.mutable_data();
  for (std::size_t i = 0; i < ts.values.size(); ++i) {
    const posetween::quatd q = posetween::slerp(a, b, ts.values[i]);
    p[4 * i] = q.x, p[4 * i + 1] = q.y, p[4 * i + 2] = q.z, p[4 * i + 3] = q.w;
  }
  return out;
}

py::array interpolate(py::handle a, py::handle b, py::handle t, const std::string& motion, py::handle pivot) {
  const posetween::rigidd x0 = rigid_arg(a, "a"), x1 = rigid_arg(b, "b");
  const times ts = times_arg(t, "t");
  const posetween::motion m = ps::parse_motion(motion);
  const vec3d c = vec3_arg(pivot, "pivot");
  std::vector<posetween::rigidd> xs;
  for (const double ti : ts.values) xs.push_back(posetween::interpolate(x0, x1, ti, m, c));
  return matrices_of(xs, ts.scalar);
}

/// A path through key poses.
struct path {
  posetween::pose_path<double> p;
  std::vector<double> knots;

  path(py::handle keys, py::handle key_times, const std::string& interp, const std::string& ease, py::handle turns,
       py::handle pivot, const std::string& end_condition, const std::string& motion) {
    const auto k = doubles_arg(keys, "keys", {-1, 4, 4});
    const auto tm = doubles_arg(key_times, "times", {k.shape(0)});
    std::vector<posetween::rigidd> poses;
    for (py::ssize_t i = 0; i < k.shape(0); ++i) {
      py::array_t<double> one({4, 4});
      std::copy(k.data() + 16 * i, k.data() + 16 * (i + 1), one.mutable_data());
      poses.push_back(rigid_arg(one, ("keys[" + std::to_string(i) + "]").c_str()));
    }
    knots.assign(tm.data(), tm.data() + tm.size());
    posetween::path_options<double> o;
    o.kind = ps::parse_interp(interp);
    o.segment_motion = ps::parse_motion(motion);
    o.ends = ps::parse_end_condition(end_condition);
    o.ease = ps::parse_ease(ease).curve;
    o.pivot = vec3_arg(pivot, "pivot");
    if (o.kind == posetween::path_kind::smooth && o.segment_motion == posetween::motion::screw)
      throw ps::usage_error("motion: screw applies to interp linear; a smooth path turns about its pivot (decoupled)");
    if (!turns.is_none())
      for (const auto& v : turns) o.turns.push_back(v.cast<int>());
    p = posetween::make_path(poses, knots, o);
    if (!p) bad("keys", std::string("cannot build the path: ") + posetween::to_string(p.status()));
  }

  py::array at(py::handle t) const {
    const times ts = times_arg(t, "t");
    std::vector<posetween::rigidd> xs;
    for (const double ti : ts.values) xs.push_back(p.at(ti));
    return matrices_of(xs, ts.scalar);
  }
  template <class F> py::array each(py::handle t, F&& f) const {
    const times ts = times_arg(t, "t");
    std::vector<vec3d> v;
    for (const double ti : ts.values) v.push_back(f(ti));
    return vec3s_of(v, ts.scalar);
  }
};

void bind_path(py::module_& m);

}  // namespace

void bind_maths(py::module_& m) {
  py::class_<fit>(m, "FitResult",
                  "The rigid (or similarity) transform that best maps source onto target, with its diagnostics.\n"
                  "It maps a source point p to scale * rotation @ p + translation.")
      .def_property_readonly("rotation", [](const fit& f) {
        py::array_t<double> r({3, 3});
        const posetween::mat3<double> m = f.r.transform.rotation.matrix();
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) r.mutable_at(i, j) = m[j][i];
        return r;
      }, "(3, 3) rotation matrix, acting on column vectors")
      .def_property_readonly("quaternion", [](const fit& f) { return quat_array(f.r.transform.rotation); },
                             "(4,) unit quaternion x, y, z, w (scipy's order), w >= 0")
      .def_property_readonly("translation", [](const fit& f) { return vec3s_of({f.r.transform.translation}, true); },
                             "(3,) translation")
      .def_property_readonly("matrix", [](const fit& f) {
        py::array_t<double> m = matrix_of(f.r.transform);
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j) m.mutable_at(i, j) *= f.r.scale;
        return m;
      }, "(4, 4) homogeneous matrix: m[:3, :3] = scale * rotation, m[:3, 3] = translation")
      .def_property_readonly("scale", [](const fit& f) { return f.r.scale; }, "the uniform scale (1 unless scale=True)")
      .def_property_readonly("rms", [](const fit& f) { return f.r.rms; },
                             "root mean square distance between the moved source and target, in their units")
      .def_property_readonly("max_error", [](const fit& f) { return f.r.max_error; }, "largest such distance")
      .def_property_readonly("rank", [](const fit& f) { return f.r.rank; },
                             "0 (all points coincide), 1 (collinear), 2 (flat) or 3: how well the rotation is determined")
      .def_property_readonly("uniqueness", [](const fit& f) { return f.r.uniqueness; },
                             "0 when the rotation is not unique; small when barely determined")
      .def_property_readonly("status", [](const fit& f) { return std::string(posetween::to_string(f.r.status)); },
                             "'ok', or 'degenerate' (rank < 2: the rotation is not determined; the smallest that fits)")
      .def("__bool__", [](const fit& f) { return bool(f.r); })
      .def("__repr__", [](const fit& f) {
        return "FitResult(status='" + std::string(posetween::to_string(f.r.status)) + "', rms=" +
               std::string(py::repr(py::float_(f.r.rms))) + ", angle=" +
               std::string(py::repr(py::float_(f.r.transform.rotation.angle()))) + ")";
      });
  m.def("fit_rigid", &fit_rigid, py::arg("source"), py::arg("target"), py::arg("weights") = py::none(),
        py::arg("scale") = false,
        R"(The rigid transform that best maps source onto target (Horn's closed form).

Finds rotation R and translation t minimising sum_i w_i |R source_i + t - target_i|^2
over all points (with scale=True also a uniform scale s, Umeyama's). Sums run in
double precision even for float32 input.

source, target: (N, 3) array-likes of the same N, float32 or float64 (C-contiguous
    rows are read in place, without a copy); point i of source is point i of target.
weights: optional (N,) non-negative weights.
scale: also fit a uniform scale.

Returns a FitResult: rotation (3, 3), quaternion (4,) as x, y, z, w, translation (3,),
matrix (4, 4), scale, rms and max_error (in the points' units), rank, status ('ok' or
'degenerate' for collinear or coincident points, whose rotation is not determined);
bool(fit) is status == 'ok'.
Raises ValueError for arrays of the wrong shape, of different lengths, or holding NaN.)");
  m.def("slerp", &slerp, py::arg("q0"), py::arg("q1"), py::arg("t"),
        R"(Spherical linear interpolation of unit quaternions, the short way round.

q0, q1: (4,) quaternions as x, y, z, w (scipy's order; normalised on input).
t: a number (0 gives q0, 1 gives q1) -> (4,), or an array of n numbers -> (n, 4).
The result has w of the same sign as the interpolation gives (q and -q are the same rotation).)");
  m.def("interpolate", &interpolate, py::arg("a"), py::arg("b"), py::arg("t"), py::arg("motion") = "decoupled",
        py::arg("pivot") = py::make_tuple(0.0, 0.0, 0.0),
        R"(The rigid motion between two poses at time t.

a, b: (4, 4) rigid matrices (m[:3, :3] a rotation, m[:3, 3] the translation, bottom row 0 0 0 1).
t: a number -> (4, 4), or an array of n numbers -> (n, 4, 4); 0 gives a, 1 gives b.
motion: 'decoupled' (the rotation slerped about `pivot`, which moves on a straight line:
    p -> R(t)(p - c) + c + t (X(c) - c)) or 'screw' (the SE(3) geodesic, exp(t log X)).
pivot: (3,) the point, in a's input coordinates, that moves straight (decoupled).)");
  bind_path(m);
}

namespace {

void bind_path(py::module_& m) {
  py::class_<path>(m, "Path", "A path of poses through key poses at increasing times: linear segments or a C2 spline.")
      .def(py::init<py::handle, py::handle, const std::string&, const std::string&, py::handle, py::handle,
                    const std::string&, const std::string&>(),
           py::arg("keys"), py::arg("times"), py::arg("interp") = "linear", py::arg("ease") = "linear",
           py::arg("turns") = py::none(), py::arg("pivot") = py::make_tuple(0.0, 0.0, 0.0),
           py::arg("end_condition") = "chord", py::arg("motion") = "decoupled",
           R"(keys: (K, 4, 4) rigid matrices, K >= 2; times: (K,) strictly increasing.
interp: 'linear' (each segment as interpolate moves it) or 'smooth' (a C2 path: scipy's
    RotationSpline construction for the rotation, a C2 cubic spline for the pivot).
ease: time warp of every segment, as tween_cli's --ease: 'linear', 'ease', 'in', 'out',
    'in-out' or 'cubic-bezier:X1,Y1,X2,Y2'.
turns: optional K - 1 integers, extra full turns per segment (-1: the long way round).
pivot: (3,) the body point that moves on the line (linear) or the spline (smooth).
end_condition: 'chord' (scipy's) or 'natural', for smooth paths.
motion: 'decoupled' or 'screw' (linear paths only).
Raises ValueError (or UsageError) for keys, times or options that cannot make a path.)")
      .def("__call__", &path::at, py::arg("t"),
           "The pose at time t: (4, 4) for a number, (n, 4, 4) for n times; clamped to the key times.")
      .def("angular_velocity", [](const path& p, py::handle t) {
        return p.each(t, [&](double ti) { return p.p.angular_velocity(ti); });
      }, py::arg("t"), "World-frame angular velocity at t, radians per unit of time: (3,) or (n, 3).")
      .def("pivot_velocity", [](const path& p, py::handle t) {
        return p.each(t, [&](double ti) { return p.p.pivot_velocity(ti); });
      }, py::arg("t"), "Velocity of the pivot at t: (3,) or (n, 3).")
      .def_property_readonly("times", [](const path& p) { return py::array_t<double>(py::ssize_t(p.knots.size()), p.knots.data()); },
                             "(K,) the key times");
}

}  // namespace

}  // namespace ptpy
