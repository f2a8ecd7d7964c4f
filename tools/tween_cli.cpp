// tween_cli: the rigid motion between poses of one mesh, as frames or as
// one animated glTF. The driver only: arguments, the order of the stages
// (read_scene -> match -> motion_plan -> write_frames), messages, the JSON
// report and exit codes. All maths comes from the posetween headers.
//
//   tween_cli P0 P1 [P2 ...] -n FRAMES -o OUTPUT [options]
//
// Exit status: 0 success, 1 failure (input, rigidity, writing), 2 usage.

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <future>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <OpenMesh/Core/System/omstream.hh>
#include <nlohmann/json.hpp>

#include <posetween/posetween.hpp>

#include "console.hpp"
#include "interrupt.hpp"
#include "match.hpp"
#include "match_geometry.hpp"
#include "motion_plan.hpp"
#include "parts.hpp"
#include "read_scene.hpp"
#include "write_frames.hpp"

namespace {

using namespace tween;

struct settings {
  std::vector<std::string> inputs;
  long frames = 0;
  std::string output;
  std::string motion = "decoupled";
  std::string pivot = "centroid";
  double tolerance = 1e-4;
  double fps = 24;
  long start_number = 0;
  std::string frame_range;
  int precision = 0;
  bool json = false;
  bool quiet = false;
  unsigned threads = 0;
  std::string interp = "linear";
  std::string ends = "chord";
  std::string key_frames;
  std::string ease = "linear";
  std::string turns;
  std::string parts = "auto";
  std::string match_parts = "auto";
  std::string match = "auto";
  std::string symmetry = "error";
};

/// The comma-separated numbers of `text`, each read whole by `read` (as
/// std::stod, std::stol); nothing if any item is not a number.
template <class F> auto parse_list(const std::string& text, F&& read) -> std::optional<std::vector<decltype(read(text))>> {
  std::vector<decltype(read(text))> v;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      std::size_t used = 0;
      v.push_back(read(item, &used));
      if (used != item.size()) return std::nullopt;
    } catch (const std::exception&) {
      return std::nullopt;
    }
  }
  if (v.empty() || text.back() == ',') return std::nullopt;
  return v;
}

const auto read_double = [](const std::string& s, std::size_t* used = nullptr) { return std::stod(s, used); };
const auto read_long = [](const std::string& s, std::size_t* used = nullptr) { return std::stol(s, used); };

vec3d parse_point(const std::string& s) {
  const auto v = parse_list(s, read_double);
  if (!v || v->size() != 3 || !std::isfinite((*v)[0]) || !std::isfinite((*v)[1]) || !std::isfinite((*v)[2]))
    throw usage_error("--pivot: '" + s + "' is not centroid, origin or X,Y,Z");
  return {(*v)[0], (*v)[1], (*v)[2]};
}

std::pair<long, long> parse_range(const std::string& s, long frames) {
  if (s.empty()) return {0, frames - 1};
  const auto colon = s.find(':');
  long a = 0, b = 0;
  try {
    if (colon == std::string::npos) throw std::invalid_argument(s);
    std::size_t ua = 0, ub = 0;
    const std::string sa = s.substr(0, colon), sb = s.substr(colon + 1);
    a = std::stol(sa, &ua);
    b = std::stol(sb, &ub);
    if (ua != sa.size() || ub != sb.size()) throw std::invalid_argument(s);
  } catch (const std::exception&) {
    throw usage_error("--frame-range: '" + s + "' is not A:B (frame indices, both included)");
  }
  if (a < 0 || b < a || b >= frames)
    throw usage_error("--frame-range: " + s + " is outside the " + std::to_string(frames) +
                      " frames 0:" + std::to_string(frames - 1) + " (or A > B)");
  return {a, b};
}

/// "a,b,c" as integers; throws usage_error naming `option` otherwise.
std::vector<long> parse_integers(const std::string& text, const std::string& option) {
  const auto v = parse_list(text, read_long);
  if (!v) throw usage_error(option + ": '" + text + "' is not a comma-separated list of integers");
  return *v;
}

/// The frame of each key: --key-frames, or evenly spaced.
std::vector<long> key_frames_of(const settings& s) {
  const long keys = long(s.inputs.size());
  if (s.key_frames.empty()) {
    if (s.frames < keys)
      throw usage_error("-n " + std::to_string(s.frames) + " is fewer frames than the " + std::to_string(keys) +
                        " key poses (each key needs a frame of its own)");
    std::vector<long> f;
    for (long j = 0; j < keys; ++j) f.push_back(long(std::lround(double(j) * double(s.frames - 1) / double(keys - 1))));
    return f;
  }
  const std::vector<long> f = parse_integers(s.key_frames, "--key-frames");
  if (long(f.size()) != keys)
    throw usage_error("--key-frames: " + std::to_string(f.size()) + " frames for " + std::to_string(keys) +
                      " key poses (give one frame per pose)");
  if (f.front() != 0 || f.back() != s.frames - 1)
    throw usage_error("--key-frames: the first key is at frame 0 and the last at frame N - 1 = " +
                      std::to_string(s.frames - 1) + " (got " + s.key_frames + ")");
  for (std::size_t j = 1; j < f.size(); ++j)
    if (f[j] <= f[j - 1]) throw usage_error("--key-frames: frames must increase strictly (got " + s.key_frames + ")");
  return f;
}

/// --ease: a CSS keyword or cubic-bezier:x1,y1,x2,y2.
posetween::easingd ease_of(const std::string& e) {
  using posetween::easingd;
  if (e == "linear") return easingd::linear();
  if (e == "ease") return easingd::ease();
  if (e == "in" || e == "ease-in") return easingd::ease_in();
  if (e == "out" || e == "ease-out") return easingd::ease_out();
  if (e == "in-out" || e == "ease-in-out") return easingd::ease_in_out();
  const std::string prefix = "cubic-bezier:";
  const std::string bad = "--ease: '" + e + "' is not linear, ease, in, out, in-out or cubic-bezier:X1,Y1,X2,Y2";
  if (e.compare(0, prefix.size(), prefix) != 0) throw usage_error(bad);
  const auto list = parse_list(e.substr(prefix.size()), read_double);
  if (!list) throw usage_error(bad);
  const std::vector<double>& v = *list;
  for (const double x : v)
    if (!std::isfinite(x)) throw usage_error(bad);
  if (v.size() != 4) throw usage_error(bad);
  if (!(v[0] >= 0 && v[0] <= 1 && v[2] >= 0 && v[2] <= 1))
    throw usage_error("--ease: " + e + ": X1 and X2 must lie in [0, 1] (as in CSS), or time would run backwards");
  return easingd::cubic_bezier(v[0], v[1], v[2], v[3]);
}

/// --turns: one integer per segment.
std::vector<int> turns_of(const settings& s) {
  if (s.turns.empty()) return {};
  const std::vector<long> t = parse_integers(s.turns, "--turns");
  if (t.size() + 1 != s.inputs.size())
    throw usage_error("--turns: " + std::to_string(t.size()) + " values for " + std::to_string(s.inputs.size() - 1) +
                      " segments (give one per segment between consecutive poses)");
  std::vector<int> out;
  for (const long k : t) {
    if (std::abs(k) > 1000000) throw usage_error("--turns: " + std::to_string(k) + " turns is absurd");
    out.push_back(int(k));
  }
  return out;
}

/// The motion settings, from arguments that CLI11 cannot check alone.
plan_settings plan_settings_of(const settings& s) {
  if (s.frames < 2) throw usage_error("-n: need at least 2 frames (the start and the end), got " + std::to_string(s.frames));
  if (!(s.tolerance >= 0)) throw usage_error("--tolerance must be >= 0");
  if (s.interp == "smooth" && s.motion == "screw")
    throw usage_error("--motion screw applies to --interp linear; a smooth path turns about its pivot (decoupled)");
  plan_settings p;
  p.frames = s.frames;
  p.key_frames = key_frames_of(s);
  p.interp = s.interp == "smooth" ? posetween::path_kind::smooth : posetween::path_kind::linear;
  p.ends = s.ends == "natural" ? posetween::end_condition::natural : posetween::end_condition::chord;
  p.ease = ease_of(s.ease);
  p.turns = turns_of(s);
  p.motion = s.motion == "screw" ? posetween::motion::screw : posetween::motion::decoupled;
  p.tolerance = s.tolerance;
  if (s.pivot == "origin") p.pivot = vec3d(0);
  else if (s.pivot != "centroid") p.pivot = parse_point(s.pivot);
  return p;
}

output_spec output_spec_of(const settings& s) {
  if (!(s.fps > 0) || !std::isfinite(s.fps)) throw usage_error("--fps must be > 0");
  if (s.precision < 0 || s.precision > 17) throw usage_error("--precision takes 0 (shortest float) to 17 digits");
  const auto range = parse_range(s.frame_range, s.frames);
  output_spec o = make_output_spec(s.output);
  o.first = range.first;
  o.last = range.second;
  o.start_number = s.start_number;
  o.fps = s.fps;
  o.numbers = number_format{s.precision};
  o.threads = s.threads;
  o.show_progress = !s.quiet && !s.json;
  o.keep_obj_lines = s.parts != "whole";
  return o;
}

/// START's scene and parts, and every pose matched to START.
struct poses {
  scene start;
  std::vector<part> parts;
  std::vector<matched_pose> keys;
  std::vector<std::vector<scene_node>> nodes;  // of every pose after START (glTF)
};

/// Every input's scene, read at the same time when their readers allow it
/// (OBJ, PLY and glTF; OpenMesh's readers share state, so OFF and STL are
/// read one after the other). Errors come out in input order.
std::vector<std::future<scene>> read_all(const std::vector<std::string>& paths) {
  bool together = paths.size() > 1;
  std::uintmax_t bytes = 0;
  for (const auto& p : paths) {
    const auto f = format_of(p);
    together = together && f && (*f == mesh_format::ply || *f == mesh_format::obj || is_gltf(*f));
    std::error_code ec;
    const auto size = std::filesystem::file_size(p, ec);
    bytes += ec ? 0 : size;
  }
  // A reader holds its file's bytes and the mesh it makes: past 256 MB of
  // input, one at a time, so that the peak is one file's reading, not all.
  together = together && bytes <= (std::uintmax_t(256) << 20);
  std::vector<std::future<scene>> out;
  for (const auto& p : paths)
    out.push_back(std::async(together ? std::launch::async : std::launch::deferred, [p] { return read_scene(p); }));
  return out;
}

/// One pose of a single-body scene in START's vertex order (--match).
/// auto: by index when the poses list the same faces and the index fit is
/// rigid, else by geometry, and if that fails too, by index (whose error
/// then explains).
/// --match geometry's options: the tolerance in START's units, --symmetry.
geometry_options geometry_options_of(const settings& s, const scene& start) {
  geometry_options g;
  g.tolerance = s.tolerance * bbox_diagonal(start.geometry.positions);
  g.smallest = s.symmetry == "smallest";
  return g;
}

/// Matches by geometry through `match` (given the warnings and notes to
/// fill), then says them.
template <class F> matched_pose told(messages& say, F&& match) {
  std::vector<std::string> warnings, notes;
  matched_pose m = match(warnings, notes);
  for (const auto& w : warnings) say.warn(w);
  for (const auto& n : notes) say.info(n);
  return m;
}

matched_pose match_pose(const settings& s, const scene& start, scene&& pose, const std::string& path, messages& say) {
  const geometry_options g = geometry_options_of(s, start);
  auto by_geometry = [&] {
    return told(say, [&](auto& warnings, auto& notes) {
      return match_by_geometry(start, s.inputs[0], std::move(pose), path, g, warnings, notes);
    });
  };
  if (s.match == "geometry") return by_geometry();
  const mesh& a = start.geometry;
  const mesh& b = pose.geometry;
  if (s.match == "auto") {
    const bool same_faces = a.positions.size() == b.positions.size() && a.face_sizes == b.face_sizes &&
                            a.face_indices == b.face_indices;
    if (!same_faces || !(posetween::fit_rigid(a.positions, b.positions).rms <= g.tolerance)) {
      try {
        matched_pose m = by_geometry();
        say.info(path + ": vertices matched by geometry (its vertices, their order or its faces differ from " +
                 s.inputs[0] + "'s)");
        return m;
      } catch (const io_error&) {
        // fall through: the index match says what is wrong
      }
    }
  }
  return match_by_index(start, s.inputs[0], std::move(pose), path);
}

/// One pose of a scene of parts in START's vertex order: each part by
/// index, or by geometry (--match geometry; auto when the index match fails).
matched_pose match_scene_pose(const settings& s, const std::string& match, const scene_parts& a, const scene_parts& b,
                              const std::vector<std::size_t>& pairs, messages& say) {
  auto by_geometry = [&] {
    return told(say, [&](auto& warnings, auto& notes) {
      return match_parts_by_geometry(a, b, pairs, geometry_options_of(s, a.geometry), warnings, notes);
    });
  };
  if (match == "geometry") return by_geometry();
  if (match == "index") return match_parts(a, b, pairs);
  try {
    return match_parts(a, b, pairs);
  } catch (const io_error& index_error) {
    try {
      matched_pose m = by_geometry();
      say.info(b.path + ": the parts' vertices matched by geometry (their vertices, order or faces differ from " +
               a.path + "'s)");
      return m;
    } catch (const io_error&) {
      throw index_error;
    }
  }
}

poses read_poses(const settings& s, messages& say) {
  const parts_mode mode = s.parts == "whole" ? parts_mode::whole
                          : s.parts == "components" ? parts_mode::components : parts_mode::automatic;
  const part_matching how = s.match_parts == "name"      ? part_matching::name
                            : s.match_parts == "order"   ? part_matching::order
                            : s.match_parts == "nearest" ? part_matching::nearest : part_matching::automatic;
  poses out;
  std::string used;
  std::vector<std::future<scene>> reading = read_all(s.inputs);
  for (std::size_t i = 0; i < s.inputs.size(); ++i) {
    scene pose = reading[i].get();
    for (const auto& w : pose.warnings) say.warn(s.inputs[i] + ": " + w);
    if (i > 0) out.nodes.push_back(pose.nodes);
    const std::string stem = std::filesystem::path(s.inputs[i]).stem().string();
    if (i == 0) {
      out.start = std::move(pose);
      out.parts = parts_of(out.start, mode, stem);
      // From here the parts are out.parts; START's own go (a whole part is
      // two index lists as long as the mesh: 120 MB at 10M vertices).
      std::vector<part>().swap(out.start.parts);
      out.keys.push_back(match_start(out.start, s.inputs[0]));
    } else if (out.parts.size() == 1 && mode != parts_mode::components) {
      out.keys.push_back(match_pose(s, out.start, std::move(pose), s.inputs[i], say));
    } else {
      const std::vector<part> parts = parts_of(pose, mode, stem);
      const double tolerance = s.tolerance * bbox_diagonal(out.start.geometry.positions);
      const scene_parts a{out.start, out.parts, s.inputs[0]}, b{pose, parts, s.inputs[i]};
      if (s.match == "geometry" && how == part_matching::nearest)
        throw usage_error("--match-parts nearest pairs parts by their vertices in order; with --match geometry, "
                          "pair them by name or order");
      const std::vector<std::size_t> pairs = pair_parts(a, b, how, tolerance, used);
      // nearest has paired the parts by their vertices in order: by index.
      out.keys.push_back(match_scene_pose(s, how == part_matching::nearest ? "index" : s.match, a, b, pairs, say));
    }
  }
  if (out.parts.size() > 1)
    say.info(std::to_string(out.parts.size()) + " parts" +
             (s.inputs.size() > 1 && !used.empty() ? ", matched by " + used : s.match_parts == "auto" ? "" : ", matched by " + s.match_parts));
  return out;
}

nlohmann::json pose_json(const rigidd& x) {
  return {{"rotation", {x.rotation.x, x.rotation.y, x.rotation.z, x.rotation.w}},
          {"translation", {x.translation.x, x.translation.y, x.translation.z}}};
}

/// One line per key: the motion of the body, or a summary of the parts'.
void describe_fits(const motion_plan& plan, std::size_t vertices, const messages& say) {
  const auto& keys = plan.keys();
  for (std::size_t j = 1; j < keys.size(); ++j) {
    const std::string head = keys[0].path + " -> " + keys[j].path + ": ";
    if (plan.bodies().size() > 1 || plan.parts().size() > 1) {
      double worst = 0;
      std::size_t still = 0;
      for (std::size_t p = 0; p < plan.parts().size(); ++p) worst = std::max(worst, plan.part_fit(p, j).rms);
      for (const body& b : plan.bodies()) still += b.still ? 1 : 0;
      const std::string how = plan.by_hierarchy()
                                  ? " moved through their node hierarchy, "
                                  : " in " + std::to_string(plan.bodies().size()) + " rigid bodies, ";
      say.info(head + std::to_string(plan.parts().size()) + " parts (" + std::to_string(vertices) + " vertices)" + how +
               std::to_string(still) + " still; largest part rms " + fmt(worst, 3) + " (tolerance " +
               fmt(plan.tolerance(), 3) + ")");
      continue;
    }
    const auto& fit = plan.bodies()[0].keys[j].fit;
    const rigidd& x = fit.transform;
    const auto axis = x.rotation.axis();
    say.info(head + std::to_string(vertices) + " vertices, rotation " + fmt(x.rotation.angle() * 180 / M_PI, 5) +
             " deg about (" + fmt(axis.x, 4) + ", " + fmt(axis.y, 4) + ", " + fmt(axis.z, 4) + "), translation (" +
             fmt(x.translation.x) + ", " + fmt(x.translation.y) + ", " + fmt(x.translation.z) + "), rms " +
             fmt(fit.rms, 3) + " (tolerance " + fmt(plan.tolerance(), 3) + ")");
  }
}

/// The fit figures of the report: the worst over the parts and keys (with
/// two poses of one body, END's fit).
void report_fit(const motion_plan& plan, nlohmann::json& report) {
  double rms = 0, max_error = 0, uniqueness = std::numeric_limits<double>::infinity();
  int rank = 3;
  for (std::size_t p = 0; p < plan.parts().size(); ++p)
    for (std::size_t j = 1; j < plan.keys().size(); ++j) {
      const auto& fit = plan.part_fit(p, j);
      rms = std::max(rms, fit.rms);
      max_error = std::max(max_error, fit.max_error);
      rank = std::min(rank, fit.rank);
      uniqueness = std::min(uniqueness, fit.uniqueness);
    }
  report["rms"] = rms;
  report["max_error"] = max_error;
  report["rank"] = rank;
  report["uniqueness"] = uniqueness;
  report["tolerance"] = plan.tolerance();
  report["bbox_diagonal"] = plan.diagonal();
}

/// Per part: its size, its own fit at every key, and its rigid body.
nlohmann::json parts_json(const motion_plan& plan) {
  nlohmann::json parts = nlohmann::json::array();
  for (std::size_t p = 0; p < plan.parts().size(); ++p) {
    double rms = 0, max_error = 0;
    nlohmann::json keys = nlohmann::json::array();
    for (std::size_t j = 0; j < plan.keys().size(); ++j) {
      const auto& fit = plan.part_fit(p, j);
      rms = std::max(rms, fit.rms);
      max_error = std::max(max_error, fit.max_error);
      nlohmann::json k = pose_json(fit.transform);
      k["rms"] = fit.rms;
      keys.push_back(k);
    }
    nlohmann::json part = pose_json(plan.part_fit(p, plan.keys().size() - 1).transform);
    part["name"] = plan.parts()[p].name;
    part["vertices"] = plan.parts()[p].vertices.size();
    part["rms"] = rms;
    part["max_error"] = max_error;
    part["body"] = plan.body_of(p);
    part["keys"] = keys;
    parts.push_back(part);
  }
  return parts;
}

void report_run(const settings& s, const motion_plan& plan, const output_spec& spec,
                const std::vector<std::string>& finals, nlohmann::json& report) {
  const body& first = plan.bodies()[0];
  const auto& fit = first.keys.back().fit;
  bool degenerate = false;
  for (std::size_t p = 0; p < plan.parts().size(); ++p)
    for (std::size_t j = 1; j < plan.keys().size(); ++j)
      degenerate = degenerate || plan.part_fit(p, j).status == posetween::fit_status::degenerate;
  report["status"] = degenerate ? "degenerate" : "ok";
  report["transform"] = pose_json(fit.transform);
  report["frames"] = s.frames;
  report["frame_range"] = {spec.first, spec.last};
  report["motion"] = s.motion;
  report["interp"] = s.interp;
  report["ease"] = s.ease;
  report["pivot"] = {first.pivot.x, first.pivot.y, first.pivot.z};
  report["outputs"] = finals;
  nlohmann::json keys = nlohmann::json::array();
  for (std::size_t j = 0; j < plan.keys().size(); ++j) {
    double rms = 0;
    for (std::size_t p = 0; p < plan.parts().size(); ++p) rms = std::max(rms, plan.part_fit(p, j).rms);
    nlohmann::json k = pose_json(first.keys[j].fit.transform);
    k["file"] = plan.keys()[j].path;
    k["frame"] = plan.keys()[j].frame;
    k["rms"] = rms;
    keys.push_back(k);
  }
  report["keys"] = keys;
  report["parts"] = parts_json(plan);
  report["bodies"] = plan.bodies().size();
}

int run(const settings& s, nlohmann::json& report, messages& say) {
  const plan_settings motion = plan_settings_of(s);
  const output_spec spec = output_spec_of(s);

  using clock = std::chrono::steady_clock;
  const auto seconds = [](clock::time_point a, clock::time_point b) { return std::chrono::duration<double>(b - a).count(); };
  const auto t0 = clock::now();
  poses in = read_poses(s, say);
  const scene& start = in.start;
  const auto t1 = clock::now();

  plan_settings how = motion;
  if (s.parts == "auto") how.hierarchy = shared_hierarchy(start.nodes, in.nodes);
  std::vector<std::string> warnings;
  const motion_plan plan(start.geometry, std::move(in.parts), std::move(in.keys), how, warnings);
  report_fit(plan, report);
  plan.check_rigidity();
  for (const auto& w : warnings) say.warn(w);
  describe_fits(plan, start.geometry.positions.size(), say);
  const auto t2 = clock::now();

  const std::vector<std::string> finals = output_paths(spec);
  output_set outputs(s.inputs);
  try {
    outputs.plan(finals);
  } catch (const std::invalid_argument& e) {
    throw usage_error(e.what());
  }
  if (interrupt_flag()) throw interrupted_error("interrupted");
  write_frames(plan, start, s.inputs[0], spec, outputs, interrupt_flag());
  outputs.commit();
  const auto t3 = clock::now();

  report_run(s, plan, spec, finals, report);
  report["seconds"] = {{"read", seconds(t0, t1)}, {"plan", seconds(t1, t2)}, {"write", seconds(t2, t3)}};
  const long count = spec.last - spec.first + 1;
  if (!spec.pattern)
    say.info("wrote " + s.output + ": " + std::to_string(count) + " keys at " + fmt(s.fps) + " fps");
  else
    say.info("wrote " + std::to_string(count) + " frames: " + finals.front() +
             (count > 1 ? " ... " + finals.back() : std::string()));
  return 0;
}

void add_options(CLI::App& app, settings& s) {
  app.set_version_flag("--version", std::string("tween_cli (posetween) ") + posetween::version_string());
  app.add_option("poses", s.inputs,
                 "P0 P1 [P2 ...]: the same mesh in two or more key poses (OBJ, OFF, PLY, STL, glTF, GLB)")
      ->required()
      ->expected(2, -1);
  app.add_option("-n,--frames", s.frames, "number of frames N >= 2; frame k is at t = k / (N - 1)")->required();
  app.add_option("-o,--output", s.output,
                 "frames/frame_%04d.obj (also .ply .off .stl .glb): one file per frame;\n"
                 "anim.glb or anim.gltf: one animated glTF")
      ->required();
  app.add_option("--motion", s.motion, "decoupled: the pivot moves straight while the mesh turns about it;\n"
                                       "screw: rotation about one fixed axis plus a slide along it")
      ->check(CLI::IsMember({"decoupled", "screw"}))
      ->capture_default_str();
  app.add_option("--pivot", s.pivot, "centroid (mean of the start vertices), origin, or X,Y,Z")->capture_default_str();
  app.add_option("--tolerance", s.tolerance, "largest rms of the fit, relative to the bounding-box diagonal")
      ->capture_default_str();
  app.add_option("--fps", s.fps, "frames per second of the animated glTF (frame k at k / fps s)")->capture_default_str();
  app.add_option("--start-number", s.start_number, "number of frame 0 in file names (as in ffmpeg)")->capture_default_str();
  app.add_option("--frame-range", s.frame_range, "A:B: write only frames A to B (same t and numbers as a full run)");
  app.add_option("--precision", s.precision, "digits in text formats; 0: shortest text exact in float")
      ->capture_default_str();
  app.add_option("--threads", s.threads, "frame writers (default: one per core)");
  app.add_option("--interp", s.interp, "linear: each segment as two poses would move;\n"
                                       "smooth: a C2 path through every key (no jerk at the middle keys)")
      ->check(CLI::IsMember({"linear", "smooth"}))
      ->capture_default_str();
  app.add_option("--key-frames", s.key_frames, "F0,F1,...: the frame of each key pose, 0 first, N-1 last\n"
                                               "(default: evenly spaced)");
  app.add_option("--ease", s.ease, "time warp of every segment: linear, ease, in, out, in-out\n"
                                   "or cubic-bezier:X1,Y1,X2,Y2 (as in CSS)")
      ->capture_default_str();
  app.add_option("--turns", s.turns, "K1,K2,...: extra full turns per segment (-1: the long way round)");
  app.add_option("--parts", s.parts, "what moves on its own: auto (the file's parts: glTF mesh nodes, OBJ\n"
                                     "objects or groups), whole (one body), components (connected faces)")
      ->check(CLI::IsMember({"auto", "whole", "components"}))
      ->capture_default_str();
  app.add_option("--match-parts", s.match_parts, "how parts pair across poses: auto (name if the names agree, else\n"
                                                 "order), name, order, nearest (least travel among same shapes)")
      ->check(CLI::IsMember({"auto", "name", "order", "nearest"}))
      ->capture_default_str();
  app.add_option("--match", s.match, "vertex correspondence: auto (index if it fits, else geometry), index\n"
                                     "(same order), geometry (found from the shapes, same vertex set)")
      ->check(CLI::IsMember({"index", "geometry", "auto"}))
      ->capture_default_str();
  app.add_option("--symmetry", s.symmetry, "a symmetric shape under --match geometry: error (default) or\n"
                                           "smallest (the symmetry that turns least, with a warning)")
      ->check(CLI::IsMember({"error", "smallest"}))
      ->capture_default_str();
  app.add_option("--end-condition", s.ends, "smooth paths at the first and last key: chord (scipy's) or natural")
      ->check(CLI::IsMember({"chord", "natural"}))
      ->capture_default_str();
  app.add_flag("--json", s.json, "print a JSON report on stdout");
  app.add_flag("-q,--quiet", s.quiet, "no messages except warnings and errors");
}

/// Runs the stages and reports: messages, the JSON report, the exit code.
int run_and_report(const settings& s) {
  messages say;
  say.quiet = s.quiet;
  nlohmann::json report;
  int code = 0;
  std::string error;
  try {
    code = run(s, report, say);
  } catch (const usage_error& e) {
    std::cerr << "tween_cli: usage: " << e.what() << "\n(run tween_cli --help for the options)\n";
    error = e.what();
    code = 2;
  } catch (const interrupted_error&) {
    error = "interrupted by " + signal_name(interrupt_signal());
    std::cerr << "tween_cli: " << error << "; nothing was written\n";
    code = 128 + interrupt_signal();
  } catch (const std::exception& e) {
    std::cerr << "tween_cli: error: " << e.what() << '\n';
    error = e.what();
    code = 1;
  }
  if (s.json) {
    report["warnings"] = say.warnings;
    if (code != 0) {
      report["status"] = "error";
      report["error"] = error;
    }
    std::cout << report.dump(2) << std::endl;
  }
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  ::omlog().disable();
  ::omout().disable();
  ::omerr().disable();
  std::signal(SIGXFSZ, SIG_IGN);  // a file-size limit becomes a write error we report
  watch_interrupts("tween_cli");  // before any thread: see interrupt.hpp

  settings s;
  CLI::App app{
      "Interpolates the rigid motion through two or more poses of the same mesh and writes\n"
      "it as a sequence of frames or as one animated glTF.\n\n"
      "  tween_cli start.obj end.obj -n 30 -o frames/frame_%04d.obj\n"
      "  tween_cli start.ply end.ply -n 48 -o anim.glb --fps 24\n"
      "  tween_cli a.obj b.obj c.obj -n 90 -o anim.glb --interp smooth --key-frames 0,30,89\n",
      "tween_cli"};
  add_options(app, s);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    app.exit(e);
    return 0;
  } catch (const CLI::ParseError& e) {
    std::cerr << "tween_cli: usage: " << e.what() << "\n(run tween_cli --help for the options)\n";
    return 2;
  }
  return run_and_report(s);
}
