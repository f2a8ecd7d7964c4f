// tween_cli's options (CLI11) into a job: the one parser of the options'
// text, shared by tween_cli and the C ABI (command_line.hpp).

#include <posetween/scene/command_line.hpp>

#include <sstream>

#include <CLI/CLI.hpp>

#include <posetween/scene/errors.hpp>
#include <posetween/scene/options.hpp>
#include <posetween/version.hpp>

namespace posetween::scene {
namespace {

/// The options that CLI11 cannot type alone, as text; parse_* types them
/// (and names the option in its message).
struct text_options {
  std::string motion = "decoupled", pivot = "centroid", frame_range, interp = "linear", ends = "chord";
  std::string key_frames, ease = "linear", turns, parts = "auto", match_parts = "auto", match = "auto";
  std::string symmetry = "error", schedule = "together", order = "distance";
  double clearance = 1e-3;
};

void type_motion(const text_options& s, motion_settings& m) {
  m.motion = parse_motion(s.motion);
  m.interp = parse_interp(s.interp);
  m.ends = parse_end_condition(s.ends);
  m.key_frames = parse_integers(s.key_frames, "--key-frames");
  m.ease = parse_ease(s.ease);
  m.turns = parse_integers(s.turns, "--turns");
  m.pivot = parse_pivot(s.pivot);
  m.schedule = parse_schedule(s.schedule);
  m.schedule.order = s.order;
  m.schedule.clearance = s.clearance;
}

void type_matching(const text_options& s, matching_settings& m) {
  m.parts = parse_parts(s.parts);
  m.match_parts = parse_match_parts(s.match_parts);
  m.match = parse_match(s.match);
  m.symmetry = parse_symmetry(s.symmetry);
}

void add_motion_options(CLI::App& app, text_options& s, motion_settings& m) {
  app.add_option("--motion", s.motion, "decoupled: the pivot moves straight while the mesh turns about it;\n"
                                       "screw: rotation about one fixed axis plus a slide along it")
      ->capture_default_str();
  app.add_option("--pivot", s.pivot, "centroid (mean of the start vertices), origin, or X,Y,Z")->capture_default_str();
  app.add_option("--tolerance", m.tolerance, "largest rms of the fit, relative to the bounding-box diagonal")
      ->capture_default_str();
  app.add_option("--interp", s.interp, "linear: each segment as two poses would move;\n"
                                       "smooth: a C2 path through every key (no jerk at the middle keys)")
      ->capture_default_str();
  app.add_option("--key-frames", s.key_frames, "F0,F1,...: the frame of each key pose, 0 first, N-1 last\n"
                                               "(default: evenly spaced)");
  app.add_option("--ease", s.ease, "time warp of every segment: linear, ease, in, out, in-out\n"
                                   "or cubic-bezier:X1,Y1,X2,Y2 (as in CSS)")->capture_default_str();
  app.add_option("--turns", s.turns, "K1,K2,...: extra full turns per segment (-1: the long way round)");
  app.add_option("--schedule", s.schedule, "when each part moves: together (all at once), stagger:D (each part D\n"
                                           "frames after the one before; Ds: seconds at --fps), collision-free\n"
                                           "(timed and led out so that no two parts touch; :strict: parts that\n"
                                           "cannot be freed are an error)")
      ->capture_default_str();
  app.add_option("--order", s.order, "the parts' order for --schedule: distance (farthest from the centre\n"
                                     "first), size (smallest first), name, or a file of part names, one a line")
      ->capture_default_str();
  app.add_option("--clearance", s.clearance, "--schedule collision-free: parts closer than this (relative to the\n"
                                             "bounding-box diagonal) touch; contact in a key pose is allowed")
      ->capture_default_str();
}

void add_matching_options(CLI::App& app, text_options& s) {
  app.add_option("--parts", s.parts, "what moves on its own: auto (the file's parts: glTF mesh nodes, OBJ\n"
                                     "objects or groups), whole (one body), components (connected faces)")
      ->capture_default_str();
  app.add_option("--match-parts", s.match_parts, "how parts pair across poses: auto (name if the names agree, else\n"
                                                 "order), name, order, nearest (least travel among same shapes)")
      ->capture_default_str();
  app.add_option("--match", s.match, "vertex correspondence: auto (index if it fits, else geometry), index\n"
                                     "(same order), geometry (found from the shapes, same vertex set)")
      ->capture_default_str();
  app.add_option("--symmetry", s.symmetry, "a symmetric shape under --match geometry: error (default) or\n"
                                           "smallest (the symmetry that turns least, with a warning)")
      ->capture_default_str();
  app.add_option("--end-condition", s.ends, "smooth paths at the first and last key: chord (scipy's) or natural")
      ->capture_default_str();
}

void add_job_options(CLI::App& app, text_options& s, command_line& c) {
  job& j = c.j;
  app.set_version_flag("--version", std::string("tween_cli (posetween) ") + posetween::version_string());
  app.add_option("poses", j.inputs, "P0 P1 [P2 ...]: the same mesh in two or more key poses (OBJ, OFF, PLY, STL, glTF, GLB)")
      ->required()
      ->expected(2, -1);
  app.add_option("-n,--frames", j.frames, "number of frames N >= 2; frame k is at t = k / (N - 1)")->required();
  app.add_option("-o,--output", j.output, "frames/frame_%04d.obj (also .ply .off .stl .glb): one file per frame;\n"
                                          "anim.glb or anim.gltf: one animated glTF;\n"
                                          "anim.html: that GLB in a page that plays it (t slider, offline)")
      ->required();
  add_motion_options(app, s, j);
  app.add_option("--fps", j.fps, "frames per second of the animated glTF (frame k at k / fps s)")->capture_default_str();
  app.add_option("--start-number", j.start_number, "number of frame 0 in file names (as in ffmpeg)")->capture_default_str();
  app.add_option("--frame-range", s.frame_range, "A:B: write only frames A to B (same t and numbers as a full run)");
  app.add_option("--precision", j.precision, "digits in text formats; 0: shortest text exact in float")
      ->capture_default_str();
  app.add_option("--threads", j.threads, "frame writers (default: one per core)");
  add_matching_options(app, s);
  app.add_flag("--json", c.json, "print a JSON report on stdout");
  app.add_flag("-q,--quiet", c.quiet, "no messages except warnings and errors");
}

const char* const description =
    "Interpolates the rigid motion through two or more poses of the same mesh and writes\n"
    "it as a sequence of frames, as one animated glTF or as a page that plays it.\n\n"
    "  tween_cli start.obj end.obj -n 30 -o frames/frame_%04d.obj\n"
    "  tween_cli start.ply end.ply -n 48 -o anim.glb --fps 24\n"
    "  tween_cli start.glb end.glb -n 60 -o anim.html   (open it in any browser)\n"
    "  tween_cli a.obj b.obj c.obj -n 90 -o anim.glb --interp smooth --key-frames 0,30,89\n";

/// CLI11 parses the arguments as given (its vector form takes them last
/// first; its argv form would read the process's own command line on
/// Windows). Its ParseErrors become usage_error; --help and --version give
/// their text.
bool parse_into(CLI::App& app, const std::vector<std::string>& args, std::string* exit_text) {
  std::vector<std::string> reversed(args.rbegin(), args.rend());
  app.allow_windows_style_options(false);  // CLI11's default on Windows: /path would be an option there
  try {
    app.parse(reversed);
  } catch (const CLI::Success& e) {
    if (!exit_text) throw usage_error(e.what());
    std::ostringstream out, err;
    app.exit(e, out, err);
    *exit_text = out.str() + err.str();
    return false;
  } catch (const CLI::ParseError& e) {
    throw usage_error(e.what());
  }
  return true;
}

}  // namespace

command_line parse_command_line(const std::vector<std::string>& args) {
  command_line c;
  text_options s;
  CLI::App app{description, "tween_cli"};
  add_job_options(app, s, c);
  if (!parse_into(app, args, &c.exit_text)) return c;
  type_motion(s, c.j);
  c.j.schedule.fps = c.j.fps;
  c.j.frame_range = parse_frame_range(s.frame_range);
  type_matching(s, c.j);
  return c;
}

std::pair<motion_settings, matching_settings> parse_plan_options(const std::vector<std::string>& args) {
  std::pair<motion_settings, matching_settings> out;
  out.first.frames = 2;
  text_options s;
  CLI::App app{"the plan's options", "plan"};
  app.set_help_flag();
  app.add_option("-n,--frames", out.first.frames, "number of frames N >= 2");
  double fps = 24;
  app.add_option("--fps", fps, "frames per second (for --schedule stagger:Ds)");
  add_motion_options(app, s, out.first);
  add_matching_options(app, s);
  parse_into(app, args, nullptr);
  type_motion(s, out.first);
  out.first.schedule.fps = fps;
  type_matching(s, out.second);
  return out;
}

}  // namespace posetween::scene
