#include "common/console.hpp"

#include <sstream>

namespace posetween::scene {

std::string fmt(double v, int digits) {
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

}  // namespace posetween::scene
