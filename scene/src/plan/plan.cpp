#include <posetween/scene/plan.hpp>

#include "match/match_poses.hpp"
#include "plan/motion_plan.hpp"
#include "plan/plan_settings.hpp"
#include "plan/report_figures.hpp"

namespace posetween::scene {

struct plan::impl {
  mesh start;  // before `motion`, which refers to it
  std::vector<std::string> warnings;
  std::optional<motion_plan> motion;
};

namespace {

std::vector<matched_pose> matched_keys(std::vector<std::vector<vec3d>>& keys, const std::vector<std::string>& names,
                                       std::size_t vertices) {
  std::vector<matched_pose> out;
  for (std::size_t j = 0; j < keys.size(); ++j) {
    if (keys[j].size() != vertices)
      throw io_error(names[j] + ": " + std::to_string(keys[j].size()) + " vertices, but " + names[0] + " has " +
                     std::to_string(vertices));
    matched_pose m;
    m.path = names[j];
    m.positions = std::move(keys[j]);
    out.push_back(std::move(m));
  }
  return out;
}

void check_parts(const std::vector<part>& parts, const mesh& start) {
  std::vector<char> seen(start.positions.size(), 0);
  for (const part& p : parts) {
    if (p.vertices.empty()) throw usage_error("parts: part '" + p.name + "' has no vertices");
    for (const std::uint32_t v : p.vertices) {
      if (v >= seen.size()) throw usage_error("parts: part '" + p.name + "' refers to a vertex past the mesh's end");
      if (seen[v]++) throw usage_error("parts: vertex " + std::to_string(v) + " is in two parts");
    }
    for (const std::uint32_t f : p.faces)
      if (f >= start.face_sizes.size()) throw usage_error("parts: part '" + p.name + "' refers to a face past the end");
  }
  for (std::size_t v = 0; v < seen.size(); ++v)
    if (!seen[v]) throw usage_error("parts: vertex " + std::to_string(v) + " is in no part");
}

}  // namespace

plan::plan(mesh start, std::vector<part> parts, std::vector<std::vector<vec3d>> keys, const motion_settings& settings,
           std::vector<std::string> names)
    : impl_(std::make_unique<impl>()) {
  if (keys.size() < 2) throw usage_error("need at least 2 key poses, got " + std::to_string(keys.size()));
  for (std::size_t j = names.size(); j < keys.size(); ++j) names.push_back("pose " + std::to_string(j));
  if (start.positions.empty()) throw io_error(names[0] + ": no vertices");
  for (const auto& key : keys)
    for (const vec3d& p : key)
      if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)))
        throw io_error(names[std::size_t(&key - keys.data())] + ": a vertex coordinate is not finite");
  if (parts.empty()) parts.push_back(whole_part(start, names[0]));
  check_parts(parts, start);
  const plan_settings how = plan_settings_of(settings, keys.size());
  impl_->start = std::move(start);
  std::vector<matched_pose> matched = matched_keys(keys, names, impl_->start.positions.size());
  impl_->motion.emplace(impl_->start, std::move(parts), std::move(matched), how, impl_->warnings);
  impl_->motion->check_rigidity();
  impl_->motion->schedule(how, nullptr, impl_->warnings);
}

plan plan::from_scenes(std::vector<scene_data> scenes, const std::vector<std::string>& names,
                       const motion_settings& settings, const matching_settings& matching,
                       std::vector<std::string>* notes) {
  if (scenes.size() < 2) throw usage_error("need at least 2 key poses, got " + std::to_string(scenes.size()));
  if (names.size() != scenes.size())
    throw usage_error("names: " + std::to_string(names.size()) + " for " + std::to_string(scenes.size()) + " scenes");
  std::vector<std::string> warnings;
  const teller say{[notes](const std::string& m) { if (notes) notes->push_back(m); },
                   [&warnings](const std::string& m) { warnings.push_back(m); }};
  poses in = match_poses({names, matching, settings.tolerance}, say, [&scenes](std::size_t i) { return std::move(scenes[i]); });
  std::vector<std::vector<vec3d>> keys;
  keys.push_back(in.start.geometry.positions);
  for (std::size_t k = 1; k < in.keys.size(); ++k) keys.push_back(std::move(in.keys[k].positions));
  plan p(std::move(in.start.geometry), std::move(in.parts), std::move(keys), settings, names);
  p.impl_->warnings.insert(p.impl_->warnings.begin(), warnings.begin(), warnings.end());
  return p;
}

plan::~plan() = default;
plan::plan(plan&&) noexcept = default;
plan& plan::operator=(plan&&) noexcept = default;

std::size_t plan::vertex_count() const { return impl_->start.positions.size(); }
std::size_t plan::key_count() const { return impl_->motion->keys().size(); }
long plan::frames() const { return impl_->motion->keys().back().frame + 1; }
long plan::key_frame(std::size_t j) const { return impl_->motion->keys().at(j).frame; }

void plan::positions(double t, double* xyz, double* normals) const {
  std::vector<vec3d> pos, nrm;
  impl_->motion->frame(t, pos, nrm);
  for (std::size_t i = 0; i < pos.size(); ++i) {
    xyz[3 * i] = pos[i].x;
    xyz[3 * i + 1] = pos[i].y;
    xyz[3 * i + 2] = pos[i].z;
  }
  if (!normals) return;
  if (nrm.size() != pos.size()) throw usage_error("normals: START has no normals");
  for (std::size_t i = 0; i < nrm.size(); ++i) {
    normals[3 * i] = nrm[i].x;
    normals[3 * i + 1] = nrm[i].y;
    normals[3 * i + 2] = nrm[i].z;
  }
}

std::size_t plan::body_count() const { return impl_->motion->bodies().size(); }
posetween::rigidd plan::body_pose(std::size_t b, double t) const { return impl_->motion->pose(b, t); }
vec3d plan::body_pivot(std::size_t b) const { return impl_->motion->bodies().at(b).pivot; }
const std::vector<std::uint32_t>& plan::body_vertices(std::size_t b) const {
  return impl_->motion->bodies().at(b).vertices;
}
std::size_t plan::body_of(std::size_t p) const { return impl_->motion->body_of(p); }
std::size_t plan::part_count() const { return impl_->motion->parts().size(); }
const posetween::fit_result<double>& plan::part_fit(std::size_t p, std::size_t j) const {
  return impl_->motion->part_fit(p, j);
}
fit_figures plan::figures() const { return fit_figures_of(*impl_->motion); }
std::vector<part_record> plan::parts() const { return part_records(*impl_->motion); }
std::vector<key_record> plan::keys() const { return key_records(*impl_->motion); }
const std::vector<std::string>& plan::warnings() const { return impl_->warnings; }
const std::optional<schedule_record>& plan::schedule() const { return impl_->motion->schedule_report(); }

}  // namespace posetween::scene
