// tween_cli: the rigid motion between poses of one mesh, as frames or as
// one animated glTF. All maths comes from the posetween headers; this file
// parses arguments, checks inputs, and drives the readers and writers.
//
//   tween_cli START END -n FRAMES -o OUTPUT [options]
//
// Exit status: 0 success, 1 failure (input, rigidity, writing), 2 usage.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <OpenMesh/Core/System/omstream.hh>
#include <nlohmann/json.hpp>

#include <posetween/posetween.hpp>

#include "gltf_io.hpp"
#include "mesh_io.hpp"
#include "output_files.hpp"

namespace {

using namespace tween;
using posetween::quatd;
using posetween::rigidd;

/// A usage error: wrong or conflicting arguments (exit 2).
struct usage_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};
/// A failure that is not about one file (exit 1).
struct run_error : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::atomic<bool> interrupted{false};
extern "C" void on_signal(int) { interrupted = true; }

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
};

/// Human messages on stderr; warnings are also kept for the JSON report.
struct messages {
  bool quiet = false;
  std::vector<std::string> warnings;
  void info(const std::string& s) const {
    if (!quiet) std::cerr << "tween_cli: " << s << '\n';
  }
  void warn(const std::string& s) {
    std::cerr << "tween_cli: warning: " << s << '\n';
    warnings.push_back(s);
  }
};

std::string fmt(double v, int digits = 6) {
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

posetween::vec3<double> parse_point(const std::string& s) {
  std::vector<double> v;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      std::size_t used = 0;
      v.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw usage_error("--pivot: '" + s + "' is not centroid, origin or X,Y,Z");
    }
  }
  if (v.size() != 3 || !std::isfinite(v[0]) || !std::isfinite(v[1]) || !std::isfinite(v[2]))
    throw usage_error("--pivot: '" + s + "' is not centroid, origin or X,Y,Z");
  return {v[0], v[1], v[2]};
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

/// The motion from the first pose to the others: for now one segment, from
/// pose 0 to pose 1. The fit's residual rides with the body: with
/// d = X^-1(end) - start at each vertex (the end pose pulled back into the
/// start's frame), frame t is X(t)(p + t d) = R(t)(p - c + t d) + X(t)(c).
/// Frame 0 is the start and the last frame the end, exactly, even for noisy
/// input; and an animated glTF reproduces every frame with one morph target
/// d whose weight is t.
struct timeline {
  const mesh& start;
  const mesh& end;
  rigidd transform;
  posetween::motion kind;
  vec3d pivot;
  std::vector<vec3d> local;     // p - pivot
  std::vector<vec3d> residual;  // d = X^-1(end) - start, in the start's frame
  double largest_residual = 0;

  timeline(const mesh& s, const mesh& e, const rigidd& x, posetween::motion m, const vec3d& c)
      : start(s), end(e), transform(x), kind(m), pivot(c) {
    local.resize(s.positions.size());
    residual.resize(s.positions.size());
    const posetween::mat3<double> rt = glm::transpose(x.rotation.matrix());
    const vec3d xc = x.apply(c);
    for (std::size_t i = 0; i < local.size(); ++i) {
      local[i] = s.positions[i] - c;
      residual[i] = rt * (e.positions[i] - xc) - local[i];
      largest_residual = std::max(largest_residual, posetween::detail::norm(residual[i]));
    }
  }

  rigidd pose(double t) const { return posetween::interpolate(rigidd::identity(), transform, t, kind, pivot); }

  void frame(double t, std::vector<vec3d>& pos, std::vector<vec3d>& nrm) const {
    if (t == 0 || t == 1) {
      const mesh& m = t == 0 ? start : end;
      pos = m.positions;
      if (!start.normals.empty()) {
        if (m.normals.size() == start.normals.size()) {
          nrm = m.normals;
        } else {
          const auto r = transform.rotation.matrix();
          nrm.resize(start.normals.size());
          for (std::size_t i = 0; i < nrm.size(); ++i) nrm[i] = r * start.normals[i];
        }
      }
      return;
    }
    const rigidd x = pose(t);
    const posetween::mat3<double> r = x.rotation.matrix();
    const vec3d center = x.apply(pivot);
    pos.resize(local.size());
    for (std::size_t i = 0; i < local.size(); ++i) pos[i] = r * (local[i] + residual[i] * t) + center;
    nrm.resize(start.normals.size());
    for (std::size_t i = 0; i < nrm.size(); ++i) nrm[i] = r * start.normals[i];
  }
};

double bbox_diagonal(const std::vector<vec3d>& p) {
  vec3d lo(std::numeric_limits<double>::infinity()), hi(-std::numeric_limits<double>::infinity());
  for (const auto& v : p) {
    lo = glm::min(lo, v);
    hi = glm::max(hi, v);
  }
  return posetween::detail::norm(hi - lo);
}

void check_same_mesh(const mesh& a, const std::string& pa, const mesh& b, const std::string& pb) {
  if (a.positions.size() != b.positions.size())
    throw io_error(pb + ": has " + std::to_string(b.positions.size()) + " vertices, " + pa + " has " +
                   std::to_string(a.positions.size()) + ": the poses must be the same mesh");
  if (a.face_sizes != b.face_sizes || a.face_indices != b.face_indices) {
    std::size_t f = 0, k = 0;
    for (; f < std::min(a.face_sizes.size(), b.face_sizes.size()); ++f) {
      if (a.face_sizes[f] != b.face_sizes[f] ||
          !std::equal(a.face_indices.begin() + long(k), a.face_indices.begin() + long(k + a.face_sizes[f]),
                      b.face_indices.begin() + long(k)))
        break;
      k += a.face_sizes[f];
    }
    throw io_error(pb + ": its faces differ from " + pa + "'s (" + std::to_string(b.face_sizes.size()) + " vs " +
                   std::to_string(a.face_sizes.size()) + " faces, first difference at face " + std::to_string(f) +
                   "): the poses must be the same mesh");
  }
}

class progress {
 public:
  progress(bool on, long total) : on_(on && ::isatty(2)), total_(total), begin_(clock::now()) {}
  void update(long done) {
    if (!on_) return;
    const auto now = clock::now();
    if (now - begin_ < std::chrono::milliseconds(500) && done < total_) return;  // short jobs stay quiet
    if (now - last_ < std::chrono::milliseconds(100) && done < total_) return;
    last_ = now;
    const int width = 30, filled = int(width * done / std::max(1L, total_));
    std::fprintf(stderr, "\rtween_cli: [%s%s] %ld/%ld frames", std::string(std::size_t(filled), '#').c_str(),
                 std::string(std::size_t(width - filled), ' ').c_str(), done, total_);
    shown_ = true;
  }
  ~progress() {
    if (shown_) std::fputc('\n', stderr);
  }

 private:
  using clock = std::chrono::steady_clock;
  bool on_;
  long total_;
  clock::time_point begin_, last_;
  bool shown_ = false;
};

int run(const settings& s, nlohmann::json& report, messages& say) {
  // --- arguments that CLI11 cannot check alone
  if (s.inputs.size() > 2)
    throw usage_error("got " + std::to_string(s.inputs.size()) +
                      " poses; this version interpolates between exactly 2 (START END)");
  if (s.frames < 2) throw usage_error("-n: need at least 2 frames (the start and the end), got " + std::to_string(s.frames));
  if (!(s.tolerance >= 0)) throw usage_error("--tolerance must be >= 0");
  if (!(s.fps > 0) || !std::isfinite(s.fps)) throw usage_error("--fps must be > 0");
  if (s.precision < 0 || s.precision > 17) throw usage_error("--precision takes 0 (shortest float) to 17 digits");
  const posetween::motion kind = s.motion == "screw" ? posetween::motion::screw : posetween::motion::decoupled;
  const auto range = parse_range(s.frame_range, s.frames);
  const auto out_format = format_of(s.output);
  std::optional<frame_pattern> pattern;
  try {
    pattern = parse_pattern(s.output);
  } catch (const std::invalid_argument& e) {
    throw usage_error(std::string("-o ") + e.what());
  }
  if (!out_format)
    throw usage_error("-o '" + s.output + "': unsupported output extension (use .obj .ply .off .stl .glb with a " +
                      "frame pattern such as frames/frame_%04d.obj, or anim.glb / anim.gltf)");
  const bool animated = !pattern;
  if (animated && *out_format != mesh_format::glb && *out_format != mesh_format::gltf)
    throw usage_error("-o '" + s.output + "': a " + name_of(*out_format) +
                      " output needs a frame pattern such as frames/frame_%04d" +
                      std::filesystem::path(s.output).extension().string() +
                      " (one file per frame); only .glb/.gltf hold a whole animation");
  vec3d pivot_point(0);
  const bool pivot_centroid = s.pivot == "centroid";
  if (!pivot_centroid && s.pivot != "origin") pivot_point = parse_point(s.pivot);

  // --- read and check the poses
  std::vector<mesh> poses;
  for (const auto& path : s.inputs) {
    poses.push_back(read_mesh(path));
    for (const auto& w : poses.back().warnings) say.warn(path + ": " + w);
  }
  check_same_mesh(poses[0], s.inputs[0], poses[1], s.inputs[1]);
  const mesh& start = poses[0];
  const mesh& end = poses[1];

  // --- solve
  const auto fit = posetween::fit_rigid(start.positions, end.positions);
  if (fit.status != posetween::fit_status::ok && fit.status != posetween::fit_status::degenerate)
    throw run_error(s.inputs[0] + " -> " + s.inputs[1] + ": cannot fit: " + posetween::to_string(fit.status));
  const double diagonal = bbox_diagonal(start.positions);
  const double tolerance = s.tolerance * diagonal;
  report["rms"] = fit.rms;
  report["max_error"] = fit.max_error;
  report["rank"] = fit.rank;
  report["uniqueness"] = fit.uniqueness;
  report["tolerance"] = tolerance;
  report["bbox_diagonal"] = diagonal;
  if (fit.rms > tolerance)
    throw run_error(s.inputs[1] + ": not a rigid motion of " + s.inputs[0] + ": rms " + fmt(fit.rms) +
                    " exceeds the tolerance " + fmt(tolerance) + " (" + fmt(s.tolerance) +
                    " of the bounding-box diagonal " + fmt(diagonal) +
                    "); the poses are different shapes or list their vertices in different orders (--tolerance to relax)");
  if (fit.status == posetween::fit_status::ok && fit.uniqueness < 1e-6)
    say.warn("the rotation is barely determined (uniqueness " + fmt(fit.uniqueness, 2) +
             "): the mesh is nearly collinear, so noise in the poses moves its roll about itself");
  if (fit.status == posetween::fit_status::degenerate)
    say.warn(fit.rank == 0 ? std::string("all vertices of the mesh coincide: its rotation is undetermined; "
                                         "moving it without turning")
                           : fit.rank == 1 ? std::string("the mesh is collinear: its roll about itself is "
                                                         "undetermined; using the smallest rotation that fits")
                                           : std::string("the end pose collapses to a point: its rotation is "
                                                         "undetermined"));

  if (pivot_centroid) {
    vec3d sum(0);
    for (const auto& p : start.positions) sum += p;
    pivot_point = sum / double(start.positions.size());
  }
  const rigidd& x = fit.transform;
  const timeline motion(start, end, x, kind, pivot_point);
  {
    const auto axis = x.rotation.axis();
    say.info(s.inputs[0] + " -> " + s.inputs[1] + ": " + std::to_string(start.positions.size()) +
             " vertices, rotation " + fmt(x.rotation.angle() * 180 / M_PI, 5) + " deg about (" + fmt(axis.x, 4) +
             ", " + fmt(axis.y, 4) + ", " + fmt(axis.z, 4) + "), translation (" + fmt(x.translation.x) + ", " +
             fmt(x.translation.y) + ", " + fmt(x.translation.z) + "), rms " + fmt(fit.rms, 3) + " (tolerance " +
             fmt(tolerance, 3) + ")");
  }

  // --- plan the outputs
  std::vector<std::string> finals;
  if (animated) {
    finals.push_back(s.output);
  } else {
    for (long k = range.first; k <= range.second; ++k) finals.push_back(pattern->path(k + s.start_number));
  }
  output_set outputs(s.inputs);
  try {
    outputs.plan(finals);
  } catch (const std::invalid_argument& e) {
    throw usage_error(e.what());
  }
  const number_format numbers{s.precision};
  const bool gltf_out = *out_format == mesh_format::glb || *out_format == mesh_format::gltf;
  const bool binary = *out_format == mesh_format::glb;
  const gltf_layout layout = gltf_out ? make_gltf_layout(start) : gltf_layout{};
  const long count = range.second - range.first + 1;
  auto t_of = [&](long k) { return k == s.frames - 1 ? 1.0 : double(k) / double(s.frames - 1); };

  if (animated) {
    node_keys keys;
    for (long k = range.first; k <= range.second; ++k) {
      const rigidd p = motion.pose(t_of(k));
      keys.times.push_back(double(k) / s.fps);
      keys.weights.push_back(t_of(k));
      keys.translations.push_back(p.apply(pivot_point));
      keys.rotations.push_back(p.rotation);
    }
    // A residual below float resolution needs no morph target.
    const bool morph = motion.largest_residual > 1e-7 * diagonal;
    std::string bytes;
    encode_gltf_animation(bytes, binary, layout, motion.local, start.normals,
                          morph ? motion.residual : std::vector<vec3d>{}, keys);
    if (interrupted) throw run_error("interrupted");
    outputs.write(0, bytes);
  } else {
    // Frames in parallel: each worker owns its buffers, so memory does not
    // grow with the number of frames.
    const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
    const unsigned workers = unsigned(std::min<long>(s.threads ? s.threads : hw, count));
    std::atomic<long> next{0}, done{0};
    std::atomic<bool> failed{false};
    std::mutex error_mutex;
    std::string error;
    auto work = [&]() {
      std::vector<vec3d> pos, nrm;
      std::string bytes;
      for (;;) {
        const long i = next++;
        if (i >= count || failed || interrupted) return;
        try {
          motion.frame(t_of(range.first + i), pos, nrm);
          if (gltf_out)
            encode_gltf_frame(bytes, binary, layout, pos, nrm);
          else
            encode_mesh(bytes, *out_format, start, pos, nrm, numbers);
          outputs.write(std::size_t(i), bytes);
          ++done;
        } catch (const std::exception& e) {
          std::lock_guard<std::mutex> lock(error_mutex);
          if (!failed) error = e.what();
          failed = true;
          return;
        }
      }
    };
    std::vector<std::thread> pool;
    for (unsigned w = 0; w < workers; ++w) pool.emplace_back(work);
    {
      progress bar(!s.quiet && !s.json, count);
      while (done < count && !failed && !interrupted) {
        bar.update(done);
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        if (next >= count + long(workers)) break;  // every worker has taken its last, empty turn
      }
      for (auto& t : pool) t.join();
      bar.update(done);
    }
    if (failed) throw io_error(error);
    if (interrupted) throw run_error("interrupted; no frames were written");
  }
  outputs.commit();

  report["status"] = posetween::to_string(fit.status);
  const auto& q = x.rotation;
  report["transform"] = {{"rotation", {q.x, q.y, q.z, q.w}},
                         {"translation", {x.translation.x, x.translation.y, x.translation.z}}};
  report["frames"] = s.frames;
  report["frame_range"] = {range.first, range.second};
  report["motion"] = s.motion;
  report["pivot"] = {pivot_point.x, pivot_point.y, pivot_point.z};
  report["outputs"] = finals;
  if (animated)
    say.info("wrote " + s.output + ": " + std::to_string(count) + " keys at " + fmt(s.fps) + " fps");
  else
    say.info("wrote " + std::to_string(count) + " frames: " + finals.front() +
             (count > 1 ? " ... " + finals.back() : std::string()));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  ::omlog().disable();
  ::omout().disable();
  ::omerr().disable();
  std::signal(SIGXFSZ, SIG_IGN);  // a file-size limit becomes a write error we report
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);

  settings s;
  CLI::App app{
      "Interpolates the rigid motion between two poses of the same mesh and writes it as a\n"
      "sequence of frames or as one animated glTF.\n\n"
      "  tween_cli start.obj end.obj -n 30 -o frames/frame_%04d.obj\n"
      "  tween_cli start.ply end.ply -n 48 -o anim.glb --fps 24\n",
      "tween_cli"};
  app.set_version_flag("--version", std::string("tween_cli (posetween) ") + posetween::version_string());
  app.add_option("poses", s.inputs, "START END: the same mesh in two poses (OBJ, OFF, PLY, STL, glTF, GLB)")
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
  app.add_flag("--json", s.json, "print a JSON report on stdout");
  app.add_flag("-q,--quiet", s.quiet, "no messages except warnings and errors");
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    app.exit(e);
    return 0;
  } catch (const CLI::ParseError& e) {
    std::cerr << "tween_cli: usage: " << e.what() << "\n(run tween_cli --help for the options)\n";
    return 2;
  }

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
