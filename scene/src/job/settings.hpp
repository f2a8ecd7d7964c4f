#pragma once
// A job's options checked and turned into what the stages take: the motion
// plan's settings and the output's spec. The usage errors say what is
// wrong in tween_cli's words (the option's command-line name).

#include <cstddef>

#include <posetween/scene/job.hpp>

#include "plan/motion_plan.hpp"
#include "write/write_frames.hpp"

namespace posetween::scene {

/// The plan's settings for `keys` key poses; throws usage_error.
plan_settings plan_settings_of(const motion_settings& m, std::size_t keys);

/// The output's spec (-o, --frame-range, --fps, ...); throws usage_error.
output_spec output_spec_of(const job& j);

}  // namespace posetween::scene
