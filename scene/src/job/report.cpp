#include <cmath>
#include <limits>

#include <nlohmann/json.hpp>

#include <posetween/scene/report.hpp>

namespace posetween::scene {

namespace {

nlohmann::json pose_json(const posetween::rigidd& x) {
  return {{"rotation", {x.rotation.x, x.rotation.y, x.rotation.z, x.rotation.w}},
          {"translation", {x.translation.x, x.translation.y, x.translation.z}}};
}

nlohmann::json parts_json(const std::vector<part_record>& parts) {
  nlohmann::json out = nlohmann::json::array();
  for (const part_record& r : parts) {
    nlohmann::json keys = nlohmann::json::array();
    for (const key_record& k : r.keys) {
      nlohmann::json key = pose_json(k.transform);
      key["rms"] = k.rms;
      keys.push_back(key);
    }
    nlohmann::json part = pose_json(r.transform);
    part["name"] = r.name;
    part["vertices"] = r.vertices;
    part["rms"] = r.rms;
    part["max_error"] = r.max_error;
    part["body"] = r.body;
    part["keys"] = keys;
    out.push_back(part);
  }
  return out;
}

nlohmann::json pair_json(const schedule_pair& p) {
  return {{"parts", {p.a, p.b}}, {"frame", p.frame}, {"distance", p.distance}};
}

nlohmann::json pairs_json(const std::vector<schedule_pair>& pairs) {
  nlohmann::json out = nlohmann::json::array();
  for (const schedule_pair& p : pairs) out.push_back({{"parts", {p.a, p.b}}, {"frame", p.frame}});
  return out;
}

/// A number that may be infinite (no pair ever came near): null then.
nlohmann::json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

nlohmann::json schedule_object(const schedule_record& r) {
  nlohmann::json parts = nlohmann::json::array();
  for (const schedule_part& p : r.parts)
    parts.push_back({{"name", p.name}, {"body", p.body}, {"start", p.start}, {"end", p.end},
                     {"lead_out", p.lead_out}, {"freed", p.freed}, {"blockers", p.blockers}});
  nlohmann::json least;  // null when no moving pair ever came near
  if (std::isfinite(r.least_clearance)) {
    least = pair_json(r.least);
    least["certified_bound"] = finite_or_null(r.least_bound);
  }
  return {{"mode", r.mode},
          {"order", r.order},
          {"clearance", r.clearance},
          {"parts", parts},
          {"shot_ratio", r.shot_ratios},
          {"frames_checked", r.frames_checked},
          {"intervals_checked", r.intervals_checked},
          {"distance_queries", r.distance_queries},
          {"contact_frames", r.contact_frames},
          {"contacts", pairs_json(r.contacts)},
          {"together", {{"contact_frames", r.contact_frames_together}, {"contact_pairs", r.contact_pairs_together}}},
          {"least_clearance", least},
          {"exempt", {{"start", pairs_json(r.exempt_start)}, {"end", pairs_json(r.exempt_end)}}},
          {"not_freed", r.not_freed},
          {"seconds", r.seconds}};
}

void add_run(const run_figures& d, nlohmann::json& out) {
  out["status"] = d.status;
  out["transform"] = pose_json(d.transform);
  out["frames"] = d.frames;
  out["frame_range"] = {d.first, d.last};
  out["motion"] = d.motion;
  out["interp"] = d.interp;
  out["ease"] = d.ease;
  out["pivot"] = {d.pivot.x, d.pivot.y, d.pivot.z};
  out["outputs"] = d.outputs;
  nlohmann::json keys = nlohmann::json::array();
  for (const key_record& k : d.keys) {
    nlohmann::json key = pose_json(k.transform);
    key["file"] = k.file;
    key["frame"] = k.frame;
    key["rms"] = k.rms;
    keys.push_back(key);
  }
  out["keys"] = keys;
  out["parts"] = parts_json(d.parts);
  out["bodies"] = d.bodies;
  out["seconds"] = {{"read", d.seconds_read}, {"plan", d.seconds_plan}, {"write", d.seconds_write}};
  if (d.schedule) out["schedule"] = schedule_object(*d.schedule);
}

}  // namespace

std::string schedule_json(const schedule_record& r, int indent) { return schedule_object(r).dump(indent); }

std::string report::to_json(int indent) const {
  nlohmann::json out = nlohmann::json::object();
  if (fit) {
    out["rms"] = fit->rms;
    out["max_error"] = fit->max_error;
    out["rank"] = fit->rank;
    out["uniqueness"] = fit->uniqueness;
    out["tolerance"] = fit->tolerance;
    out["bbox_diagonal"] = fit->bbox_diagonal;
  }
  if (done) add_run(*done, out);
  out["warnings"] = warnings;
  if (error) {
    out["status"] = "error";
    out["error"] = *error;
  }
  return out.dump(indent);
}

}  // namespace posetween::scene
