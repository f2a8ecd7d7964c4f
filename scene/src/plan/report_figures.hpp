#pragma once
// The report's figures from a motion plan.

#include <posetween/scene/report.hpp>

#include "plan/motion_plan.hpp"

namespace posetween::scene {

/// The worst fit over the parts and keys (with two poses of one body,
/// END's fit).
fit_figures fit_figures_of(const motion_plan& plan);

/// Per part: its size, its own fit at every key, and its rigid body.
std::vector<part_record> part_records(const motion_plan& plan);

/// The first body's pose at each key, with the worst part rms there.
std::vector<key_record> key_records(const motion_plan& plan);

}  // namespace posetween::scene
