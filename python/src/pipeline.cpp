// The scene library from Python: read, match, animate, tween.

#include <pybind11/stl.h>

#include <cmath>
#include <deque>
#include <memory>
#include <map>
#include <mutex>

#include <limits>

#include <posetween/scene.hpp>

#include "arrays.hpp"
#include "module.hpp"

namespace ptpy {
namespace {

namespace ps = posetween::scene;

template <class T> py::array_t<T> vector_array(const std::vector<T>& v) {
  return py::array_t<T>(py::ssize_t(v.size()), v.data());
}
py::array_t<std::int64_t> indices(const std::vector<std::uint32_t>& v) {
  py::array_t<std::int64_t> a(py::ssize_t(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}
template <int N, class V> py::array_t<double> rows(const std::vector<V>& v) {
  py::array_t<double> a({py::ssize_t(v.size()), py::ssize_t(N)});
  double* p = a.mutable_data();
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int k = 0; k < N; ++k) p[N * i + std::size_t(k)] = v[i][k];
  return a;
}

py::object make_scene(const ps::scene_data& s) {
  py::object types = py::module_::import("types");
  py::list parts;
  for (const ps::part& p : s.parts) parts.append(py::make_tuple(p.name, indices(p.vertices), indices(p.faces)));
  py::list warnings;
  for (const auto& w : s.warnings) warnings.append(w);
  return types.attr("SimpleNamespace")(
      py::arg("vertices") = rows<3>(s.geometry.positions), py::arg("face_sizes") = indices(s.geometry.face_sizes),
      py::arg("face_indices") = indices(s.geometry.face_indices), py::arg("normals") = rows<3>(s.geometry.normals),
      py::arg("texcoords") = rows<2>(s.geometry.texcoords), py::arg("parts") = parts, py::arg("warnings") = warnings);
}

py::object read(const std::string& path) {
  ps::scene_data s;
  run_interruptibly([&](const std::atomic<bool>&) { s = ps::read_scene(path); });
  return make_scene(s);
}

/// A PosetweenWarning (which the caller may have turned into an error).
void warn(const std::string& text) {
  if (PyErr_WarnEx(py::module_::import("posetween").attr("PosetweenWarning").ptr(), text.c_str(), 2) != 0)
    throw py::error_already_set();
}

/// Messages from a worker, said in Python's thread: info lines to stderr
/// (when verbose), warnings through the warnings module.
struct mailbox {
  std::mutex m;
  std::deque<std::pair<bool, std::string>> lines;  // (is warning, text)
  std::atomic<long> done{-1}, total{0};
  void put(bool warning, const std::string& s) {
    std::lock_guard<std::mutex> lock(m);
    lines.emplace_back(warning, s);
  }
  void say(bool verbose, py::handle progress) {
    std::deque<std::pair<bool, std::string>> now;
    {
      std::lock_guard<std::mutex> lock(m);
      now.swap(lines);
    }
    for (const auto& [warning, text] : now) {
      if (warning)
        warn(text);
      else if (verbose)
        py::module_::import("sys").attr("stderr").attr("write")("posetween: " + text + "\n");
    }
    if (!progress.is_none() && done >= 0) progress(done.load(), total.load());
  }
};

py::object match(py::handle source, py::handle target, py::handle tolerance, const std::string& symmetry) {
  const points a = finite_points_arg(source, "source"), b = finite_points_arg(target, "target");
  const double tol = tolerance.is_none() ? 1e-4 : tolerance.cast<double>();
  const ps::symmetry_rule rule = ps::parse_symmetry(symmetry);
  ps::mesh ma, mb;
  ma.positions = a.to_vector();
  mb.positions = b.to_vector();
  ps::vertex_match r;
  run_interruptibly([&](const std::atomic<bool>&) { r = ps::match_vertices(ma, mb, tol, rule, "source", "target"); });
  for (const auto& w : r.warnings) warn(w);
  py::object order = py::none();
  if (!r.partner.empty()) order = indices(r.partner);
  return py::module_::import("types").attr("SimpleNamespace")(
      py::arg("order") = order, py::arg("positions") = rows<3>(r.positions), py::arg("symmetries") = r.symmetries,
      py::arg("transform") = matrix_of(r.transform), py::arg("rms") = r.rms, py::arg("max_error") = r.max_error,
      py::arg("notes") = r.notes);
}

/// The motion options shared by animate and tween, from their keywords.
void motion_of(ps::motion_settings& m, long frames, py::handle key_frames, const std::string& interp,
               const std::string& ease, py::handle turns, const std::string& motion, py::handle pivot,
               double tolerance, const std::string& end_condition) {
  m.frames = frames;
  if (!key_frames.is_none())
    for (const auto& k : key_frames) m.key_frames.push_back(k.cast<long>());
  m.interp = ps::parse_interp(interp);
  m.ease = ps::parse_ease(ease);
  if (!turns.is_none())
    for (const auto& k : turns) m.turns.push_back(k.cast<long>());
  m.motion = ps::parse_motion(motion);
  if (py::isinstance<py::str>(pivot)) m.pivot = ps::parse_pivot(pivot.cast<std::string>());
  else if (!pivot.is_none()) m.pivot = vec3_arg(pivot, "pivot");
  m.tolerance = tolerance;
  m.ends = ps::parse_end_condition(end_condition);
}

std::vector<ps::part> parts_of_labels(py::handle labels, std::size_t vertices) {
  std::vector<ps::part> parts;
  if (labels.is_none()) return parts;
  const auto a = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(labels);
  if (!a || a.ndim() != 1 || std::size_t(a.shape(0)) != vertices)
    bad("parts", "expected (V,) integer labels, one per vertex of the poses (V = " + std::to_string(vertices) + ")");
  std::map<std::int64_t, std::size_t> index;
  for (py::ssize_t v = 0; v < a.shape(0); ++v) {
    const auto [it, fresh] = index.emplace(a.data()[v], parts.size());
    if (fresh) parts.push_back(ps::part{"part " + std::to_string(a.data()[v]), {}, {}, -1});
    parts[it->second].vertices.push_back(std::uint32_t(v));
  }
  return parts;
}

/// The poses of animate and Plan: K (V, 3) arrays, checked, and their names.
std::vector<std::vector<vec3d>> poses_of(py::handle poses, std::vector<std::string>& names) {
  std::vector<std::vector<vec3d>> keys;
  for (const auto& p : poses) {
    const std::string name = "poses[" + std::to_string(keys.size()) + "]";
    keys.push_back(finite_points_arg(p, name).to_vector());
    names.push_back(name);
  }
  if (keys.size() < 2) throw ps::usage_error("poses: need at least 2 poses, got " + std::to_string(keys.size()));
  return keys;
}

/// Field `name` of a scene given as an object (pt.read's) or a dict.
py::object field(py::handle scene, const char* name) {
  if (py::isinstance<py::dict>(scene)) {
    py::dict d = py::reinterpret_borrow<py::dict>(scene);
    return d.contains(name) ? py::object(d[name]) : py::object(py::none());
  }
  return py::getattr(scene, name, py::none());
}

std::vector<std::uint32_t> index_list(py::handle obj, const std::string& name, std::size_t bound) {
  std::vector<std::uint32_t> out;
  if (obj.is_none()) return out;
  const auto a = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(obj);
  if (!a || a.ndim() != 1) bad(name, "expected a 1-D array of indices");
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    const std::int64_t v = a.data()[i];
    if (v < 0 || std::uint64_t(v) >= bound) bad(name, "index " + std::to_string(v) + " is outside 0.." + std::to_string(bound - 1));
    out.push_back(std::uint32_t(v));
  }
  return out;
}

/// A scene from Python: vertices, optional faces (face_sizes, face_indices)
/// and parts [(name, vertex indices, face indices)].
ps::scene_data scene_of(py::handle scene, const std::string& name) {
  ps::scene_data s;
  s.geometry.positions = finite_points_arg(field(scene, "vertices"), name + ".vertices").to_vector();
  const std::size_t nv = s.geometry.positions.size();
  s.geometry.face_sizes = index_list(field(scene, "face_sizes"), name + ".face_sizes", std::numeric_limits<std::uint32_t>::max());
  s.geometry.face_indices = index_list(field(scene, "face_indices"), name + ".face_indices", nv);
  std::size_t corners = 0;
  for (const auto k : s.geometry.face_sizes) corners += k;
  if (corners != s.geometry.face_indices.size())
    bad(name + ".face_indices", std::to_string(s.geometry.face_indices.size()) + " corners, but face_sizes adds up to " + std::to_string(corners));
  py::object parts = field(scene, "parts");
  if (!parts.is_none())
    for (const auto& t : parts) {
      const auto tup = t.cast<py::tuple>();
      if (tup.size() < 2) bad(name + ".parts", "each part is (name, vertex indices[, face indices])");
      ps::part p;
      p.name = tup[0].cast<std::string>();
      p.vertices = index_list(tup[1], name + ".parts", nv);
      if (tup.size() > 2) p.faces = index_list(tup[2], name + ".parts", s.geometry.face_sizes.size());
      s.parts.push_back(std::move(p));
    }
  if (s.parts.empty()) s.parts.push_back(ps::whole_part(s.geometry, name));
  return s;
}

/// The in-memory plan (posetween::scene::plan), built off the GIL.
struct plan_object {
  std::shared_ptr<ps::plan> p;
  std::size_t vertices = 0;
  std::vector<std::string> notes;

  plan_object() = default;

  plan_object(py::handle poses, long frames, py::handle key_frames, const std::string& interp, const std::string& ease,
              py::handle turns, const std::string& motion, py::handle pivot, double tolerance,
              const std::string& end_condition, py::handle parts, py::handle given_names = py::none()) {
    std::vector<std::string> names;
    std::vector<std::vector<vec3d>> keys = poses_of(poses, names);
    if (!given_names.is_none()) {
      const auto n = given_names.cast<std::vector<std::string>>();
      if (n.size() != names.size()) bad("names", std::to_string(n.size()) + " names for " + std::to_string(names.size()) + " poses");
      names = n;
    }
    ps::motion_settings how;
    motion_of(how, frames, key_frames, interp, ease, turns, motion, pivot, tolerance, end_condition);
    ps::mesh start;
    start.positions = keys[0];
    vertices = start.positions.size();
    std::vector<ps::part> labelled = parts_of_labels(parts, vertices);
    run_interruptibly([&](const std::atomic<bool>&) {
      p = std::make_shared<ps::plan>(std::move(start), std::move(labelled), std::move(keys), how, names);
    });
    for (const auto& w : p->warnings()) warn(w);
  }
  static plan_object from_scenes(py::handle scenes, py::handle names, const std::string& parts,
                                 const std::string& match_parts, const std::string& match, const std::string& symmetry,
                                 long frames, py::handle key_frames, const std::string& interp, const std::string& ease,
                                 py::handle turns, const std::string& motion, py::handle pivot, double tolerance,
                                 const std::string& end_condition) {
    std::vector<ps::scene_data> in;
    std::vector<std::string> n;
    if (!names.is_none()) n = names.cast<std::vector<std::string>>();
    for (const auto& sc : scenes) {
      if (n.size() <= in.size()) n.push_back("scenes[" + std::to_string(in.size()) + "]");
      in.push_back(scene_of(sc, n[in.size()]));
    }
    if (n.size() != in.size()) bad("names", std::to_string(n.size()) + " names for " + std::to_string(in.size()) + " scenes");
    ps::motion_settings how;
    motion_of(how, frames, key_frames, interp, ease, turns, motion, pivot, tolerance, end_condition);
    ps::matching_settings m;
    m.parts = ps::parse_parts(parts);
    m.match_parts = ps::parse_match_parts(match_parts);
    m.match = ps::parse_match(match);
    m.symmetry = ps::parse_symmetry(symmetry);
    plan_object out;
    out.vertices = in.empty() ? 0 : in[0].geometry.positions.size();
    run_interruptibly([&](const std::atomic<bool>&) {
      out.p = std::make_shared<ps::plan>(ps::plan::from_scenes(std::move(in), n, how, m, &out.notes));
    });
    for (const auto& w : out.p->warnings()) warn(w);
    return out;
  }
  void check_time(double t) const {
    if (!std::isfinite(t)) bad("t", "is not finite");
  }
  py::array_t<double> positions(double t) const {
    check_time(t);
    py::array_t<double> out({py::ssize_t(vertices), py::ssize_t(3)});
    double* data = out.mutable_data();
    {
      py::gil_scoped_release unlocked;
      p->positions(t, data);
    }
    return out;
  }
  py::array_t<double> pose(double t, std::size_t body) const {
    check_time(t);
    if (body >= p->body_count()) bad("body", std::to_string(body) + " is past the " + std::to_string(p->body_count()) + " bodies");
    return matrix_of(p->body_pose(body, t));
  }
};

py::array_t<double> animate(py::handle poses, long frames, py::handle key_frames, const std::string& interp,
                            const std::string& ease, py::handle turns, const std::string& motion, py::handle pivot,
                            double tolerance, const std::string& end_condition, py::handle parts) {
  if (frames < 2) throw ps::usage_error("frames: need at least 2 frames (the start and the end), got " + std::to_string(frames));
  const plan_object plan(poses, frames, key_frames, interp, ease, turns, motion, pivot, tolerance, end_condition, parts);
  const std::size_t v = plan.vertices;
  py::array_t<double> out({py::ssize_t(frames), py::ssize_t(v), py::ssize_t(3)});
  double* data = out.mutable_data();
  run_interruptibly([&](const std::atomic<bool>& cancel) {
    for (long k = 0; k < frames; ++k) {
      if (cancel) throw ps::interrupted_error("interrupted");
      plan.p->positions(double(k), data + std::size_t(k) * v * 3);
    }
  });
  return out;
}

py::object tween(const std::vector<std::string>& inputs, const std::string& output, long frames, py::dict o,
                 bool verbose, py::handle progress) {
  ps::job j;
  const auto str = [&](const char* k, const char* d) { return o.contains(k) ? o[k].cast<std::string>() : std::string(d); };
  const auto get = [&](const char* k) { return o.contains(k) ? py::object(o[k]) : py::object(py::none()); };
  motion_of(j, frames, get("key_frames"), str("interp", "linear"), str("ease", "linear"), get("turns"),
            str("motion", "decoupled"), o.contains("pivot") ? get("pivot") : py::object(py::str("centroid")),
            o.contains("tolerance") ? o["tolerance"].cast<double>() : 1e-4, str("end_condition", "chord"));
  j.inputs = inputs;
  j.output = output;
  if (o.contains("fps")) j.fps = o["fps"].cast<double>();
  if (o.contains("start_number")) j.start_number = o["start_number"].cast<long>();
  if (!get("frame_range").is_none()) {
    const auto r = o["frame_range"].cast<std::vector<long>>();
    if (r.size() != 2) bad("frame_range", "expected (first, last)");
    j.frame_range = std::make_pair(r[0], r[1]);
  }
  if (o.contains("precision")) j.precision = o["precision"].cast<int>();
  if (!get("threads").is_none()) j.threads = o["threads"].cast<unsigned>();
  j.parts = ps::parse_parts(str("parts", "auto"));
  j.match_parts = ps::parse_match_parts(str("match_parts", "auto"));
  j.match = ps::parse_match(str("match", "auto"));
  j.symmetry = ps::parse_symmetry(str("symmetry", "error"));
  mailbox box;
  ps::report report;
  ps::events e;
  e.info = [&box](const std::string& s) { box.put(false, s); };
  e.warning = [&box](const std::string& s) { box.put(true, s); };
  e.progress = [&box](long done, long total) { box.total = total, box.done = done; };
  run_interruptibly(
      [&](const std::atomic<bool>& cancel) {
        e.cancelled = [&cancel] { return cancel.load(); };
        ps::run(j, e, report);
      },
      [&] { box.say(verbose, progress); });
  return py::module_::import("json").attr("loads")(report.to_json(-1));
}

void bind_plan(py::module_& m);

}  // namespace

void bind_tween(py::module_& m);

void bind_pipeline(py::module_& m) {
  m.def("read", &read, py::arg("path"),
        R"(Reads one pose file (OBJ, OFF, PLY, STL, glTF, GLB) as tween_cli reads it.

Returns a namespace: vertices (V, 3) float64; face_sizes (F,) and face_indices (sum of
sizes,) int64 (face f's corners follow one another); normals (V, 3) or (0, 3); texcoords
(V, 2) or (0, 2); parts: a list of (name, vertex indices, face indices), one per glTF
mesh node or OBJ object/group (else the whole file); warnings: what the reader fixed up.
Raises InputError naming the file and the reason (missing, corrupt, non-finite, ...).)");
  m.def("match", &match, py::arg("source"), py::arg("target"), py::arg("tolerance") = py::none(),
        py::arg("symmetry") = "error",
        R"(The vertex correspondence of two poses of one shape listed in different orders.

source, target: (N, 3) and (M, 3) points (M may differ from N: both are welded first).
tolerance: how far a moved source point may lie from its partner, relative to source's
    bounding-box diagonal (None: 1e-4, tween_cli's default).
symmetry: 'error' (a symmetric shape raises InputError with its count of symmetries)
    or 'smallest' (the symmetry that turns least, with a PosetweenWarning).
Returns a namespace: order (N,) int64, target[order[i]] is source[i]'s partner (None when
the vertex sets differ even after welding: registered by surface); positions (N, 3), the
target in source's order; symmetries; transform (4, 4); rms; max_error; notes.)");
  m.def("animate", &animate, py::arg("poses"), py::arg("frames") = 48, py::arg("key_frames") = py::none(),
        py::arg("interp") = "linear", py::arg("ease") = "linear", py::arg("turns") = py::none(),
        py::arg("motion") = "decoupled", py::arg("pivot") = py::none(), py::arg("tolerance") = 1e-4,
        py::arg("end_condition") = "chord", py::arg("parts") = py::none(),
        R"(Every frame of the rigid motion through K poses of one mesh, as tween_cli computes it (a Plan's
frames 0 to N - 1).

poses: K >= 2 arrays (V, 3) of the same vertices in the same order.
frames: N >= K; frame k is at t = k / (N - 1).
key_frames: the frame of each pose (0 first, N - 1 last, increasing); None: evenly spaced.
interp, ease, turns, motion, end_condition: as tween_cli's --interp, --ease, --turns, --motion,
    --end-condition.
pivot: None (each part's centroid), 'origin', or (3,).
tolerance: the largest rms of a fit, relative to the bounding-box diagonal.
parts: optional (V,) integer labels; each label is a rigid part with its own motion.
Returns (N, V, 3) float64; the frame at each key is that key's vertices exactly.
Raises UsageError for options that cannot work, InputError for poses that are not one
rigid motion (naming the pose and the rms); Ctrl-C raises KeyboardInterrupt.)");
  bind_plan(m);
  bind_tween(m);
}

namespace {

void bind_plan(py::module_& m) {
  py::class_<plan_object>(m, "Plan", R"(The motion through K poses of one mesh, planned once and asked at any time.

The same plan as animate's and tween_cli's: every part fitted at every key (Horn), parts
that move together gathered into rigid bodies, one path per body. Arguments as animate's; names: what messages call each pose (default poses[0], poses[1], ...).)")
      .def(py::init<py::handle, long, py::handle, const std::string&, const std::string&, py::handle,
                    const std::string&, py::handle, double, const std::string&, py::handle, py::handle>(),
           py::arg("poses"), py::arg("frames") = 2, py::arg("key_frames") = py::none(), py::arg("interp") = "linear",
           py::arg("ease") = "linear", py::arg("turns") = py::none(), py::arg("motion") = "decoupled",
           py::arg("pivot") = py::none(), py::arg("tolerance") = 1e-4, py::arg("end_condition") = "chord",
           py::arg("parts") = py::none(), py::arg("names") = py::none())
      .def_static("from_scenes", &plan_object::from_scenes, py::arg("scenes"), py::arg("names") = py::none(),
                  py::arg("parts") = "auto", py::arg("match_parts") = "auto", py::arg("match") = "auto",
                  py::arg("symmetry") = "error", py::arg("frames") = 2, py::arg("key_frames") = py::none(),
                  py::arg("interp") = "linear", py::arg("ease") = "linear", py::arg("turns") = py::none(),
                  py::arg("motion") = "decoupled", py::arg("pivot") = py::none(), py::arg("tolerance") = 1e-4,
                  py::arg("end_condition") = "chord",
                  R"(The plan of K scenes of parts, paired as tween_cli pairs files.

scenes: K scenes (pt.read's, or dicts) with vertices (V, 3), optionally face_sizes and
    face_indices, and parts [(name, vertex indices, face indices)] (none: the whole).
names: what messages call each scene (default scenes[0], ...).
parts, match_parts, match, symmetry: tween_cli's --parts, --match-parts, --match, --symmetry.
The other keywords as Plan's. Vertices are START's (scenes[0]) order.)")
      .def("positions", &plan_object::positions, py::arg("t"),
           "Every vertex at frame time t (0 to frames - 1, whole or not): (V, 3); a key's frame gives its own vertices.")
      .def("pose", &plan_object::pose, py::arg("t"), py::arg("body") = 0,
           "Body `body`'s rigid motion at frame time t, START's coordinates to the world: (4, 4).")
      .def_property_readonly("bodies", [](const plan_object& o) { return o.p->body_count(); }, "number of rigid bodies")
      .def_property_readonly("part_bodies", [](const plan_object& o) {
        std::vector<std::size_t> b;
        for (std::size_t i = 0; i < o.p->part_count(); ++i) b.push_back(o.p->body_of(i));
        return b;
      }, "the body of each part (parts in the order of their labels' first vertex)")
      .def_property_readonly("frames", [](const plan_object& o) { return o.p->frames(); })
      .def_property_readonly("key_frames", [](const plan_object& o) {
        std::vector<long> k;
        for (std::size_t j = 0; j < o.p->key_count(); ++j) k.push_back(o.p->key_frame(j));
        return k;
      }, "the frame of each key")
      .def_property_readonly("rms", [](const plan_object& o) { return o.p->figures().rms; },
                             "the worst rms of any part's fit at any key, in the poses' units")
      .def_property_readonly("tolerance", [](const plan_object& o) { return o.p->figures().tolerance; },
                             "the absolute tolerance: the relative one times START's bounding-box diagonal")
      .def_property_readonly("warnings", [](const plan_object& o) { return o.p->warnings(); })
      .def_property_readonly("notes", [](const plan_object& o) { return o.notes; },
                             "what the matching did (the rule auto chose, welds), as tween_cli says it")
      .def_property_readonly("part_names", [](const plan_object& o) {
        std::vector<std::string> n;
        for (const auto& r : o.p->parts()) n.push_back(r.name);
        return n;
      }, "START's parts, in order");
}

}  // namespace

void bind_tween(py::module_& m) {
  m.def("_tween", &tween, py::arg("inputs"), py::arg("output"), py::arg("frames"), py::arg("options"),
        py::arg("verbose"), py::arg("progress"));
  // posetween.view of a GLB: the page tween_cli -o anim.html writes, around
  // any GLB (frames = 0: the page takes the frames from the GLB's animation).
  m.def("_viewer_page", [](const py::bytes& glb, const std::string& title, long frames, long first, long last,
                           double fps, const std::vector<long>& keys) {
    ps::page_facts f{title, frames, first, last, fps, keys};
    return py::bytes(ps::viewer_page(std::string_view(glb), f));
  }, py::arg("glb"), py::arg("title"), py::arg("frames"), py::arg("first"), py::arg("last"), py::arg("fps"),
     py::arg("keys"));
}

}  // namespace ptpy
