#pragma once
// Numbers in messages.

#include <string>

namespace posetween::scene {

/// `v` with `digits` significant digits ("0.00048").
std::string fmt(double v, int digits = 6);

}  // namespace posetween::scene
