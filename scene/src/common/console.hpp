#pragma once
// Numbers in messages, and where a stage's messages go.

#include <functional>
#include <string>

namespace posetween::scene {

/// `v` with `digits` significant digits ("0.00048").
std::string fmt(double v, int digits = 6);

/// Where a stage's messages go: info lines, and warnings (kept too).
struct teller {
  std::function<void(const std::string&)> info, warn;
};

}  // namespace posetween::scene
