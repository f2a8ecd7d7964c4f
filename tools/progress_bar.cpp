#include "progress_bar.hpp"

#include <algorithm>
#include <cstdio>
#include <string>

#ifdef _WIN32
#include <io.h>
#define isatty _isatty
#else
#include <unistd.h>
#endif

namespace tween_cli {

progress_bar::progress_bar(bool on) : on_(on && ::isatty(2)), begin_(clock::now()) {}

void progress_bar::update(long done, long total) {
  if (!on_) return;
  const auto now = clock::now();
  if (now - begin_ < std::chrono::milliseconds(500) && done < total) return;  // short jobs stay quiet
  if (now - last_ < std::chrono::milliseconds(100) && done < total) return;
  last_ = now;
  const int width = 30, filled = int(width * done / std::max(1L, total));
  std::fprintf(stderr, "\rtween_cli: [%s%s] %ld/%ld frames", std::string(std::size_t(filled), '#').c_str(),
               std::string(std::size_t(width - filled), ' ').c_str(), done, total);
  shown_ = true;
  if (done >= total) finish();
}

void progress_bar::finish() {
  if (shown_) std::fputc('\n', stderr);
  shown_ = false;
}

progress_bar::~progress_bar() { finish(); }

}  // namespace tween_cli
