#pragma once
// tween_cli's command line as a library call: the one parser of the
// options' text, for tween_cli and for every front end that hands the job
// over as text (the C ABI's pt_job_run and pt_plan_new, and through them
// Python, Blender, Grasshopper, C#). No front end parses options again.
//
//   const command_line c = parse_command_line({"start.obj", "end.obj", "-n", "30", "-o", "f_%04d.obj"});
//   if (!c.exit_text.empty()) { print it; exit 0; }   // --help, --version
//   run(c.j);

#include <string>
#include <utility>
#include <vector>

#include <posetween/scene/job.hpp>

namespace posetween::scene {

struct command_line {
  job j;
  bool json = false;   ///< --json: print the report on stdout
  bool quiet = false;  ///< -q, --quiet
  /// For --help and --version: the text to print (and exit 0); empty otherwise.
  std::string exit_text;
};

/// tween_cli's arguments (without the program's name) as a job. Throws
/// usage_error with tween_cli's message for options that are unknown,
/// missing, malformed or out of range.
command_line parse_command_line(const std::vector<std::string>& args);

/// The motion and matching options alone (--frames, --key-frames, --interp,
/// --ease, --turns, --motion, --pivot, --tolerance, --end-condition, --parts,
/// --match-parts, --match, --symmetry; none required: --frames defaults to
/// 2), for a plan of scenes already in memory. Throws usage_error for any
/// other option or a bad value.
std::pair<motion_settings, matching_settings> parse_plan_options(const std::vector<std::string>& args);

}  // namespace posetween::scene
