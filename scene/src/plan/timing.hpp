#pragma once
// When one body moves within one segment of the shot (--schedule): its
// window, and the straight lead-out and lead-in around its own motion.
//
// Times are fractions f of the segment (0 at its first key, 1 at the
// next). Inside its window [start, start + length] a body first slides by
// `lead_out` (over the window's first `out_share`), then follows its own
// motion (its path and easing, compressed into what is left) carried by an
// offset going from lead_out to lead_in, then slides by -lead_in into its
// key pose (over the last `in_share`). Before its window it is at the
// segment's first key pose, after it at the next. A body that is not
// freed stays at the first key pose all through the segment.

#include <algorithm>

#include <posetween/types.hpp>

namespace posetween::scene {

struct body_timing {
  double start = 0, length = 1;
  bool freed = true;
  bool still = false;  ///< does not move in this segment: held at its first key pose
  posetween::vec3<double> lead_out{0}, lead_in{0};
  double out_share = 0, in_share = 0;

  bool leads() const { return out_share > 0 || in_share > 0; }

  /// At segment fraction f: the fraction of the body's own motion (0: the
  /// first key pose, 1: the next) and the offset added to it.
  struct place {
    double u = 0;
    posetween::vec3<double> offset{0};
  };
  place at(double f) const {
    place p;
    if (!freed || still) return p;
    const double w = length > 0 ? std::min(1.0, std::max(0.0, (f - start) / length)) : (f < start ? 0.0 : 1.0);
    if (out_share > 0 && w < out_share) {
      p.offset = lead_out * (w / out_share);
    } else if (in_share > 0 && w > 1 - in_share) {
      p.u = 1;
      p.offset = lead_in * ((1 - w) / in_share);
    } else {
      const double main = 1 - out_share - in_share;
      const double m = main > 0 ? std::min(1.0, std::max(0.0, (w - out_share) / main)) : 1.0;
      p.u = m;
      p.offset = lead_out * (1 - m) + lead_in * m;
    }
    return p;
  }
};

}  // namespace posetween::scene
