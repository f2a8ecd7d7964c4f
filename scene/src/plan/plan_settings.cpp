#include "plan/plan_settings.hpp"

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

namespace posetween::scene {
namespace {

/// "a,b,c": how a list was given, for the messages.
template <class T> std::string joined(const std::vector<T>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? "," : "") + std::to_string(v[i]);
  return s;
}

/// The frame of each key: as given (checked), or evenly spaced.
std::vector<long> key_frames_of(const motion_settings& m, std::size_t key_count) {
  const long keys = long(key_count);
  if (m.key_frames.empty()) {
    if (m.frames < keys)
      throw usage_error("-n " + std::to_string(m.frames) + " is fewer frames than the " + std::to_string(keys) +
                        " key poses (each key needs a frame of its own)");
    std::vector<long> f;
    for (long j = 0; j < keys; ++j) f.push_back(long(std::lround(double(j) * double(m.frames - 1) / double(keys - 1))));
    return f;
  }
  const std::vector<long>& f = m.key_frames;
  if (long(f.size()) != keys)
    throw usage_error("--key-frames: " + std::to_string(f.size()) + " frames for " + std::to_string(keys) +
                      " key poses (give one frame per pose)");
  if (f.front() != 0 || f.back() != m.frames - 1)
    throw usage_error("--key-frames: the first key is at frame 0 and the last at frame N - 1 = " +
                      std::to_string(m.frames - 1) + " (got " + joined(f) + ")");
  for (std::size_t j = 1; j < f.size(); ++j)
    if (f[j] <= f[j - 1]) throw usage_error("--key-frames: frames must increase strictly (got " + joined(f) + ")");
  return f;
}

/// One turn count per segment.
std::vector<int> turns_of(const motion_settings& m, std::size_t keys) {
  if (m.turns.empty()) return {};
  if (m.turns.size() + 1 != keys)
    throw usage_error("--turns: " + std::to_string(m.turns.size()) + " values for " + std::to_string(keys - 1) +
                      " segments (give one per segment between consecutive poses)");
  std::vector<int> out;
  for (const long k : m.turns) {
    if (std::labs(k) > 1000000) throw usage_error("--turns: " + std::to_string(k) + " turns is absurd");
    out.push_back(int(k));
  }
  return out;
}

}  // namespace

plan_settings plan_settings_of(const motion_settings& m, std::size_t keys) {
  if (m.frames < 2) throw usage_error("-n: need at least 2 frames (the start and the end), got " + std::to_string(m.frames));
  if (!(m.tolerance >= 0)) throw usage_error("--tolerance must be >= 0");
  if (m.interp == posetween::path_kind::smooth && m.motion == posetween::motion::screw)
    throw usage_error("--motion screw applies to --interp linear; a smooth path turns about its pivot (decoupled)");
  if (m.pivot && !(std::isfinite(m.pivot->x) && std::isfinite(m.pivot->y) && std::isfinite(m.pivot->z)))
    throw usage_error("--pivot: the point must be finite");
  // Touching surfaces are 0 apart, as are surfaces through each other: a
  // clearance of 0 could not tell contact from none.
  if (!(m.schedule.clearance > 0) || !std::isfinite(m.schedule.clearance))
    throw usage_error("--clearance must be a finite number > 0 (closer than it, relative to the start's diagonal, "
                      "is contact; touching surfaces are 0 apart, as are surfaces through each other)");
  if (m.schedule.in_seconds && !(m.schedule.fps > 0 && std::isfinite(m.schedule.fps)))
    throw usage_error("--fps must be > 0");
  plan_settings p;
  p.frames = m.frames;
  p.schedule = m.schedule;
  p.key_frames = key_frames_of(m, keys);
  p.interp = m.interp;
  p.ends = m.ends;
  p.ease = m.ease.curve;
  p.turns = turns_of(m, keys);
  p.motion = m.motion;
  p.tolerance = m.tolerance;
  p.pivot = m.pivot;
  return p;
}

}  // namespace posetween::scene
