// tween_cli: the rigid motion between poses of one mesh, as frames or as
// one animated glTF. The driver only: the command line into a
// posetween::scene::job, run(), its messages, the JSON report and the exit
// status. The job itself (reading, matching, the motion plan, writing)
// is the scene library's (scene/).
//
//   tween_cli P0 P1 [P2 ...] -n FRAMES -o OUTPUT [options]
//
// Exit status: 0 success, 1 failure (input, rigidity, writing), 2 usage,
// 130/143 when interrupted by SIGINT/SIGTERM.

#include <csignal>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <posetween/scene/interrupts.hpp>
#include <posetween/scene/job.hpp>
#include <posetween/scene/options.hpp>
#include <posetween/version.hpp>

#include "progress_bar.hpp"

namespace {

namespace ps = posetween::scene;

/// The options as typed; the ones CLI11 cannot type alone are text.
struct settings {
  ps::job job;
  std::string motion = "decoupled", pivot = "centroid", frame_range, interp = "linear", ends = "chord";
  std::string key_frames, ease = "linear", turns, parts = "auto", match_parts = "auto", match = "auto";
  std::string symmetry = "error";
  bool json = false, quiet = false;
};

/// The text options into the job's typed values.
ps::job job_of(const settings& s) {
  ps::job j = s.job;
  j.motion = ps::parse_motion(s.motion);
  j.interp = ps::parse_interp(s.interp);
  j.ends = ps::parse_end_condition(s.ends);
  j.key_frames = ps::parse_integers(s.key_frames, "--key-frames");
  j.ease = ps::parse_ease(s.ease);
  j.turns = ps::parse_integers(s.turns, "--turns");
  j.pivot = ps::parse_pivot(s.pivot);
  j.frame_range = ps::parse_frame_range(s.frame_range);
  j.parts = ps::parse_parts(s.parts);
  j.match_parts = ps::parse_match_parts(s.match_parts);
  j.match = ps::parse_match(s.match);
  j.symmetry = ps::parse_symmetry(s.symmetry);
  return j;
}

void add_options(CLI::App& app, settings& s) {
  ps::job& j = s.job;
  app.set_version_flag("--version", std::string("tween_cli (posetween) ") + posetween::version_string());
  app.add_option("poses", j.inputs, "P0 P1 [P2 ...]: the same mesh in two or more key poses (OBJ, OFF, PLY, STL, glTF, GLB)")
      ->required()
      ->expected(2, -1);
  app.add_option("-n,--frames", j.frames, "number of frames N >= 2; frame k is at t = k / (N - 1)")->required();
  app.add_option("-o,--output", j.output, "frames/frame_%04d.obj (also .ply .off .stl .glb): one file per frame;\n"
                                          "anim.glb or anim.gltf: one animated glTF;\n"
                                          "anim.html: that GLB in a page that plays it (t slider, offline)")
      ->required();
  app.add_option("--motion", s.motion, "decoupled: the pivot moves straight while the mesh turns about it;\n"
                                       "screw: rotation about one fixed axis plus a slide along it")
      ->check(CLI::IsMember({"decoupled", "screw"}))->capture_default_str();
  app.add_option("--pivot", s.pivot, "centroid (mean of the start vertices), origin, or X,Y,Z")->capture_default_str();
  app.add_option("--tolerance", j.tolerance, "largest rms of the fit, relative to the bounding-box diagonal")
      ->capture_default_str();
  app.add_option("--fps", j.fps, "frames per second of the animated glTF (frame k at k / fps s)")->capture_default_str();
  app.add_option("--start-number", j.start_number, "number of frame 0 in file names (as in ffmpeg)")->capture_default_str();
  app.add_option("--frame-range", s.frame_range, "A:B: write only frames A to B (same t and numbers as a full run)");
  app.add_option("--precision", j.precision, "digits in text formats; 0: shortest text exact in float")
      ->capture_default_str();
  app.add_option("--threads", j.threads, "frame writers (default: one per core)");
  app.add_option("--interp", s.interp, "linear: each segment as two poses would move;\n"
                                       "smooth: a C2 path through every key (no jerk at the middle keys)")
      ->check(CLI::IsMember({"linear", "smooth"}))->capture_default_str();
  app.add_option("--key-frames", s.key_frames, "F0,F1,...: the frame of each key pose, 0 first, N-1 last\n"
                                               "(default: evenly spaced)");
  app.add_option("--ease", s.ease, "time warp of every segment: linear, ease, in, out, in-out\n"
                                   "or cubic-bezier:X1,Y1,X2,Y2 (as in CSS)")->capture_default_str();
  app.add_option("--turns", s.turns, "K1,K2,...: extra full turns per segment (-1: the long way round)");
  app.add_option("--parts", s.parts, "what moves on its own: auto (the file's parts: glTF mesh nodes, OBJ\n"
                                     "objects or groups), whole (one body), components (connected faces)")
      ->check(CLI::IsMember({"auto", "whole", "components"}))->capture_default_str();
  app.add_option("--match-parts", s.match_parts, "how parts pair across poses: auto (name if the names agree, else\n"
                                                 "order), name, order, nearest (least travel among same shapes)")
      ->check(CLI::IsMember({"auto", "name", "order", "nearest"}))->capture_default_str();
  app.add_option("--match", s.match, "vertex correspondence: auto (index if it fits, else geometry), index\n"
                                     "(same order), geometry (found from the shapes, same vertex set)")
      ->check(CLI::IsMember({"index", "geometry", "auto"}))->capture_default_str();
  app.add_option("--symmetry", s.symmetry, "a symmetric shape under --match geometry: error (default) or\n"
                                           "smallest (the symmetry that turns least, with a warning)")
      ->check(CLI::IsMember({"error", "smallest"}))->capture_default_str();
  app.add_option("--end-condition", s.ends, "smooth paths at the first and last key: chord (scipy's) or natural")
      ->check(CLI::IsMember({"chord", "natural"}))->capture_default_str();
  app.add_flag("--json", s.json, "print a JSON report on stdout");
  app.add_flag("-q,--quiet", s.quiet, "no messages except warnings and errors");
}

/// Runs the job and reports: messages, the JSON report, the exit code.
int run_and_report(const settings& s) {
  ps::report report;
  int code = 0;
  {
    tween_cli::progress_bar bar(!s.quiet && !s.json);
    ps::events e;
    e.info = [&](const std::string& m) {
      bar.finish();
      if (!s.quiet) std::cerr << "tween_cli: " << m << '\n';
    };
    e.warning = [&](const std::string& m) {
      bar.finish();
      std::cerr << "tween_cli: warning: " << m << '\n';
    };
    e.progress = [&bar](long done, long total) { bar.update(done, total); };
    e.cancelled = [] { return ps::interrupt_flag().load(); };
    try {
      ps::run(job_of(s), e, report);
    } catch (const ps::usage_error& x) {
      bar.finish();
      std::cerr << "tween_cli: usage: " << x.what() << "\n(run tween_cli --help for the options)\n";
      report.error = x.what();
      code = x.exit_status();
    } catch (const ps::interrupted_error&) {
      bar.finish();
      report.error = "interrupted by " + ps::signal_name(ps::interrupt_signal());
      std::cerr << "tween_cli: " << *report.error << "; nothing was written\n";
      code = 128 + ps::interrupt_signal();
    } catch (const std::exception& x) {
      bar.finish();
      std::cerr << "tween_cli: error: " << x.what() << '\n';
      report.error = x.what();
      code = 1;
    }
  }
  if (s.json) std::cout << report.to_json(2) << std::endl;
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  std::signal(SIGXFSZ, SIG_IGN);      // a file-size limit becomes a write error we report
  ps::watch_interrupts("tween_cli");  // before any thread: see interrupts.hpp

  settings s;
  CLI::App app{
      "Interpolates the rigid motion through two or more poses of the same mesh and writes\n"
      "it as a sequence of frames, as one animated glTF or as a page that plays it.\n\n"
      "  tween_cli start.obj end.obj -n 30 -o frames/frame_%04d.obj\n"
      "  tween_cli start.ply end.ply -n 48 -o anim.glb --fps 24\n"
      "  tween_cli start.glb end.glb -n 60 -o anim.html   (open it in any browser)\n"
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
