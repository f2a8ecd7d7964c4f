#include "console.hpp"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <sstream>

#include <unistd.h>

namespace tween {

std::string fmt(double v, int digits) {
  std::ostringstream s;
  s.precision(digits);
  s << v;
  return s.str();
}

void messages::info(const std::string& s) const {
  if (!quiet) std::cerr << "tween_cli: " << s << '\n';
}

void messages::warn(const std::string& s) {
  std::cerr << "tween_cli: warning: " << s << '\n';
  warnings.push_back(s);
}

progress::progress(bool on, long total) : on_(on && ::isatty(2)), total_(total), begin_(clock::now()) {}

void progress::update(long done) {
  if (!on_) return;
  const auto now = clock::now();
  if (now - begin_ < std::chrono::milliseconds(500) && done < total_) return;  // short jobs stay quiet
  if (now - last_ < std::chrono::milliseconds(100) && done < total_) return;
  last_ = now;
  const int width = 30, filled = int(width * done / std::max(1L, total_));
  std::fprintf(stderr, "\rtween_cli: [%s%s] %ld/%ld frames", std::string(std::size_t(filled), '#').c_str(),
               std::string(std::size_t(width - filled), ' ').c_str(), done, total_);
  shown_ = true;
}

progress::~progress() {
  if (shown_) std::fputc('\n', stderr);
}

}  // namespace tween
