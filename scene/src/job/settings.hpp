#pragma once
// A job's output options checked and turned into the write stage's spec.
// The usage errors say what is wrong in tween_cli's words (the option's
// command-line name). The plan's settings: plan/plan_settings.hpp.

#include <cstddef>

#include <posetween/scene/job.hpp>

#include "write/write_frames.hpp"

namespace posetween::scene {

/// The output's spec (-o, --frame-range, --fps, ...); throws usage_error.
output_spec output_spec_of(const job& j);

}  // namespace posetween::scene
