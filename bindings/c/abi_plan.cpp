// The C ABI's plan, job and viewer: pt_plan_* (posetween::scene::plan),
// pt_job_run (tween_cli's job, its options as text), pt_viewer_page, and
// the small handles they hand out (pt_text, pt_cancel).

#include "internal.hpp"

#include <cmath>
#include <map>
#include <memory>

#include <nlohmann/json.hpp>

#include <posetween/scene/command_line.hpp>
#include <posetween/scene/job.hpp>
#include <posetween/scene/plan.hpp>
#include <posetween/scene/viewer.hpp>

#include "abi_scene.hpp"

struct pt_plan {
  std::unique_ptr<posetween::scene::plan> p;
  std::vector<std::string> notes;
  std::string json;
};

namespace {

using namespace pt_abi;
namespace ps = posetween::scene;

std::vector<std::string> names_of(const char* const* names, std::size_t k, const char* fallback) {
  std::vector<std::string> out = names ? texts(names, k, "names") : std::vector<std::string>{};
  for (std::size_t j = out.size(); j < k; ++j) out.push_back(std::string(fallback) + "[" + std::to_string(j) + "]");
  return out;
}

/// Parts from per-vertex labels: one part per label, in the order of their first vertex.
std::vector<ps::part> parts_of_labels(const std::int64_t* labels, std::size_t v) {
  std::vector<ps::part> parts;
  if (!labels) return parts;
  std::map<std::int64_t, std::size_t> index;
  for (std::size_t i = 0; i < v; ++i) {
    const auto [it, fresh] = index.emplace(labels[i], parts.size());
    if (fresh) parts.push_back(ps::part{"part " + std::to_string(labels[i]), {}, {}, -1});
    parts[it->second].vertices.push_back(std::uint32_t(i));
  }
  return parts;
}

std::string plan_json(const pt_plan& p) {
  nlohmann::json j;
  const ps::plan& plan = *p.p;
  j["warnings"] = plan.warnings();
  j["notes"] = p.notes;
  const ps::fit_figures f = plan.figures();
  j["rms"] = f.rms, j["max_error"] = f.max_error, j["tolerance"] = f.tolerance, j["bbox_diagonal"] = f.bbox_diagonal;
  j["rank"] = f.rank, j["uniqueness"] = f.uniqueness, j["bodies"] = plan.body_count(), j["frames"] = plan.frames();
  nlohmann::json parts = nlohmann::json::array(), names = nlohmann::json::array();
  for (const ps::part_record& r : plan.parts()) {
    names.push_back(r.name);
    parts.push_back({{"name", r.name}, {"vertices", r.vertices}, {"body", r.body}, {"rms", r.rms}, {"max_error", r.max_error}});
  }
  j["part_names"] = names;
  j["parts"] = parts;
  nlohmann::json keys = nlohmann::json::array();
  for (const ps::key_record& k : plan.keys()) keys.push_back({{"frame", k.frame}, {"rms", k.rms}, {"name", k.file}});
  j["keys"] = keys;
  if (plan.schedule()) j["schedule"] = nlohmann::json::parse(ps::schedule_json(*plan.schedule(), -1));
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

pt_plan* made(pt_plan* p) {
  p->json = plan_json(*p);
  return p;
}

const ps::plan& plan_arg(const pt_plan* p) {
  need(p, "plan");
  return *p->p;
}

void check_time(double t) {
  if (!std::isfinite(t)) throw status_error(PT_NON_FINITE, "t: is not finite");
}

ps::events events_of(const pt_events* ev, const pt_cancel* cancel) {
  ps::events e;
  if (ev && ev->info) e.info = [ev](const std::string& s) { ev->info(ev->user, s.c_str()); };
  if (ev && ev->warning) e.warning = [ev](const std::string& s) { ev->warning(ev->user, s.c_str()); };
  if (ev && ev->progress) e.progress = [ev](long done, long total) { ev->progress(ev->user, done, total); };
  e.cancelled = cancelled_by(cancel);
  return e;
}

pt_text* text_of(std::string s) { return new pt_text{std::move(s)}; }

}  // namespace

extern "C" {

int pt_plan_new(const pt_scene* const* scenes, size_t k, const char* const* names, const char* const* options,
                size_t option_count, pt_plan** out) {
  return guarded([&] {
    need(out, "out");
    *out = nullptr;
    if (k) need(scenes, "scenes");
    const std::vector<std::string> n = names_of(names, k, "scenes");
    auto [how, matching] = ps::parse_plan_options(texts(options, option_count, "options"));
    std::vector<ps::scene_data> in;
    for (std::size_t j = 0; j < k; ++j) {
      if (!scenes[j]) throw status_error(PT_NULL_POINTER, "scenes[" + std::to_string(j) + "] is null");
      in.push_back(scenes[j]->s);
      if (in.back().parts.empty()) in.back().parts.push_back(ps::whole_part(in.back().geometry, n[j]));
    }
    auto p = std::make_unique<pt_plan>();
    p->p = std::make_unique<ps::plan>(ps::plan::from_scenes(std::move(in), n, how, matching, &p->notes));
    *out = made(p.release());
  });
}

int pt_plan_from_poses(const double* const* poses, const size_t* counts, size_t k, const int64_t* labels,
                       const char* const* names, const char* const* options, size_t option_count, pt_plan** out) {
  return guarded([&] {
    need(out, "out");
    *out = nullptr;
    if (k) need(poses, "poses"), need(counts, "counts");
    if (k < 2) throw ps::usage_error("poses: need at least 2 poses, got " + std::to_string(k));
    const std::vector<std::string> n = names_of(names, k, "poses");
    auto how = ps::parse_plan_options(texts(options, option_count, "options")).first;
    std::vector<std::vector<vec3d>> keys;
    for (std::size_t j = 0; j < k; ++j) keys.push_back(finite_points(poses[j], counts[j], n[j]));
    ps::mesh start;
    start.positions = keys[0];
    std::vector<ps::part> parts = parts_of_labels(labels, counts[0]);
    auto p = std::make_unique<pt_plan>();
    p->p = std::make_unique<ps::plan>(std::move(start), std::move(parts), std::move(keys), how, n);
    *out = made(p.release());
  });
}

int pt_plan_get_info(const pt_plan* plan, pt_plan_info* info) {
  return guarded([&] {
    const ps::plan& p = plan_arg(plan);
    need(info, "info");
    const ps::fit_figures f = p.figures();
    *info = {p.vertex_count(), p.body_count(), p.part_count(), p.key_count(), p.frames(), f.rms, f.tolerance};
  });
}

int pt_plan_positions(const pt_plan* plan, double t, double* xyz) {
  return guarded([&] {
    const ps::plan& p = plan_arg(plan);
    check_time(t);
    need(xyz, "xyz");
    p.positions(t, xyz);
  });
}

int pt_plan_positions_at(const pt_plan* plan, const double* t, size_t n, pt_cancel* cancel, double* xyz) {
  return guarded([&] {
    const ps::plan& p = plan_arg(plan);
    if (n) need(t, "t"), need(xyz, "xyz");
    for (std::size_t i = 0; i < n; ++i) check_time(t[i]);
    const std::size_t stride = 3 * p.vertex_count();
    for (std::size_t i = 0; i < n; ++i) {
      if (cancel && cancel->raised.load()) throw ps::interrupted_error("interrupted");
      p.positions(t[i], xyz + stride * i);
    }
  });
}

int pt_plan_body_pose(const pt_plan* plan, size_t body, double t, double out_matrix[16]) {
  return guarded([&] {
    const ps::plan& p = plan_arg(plan);
    check_time(t);
    need(out_matrix, "out_matrix");
    if (body >= p.body_count())
      bad("body", std::to_string(body) + " is past the " + std::to_string(p.body_count()) + " bodies");
    write_matrix(p.body_pose(body, t), 1.0, out_matrix);
  });
}

int pt_plan_part_bodies(const pt_plan* plan, int64_t* bodies) {
  return guarded([&] {
    const ps::plan& p = plan_arg(plan);
    need(bodies, "bodies");
    for (std::size_t i = 0; i < p.part_count(); ++i) bodies[i] = std::int64_t(p.body_of(i));
  });
}

int pt_plan_key_frames(const pt_plan* plan, int64_t* frames) {
  return guarded([&] {
    const ps::plan& p = plan_arg(plan);
    need(frames, "frames");
    for (std::size_t j = 0; j < p.key_count(); ++j) frames[j] = p.key_frame(j);
  });
}

const char* pt_plan_json(const pt_plan* plan) { return plan ? plan->json.c_str() : "{}"; }

void pt_plan_free(pt_plan* plan) { delete plan; }

int pt_job_run(const char* const* args, size_t arg_count, const pt_events* events, pt_cancel* cancel, pt_text** report) {
  if (report) *report = nullptr;
  ps::report r;
  const int status = guarded([&] {
    const ps::command_line c = ps::parse_command_line(texts(args, arg_count, "args"));
    if (!c.exit_text.empty()) throw ps::usage_error("--help and --version are tween_cli's own: the job needs its options");
    ps::run(c.j, events_of(events, cancel), r);
  });
  if (status != PT_OK) r.error = pt_last_error();
  if (report) {
    const int s = guarded([&] { *report = text_of(r.to_json(-1)); });
    if (s != PT_OK) return s;
  }
  return status == PT_OK ? PT_OK : fail(status, r.error.value_or(""));
}

int pt_viewer_page(const uint8_t* glb, size_t size, const char* title, int64_t frames, int64_t first, int64_t last,
                   double fps, const int64_t* keys, size_t key_count, pt_text** page) {
  return guarded([&] {
    need(page, "page");
    *page = nullptr;
    need(glb, "glb");
    if (size < 12 || std::string_view(reinterpret_cast<const char*>(glb), 4) != "glTF") bad("glb", "not a GLB (no 'glTF' header)");
    if (key_count) need(keys, "keys");
    if (!std::isfinite(fps) || fps < 0) bad("fps", "must be a number >= 0");
    ps::page_facts f{text_or(title, "posetween"), long(frames), long(first), long(last), fps,
                     std::vector<long>(keys, keys + key_count)};
    *page = text_of(ps::viewer_page(std::string_view(reinterpret_cast<const char*>(glb), size), f));
  });
}

const char* pt_text_data(const pt_text* text) { return text ? text->bytes.c_str() : ""; }
size_t pt_text_size(const pt_text* text) { return text ? text->bytes.size() : 0; }
void pt_text_free(pt_text* text) { delete text; }

int pt_cancel_new(pt_cancel** out) {
  return guarded([&] {
    need(out, "out");
    *out = new pt_cancel;
  });
}
void pt_cancel_set(pt_cancel* cancel) {
  if (cancel) cancel->raised = true;
}
void pt_cancel_free(pt_cancel* cancel) { delete cancel; }

}  // extern "C"
