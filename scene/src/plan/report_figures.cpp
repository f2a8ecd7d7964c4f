#include "plan/report_figures.hpp"

#include <algorithm>
#include <limits>

namespace posetween::scene {

fit_figures fit_figures_of(const motion_plan& plan) {
  fit_figures f;
  f.uniqueness = std::numeric_limits<double>::infinity();
  for (std::size_t p = 0; p < plan.parts().size(); ++p)
    for (std::size_t j = 1; j < plan.keys().size(); ++j) {
      const auto& fit = plan.part_fit(p, j);
      f.rms = std::max(f.rms, fit.rms);
      f.max_error = std::max(f.max_error, fit.max_error);
      f.rank = std::min(f.rank, fit.rank);
      f.uniqueness = std::min(f.uniqueness, fit.uniqueness);
    }
  f.tolerance = plan.tolerance();
  f.bbox_diagonal = plan.diagonal();
  return f;
}

std::vector<part_record> part_records(const motion_plan& plan) {
  std::vector<part_record> parts;
  for (std::size_t p = 0; p < plan.parts().size(); ++p) {
    part_record r;
    for (std::size_t j = 0; j < plan.keys().size(); ++j) {
      const auto& fit = plan.part_fit(p, j);
      r.rms = std::max(r.rms, fit.rms);
      r.max_error = std::max(r.max_error, fit.max_error);
      key_record k;
      k.transform = fit.transform;
      k.rms = fit.rms;
      r.keys.push_back(k);
    }
    r.transform = plan.part_fit(p, plan.keys().size() - 1).transform;
    r.name = plan.parts()[p].name;
    r.vertices = plan.parts()[p].vertices.size();
    r.body = plan.body_of(p);
    parts.push_back(std::move(r));
  }
  return parts;
}

std::vector<key_record> key_records(const motion_plan& plan) {
  std::vector<key_record> keys;
  for (std::size_t j = 0; j < plan.keys().size(); ++j) {
    key_record k;
    for (std::size_t p = 0; p < plan.parts().size(); ++p) k.rms = std::max(k.rms, plan.part_fit(p, j).rms);
    k.transform = plan.bodies()[0].keys[j].fit.transform;
    k.file = plan.keys()[j].path;
    k.frame = plan.keys()[j].frame;
    keys.push_back(std::move(k));
  }
  return keys;
}

}  // namespace posetween::scene
