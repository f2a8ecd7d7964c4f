#pragma once
// The plan stage's settings from the motion options, checked: the usage
// errors say what is wrong in tween_cli's words (the option's name).

#include <cstddef>

#include <posetween/scene/motion.hpp>

#include "plan/motion_plan.hpp"

namespace posetween::scene {

/// The plan's settings for `keys` key poses; throws usage_error.
plan_settings plan_settings_of(const motion_settings& m, std::size_t keys);

}  // namespace posetween::scene
