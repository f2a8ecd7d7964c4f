#pragma once
// The write stage's one parallel loop.

#include <algorithm>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace posetween::scene {

/// fn(i) for i in [0, count), on `workers` threads (each a contiguous
/// share); the first exception rethrown once all have stopped.
template <class F> void for_each_index(std::size_t count, unsigned workers, F&& fn) {
  workers = unsigned(std::max<std::size_t>(1, std::min<std::size_t>(workers, count / 64)));  // not for a handful
  if (workers == 1) {
    for (std::size_t i = 0; i < count; ++i) fn(i);
    return;
  }
  std::vector<std::thread> pool;
  std::vector<std::exception_ptr> errors(workers);
  for (unsigned w = 0; w < workers; ++w)
    pool.emplace_back([&, w] {
      try {
        for (std::size_t i = count * w / workers; i < count * (w + 1) / workers; ++i) fn(i);
      } catch (...) {
        errors[w] = std::current_exception();
      }
    });
  for (auto& t : pool) t.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace posetween::scene
