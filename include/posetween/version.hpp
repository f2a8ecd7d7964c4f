#pragma once
/// \file version.hpp
/// posetween's version, in one place: CMake parses these three lines.

#define POSETWEEN_VERSION_MAJOR 0
#define POSETWEEN_VERSION_MINOR 1
#define POSETWEEN_VERSION_PATCH 0

/// The version as one integer, major * 10000 + minor * 100 + patch.
#define POSETWEEN_VERSION \
  (POSETWEEN_VERSION_MAJOR * 10000 + POSETWEEN_VERSION_MINOR * 100 + POSETWEEN_VERSION_PATCH)

namespace posetween {
/// The version as "major.minor.patch".
inline constexpr const char* version_string() { return "0.1.0"; }
}  // namespace posetween
