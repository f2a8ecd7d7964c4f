// The job, each stage once, in order: read_scenes (read/) -> match_poses
// (match/) -> motion_plan (plan/) -> write_frames (write/), with the report
// filled as they complete. No stage includes job/.

#include <chrono>

#include <posetween/scene/job.hpp>
#include <posetween/scene/options.hpp>

#include "common/console.hpp"
#include "common/formats.hpp"
#include "job/settings.hpp"
#include "match/match_poses.hpp"
#include "plan/node_motion.hpp"
#include "plan/plan_settings.hpp"
#include "plan/report_figures.hpp"
#include "read/read_all.hpp"

namespace posetween::scene {
namespace {

using clock = std::chrono::steady_clock;
double seconds(clock::time_point a, clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

/// One line per key: the motion of the body, or a summary of the parts'.
void describe_fits(const motion_plan& plan, std::size_t vertices, const teller& say) {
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

/// One line on the schedule: its length, the check, the lead-outs.
void describe_schedule(const schedule_record& r, const teller& say) {
  std::size_t leads = 0;
  for (const schedule_part& p : r.parts) leads += p.lead_out ? 1 : 0;
  double longest = 1;
  for (const double x : r.shot_ratios) longest = std::max(longest, x);
  say.info("--schedule " + r.mode + ": the shot is " + fmt(longest, 3) + "x one part's motion; " +
           std::to_string(r.contacts.size()) + " pairs in contact (certified over " +
           std::to_string(r.intervals_checked) + " intervals; " + std::to_string(r.contact_pairs_together) +
           " if all moved together), " + std::to_string(leads) + " parts led out, " +
           std::to_string(r.not_freed.size()) + " not freed, " + std::to_string(r.exempt_start.size()) + " + " +
           std::to_string(r.exempt_end.size()) + " pairs touching in key poses (allowed); planned in " +
           fmt(r.seconds, 3) + " s");
}

run_figures run_figures_of(const job& j, const motion_plan& plan, const output_spec& spec,
                           std::vector<std::string> finals) {
  run_figures d;
  const body& first = plan.bodies()[0];
  bool degenerate = false;
  for (std::size_t p = 0; p < plan.parts().size(); ++p)
    for (std::size_t k = 1; k < plan.keys().size(); ++k)
      degenerate = degenerate || plan.part_fit(p, k).status == posetween::fit_status::degenerate;
  d.status = degenerate ? "degenerate" : "ok";
  d.transform = first.keys.back().fit.transform;
  d.frames = j.frames;
  d.first = spec.first;
  d.last = spec.last;
  d.motion = name_of(j.motion);
  d.interp = name_of(j.interp);
  d.ease = j.ease.name;
  d.pivot = first.pivot;
  d.outputs = std::move(finals);
  d.keys = key_records(plan);
  d.parts = part_records(plan);
  d.bodies = plan.bodies().size();
  return d;
}

/// Two counts for a message, those that are not zero: "1 polyline and 6
/// points", "3 'p' (point) elements".
std::string counted(std::size_t a, const char* what_a, std::size_t b, const char* what_b) {
  const auto one = [](std::size_t n, const char* what) { return std::to_string(n) + " " + what + (n == 1 ? "" : "s"); };
  if (a == 0) return one(b, what_b);
  return b == 0 ? one(a, what_a) : one(a, what_a) + " and " + one(b, what_b);
}

/// START's OBJ line and point elements reach OBJ frames only (copied with
/// START's lines); glTF's point and line primitives reach OBJ frames and an
/// animated glTF that is START's document; any other output is told
/// without them.
void warn_dropped_elements(const std::string& start_path, const scene_data& start, const std::vector<part>& parts,
                           const output_spec& spec, const teller& say) {
  const bool obj = spec.pattern && spec.format == mesh_format::obj;
  const mesh& g = start.geometry;
  if ((!g.line_sizes.empty() || !g.point_indices.empty()) && !obj && !writes_start_document(parts, start, spec)) {
    const std::string what = counted(g.line_sizes.size(), "polyline", g.point_indices.size(), "point");
    say.warn(start_path + ": its " + what + " (glTF line and point primitives) are not in " +
             (spec.pattern ? std::string(name_of(spec.format)) + " frames (faces only)"
                           : std::string("the animated ") + name_of(spec.format) + ", built afresh here (faces only)") +
             "; OBJ frames keep them" + (spec.pattern ? ", and an animated glTF of several parts" : ""));
  }
  if (start.obj_lines + start.obj_points == 0 || (obj && spec.keep_obj_lines)) return;
  const std::string what = counted(start.obj_lines, "'l' (line) element", start.obj_points, "'p' (point) element");
  const std::string output = obj            ? std::string("OBJ frames of --parts whole (plain frames)")
                             : spec.pattern ? std::string(name_of(spec.format)) + " frames (faces only)"
                                            : std::string("the animated ") + name_of(spec.format) + " (faces only)";
  say.warn(start_path + ": its " + what + (start.obj_lines + start.obj_points > 1 ? " are" : " is") + " not in " + output +
           "; OBJ frames " + (obj ? "of other --parts modes " : "") + "keep them");
}

/// The planned outputs written and moved into place.
void write_outputs(const job& j, const motion_plan& plan, const scene_data& start, const output_spec& spec,
                   const std::vector<std::string>& finals, const events& e) {
  output_set outputs(j.inputs);
  try {
    outputs.plan(finals);
  } catch (const std::invalid_argument& x) {
    throw usage_error(x.what());
  }
  if (e.cancelled && e.cancelled()) throw interrupted_error("interrupted");
  write_frames(plan, start, j.inputs[0], spec, outputs, write_events{e.cancelled, e.progress});
  outputs.commit();
}

}  // namespace

void run(const job& j, const events& e, report& out) {
  const teller say{[&e](const std::string& s) { if (e.info) e.info(s); },
                   [&e, &out](const std::string& s) {
                     out.warnings.push_back(s);
                     if (e.warning) e.warning(s);
                   }};
  if (j.inputs.size() < 2) throw usage_error("poses: need at least 2 pose files (START and one more), got " +
                                             std::to_string(j.inputs.size()));
  plan_settings how = plan_settings_of(j, j.inputs.size());
  const output_spec spec = output_spec_of(j);
  const auto t0 = clock::now();
  std::vector<std::future<scene_data>> reading = read_scenes(j.inputs);
  poses in = match_poses({j.inputs, j, j.tolerance}, say, [&reading](std::size_t i) { return reading[i].get(); });
  const scene_data& start = in.start;
  warn_dropped_elements(j.inputs[0], start, in.parts, spec, say);
  const auto t1 = clock::now();
  if (e.cancelled && e.cancelled()) throw interrupted_error("interrupted");

  if (j.parts == parts_mode::automatic) how.hierarchy = shared_hierarchy(start.nodes, in.nodes);
  std::vector<std::string> warnings;
  motion_plan plan(start.geometry, std::move(in.parts), std::move(in.keys), how, warnings);
  out.fit = fit_figures_of(plan);
  plan.check_rigidity();
  for (const auto& w : warnings) say.warn(w);
  std::vector<std::string> unfreed;
  plan.schedule(how, e.cancelled, unfreed);
  describe_fits(plan, start.geometry.positions.size(), say);
  if (plan.schedule_report()) describe_schedule(*plan.schedule_report(), say);
  for (const auto& w : unfreed) say.warn(w);
  const auto t2 = clock::now();

  std::vector<std::string> finals = output_paths(spec);
  write_outputs(j, plan, start, spec, finals, e);
  const auto t3 = clock::now();

  out.done = run_figures_of(j, plan, spec, finals);
  out.done->schedule = plan.schedule_report();
  out.done->seconds_read = seconds(t0, t1);
  out.done->seconds_plan = seconds(t1, t2);
  out.done->seconds_write = seconds(t2, t3);
  const long count = spec.last - spec.first + 1;
  if (!spec.pattern)
    say.info("wrote " + j.output + ": " + std::to_string(count) + " keys at " + fmt(j.fps) + " fps");
  else
    say.info("wrote " + std::to_string(count) + " frames: " + finals.front() +
             (count > 1 ? " ... " + finals.back() : std::string()));
}

report run(const job& j, const events& e) {
  report out;
  run(j, e, out);
  return out;
}

std::vector<std::string> output_paths(const job& j) { return output_paths(output_spec_of(j)); }

}  // namespace posetween::scene
