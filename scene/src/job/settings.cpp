#include "job/settings.hpp"

#include <cmath>
#include <string>

namespace posetween::scene {
output_spec output_spec_of(const job& j) {
  if (!(j.fps > 0) || !std::isfinite(j.fps)) throw usage_error("--fps must be > 0");
  if (j.precision < 0 || j.precision > 17) throw usage_error("--precision takes 0 (shortest float) to 17 digits");
  long first = 0, last = j.frames - 1;
  if (j.frame_range) {
    std::tie(first, last) = *j.frame_range;
    if (first < 0 || last < first || last >= j.frames)
      throw usage_error("--frame-range: " + std::to_string(first) + ":" + std::to_string(last) + " is outside the " +
                        std::to_string(j.frames) + " frames 0:" + std::to_string(j.frames - 1) + " (or A > B)");
  }
  output_spec o = make_output_spec(j.output);
  o.first = first;
  o.last = last;
  o.start_number = j.start_number;
  o.frames = j.frames;
  o.fps = j.fps;
  o.numbers = number_format{j.precision};
  o.threads = j.threads;
  o.keep_obj_lines = j.parts != parts_mode::whole;
  return o;
}

}  // namespace posetween::scene
