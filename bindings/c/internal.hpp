#pragma once
// What the C ABI's sources share: the guard that turns every exception
// into a status and the calling thread's message, the handles' layouts,
// matrices in and out, and checks that name the argument.

#define PT_BUILDING_LIBRARY
#include <posetween_c.h>

#include <atomic>
#include <cstdint>
#include <exception>
#include <functional>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include <posetween/rigid.hpp>
#include <posetween/scene/errors.hpp>

namespace pt_abi {

using vec3d = posetween::vec3<double>;

/// A failure with its status, thrown inside the library and caught by guarded().
struct status_error : std::runtime_error {
  status_error(int status, const std::string& why) : std::runtime_error(why), status(status) {}
  int status;
};
/// PT_BAD_ARGUMENT: "name: why".
[[noreturn]] inline void bad(const std::string& name, const std::string& why) {
  throw status_error(PT_BAD_ARGUMENT, name + ": " + why);
}
/// PT_NULL_POINTER naming the argument.
inline void need(const void* p, const char* name) {
  if (!p) throw status_error(PT_NULL_POINTER, std::string(name) + ": a required pointer is null");
}

/// Sets the calling thread's message; returns status.
int fail(int status, std::string why = {});
/// The status of the exception being handled (and its message set).
int status_of_current_exception() noexcept;

/// Runs f (returning a status, or void for PT_OK), turning every exception into a status.
template <class F> int guarded(F&& f) noexcept {
  try {
    if constexpr (std::is_void_v<decltype(f())>) {
      f();
      return PT_OK;
    } else {
      return f();
    }
  } catch (...) {
    return status_of_current_exception();
  }
}

/// Row-major 4x4 of scale * x's rotation and its translation.
void write_matrix(const posetween::rigidd& x, double scale, double* m);
/// A row-major rigid matrix, or status_error naming `name` (the reason as Python said it).
posetween::rigidd rigid_of(const double* m, const std::string& name);
/// Text or its default when null.
inline std::string text_or(const char* s, const char* fallback) { return s ? std::string(s) : std::string(fallback); }
/// The JSON list of strings.
std::string json_strings(const std::vector<std::string>& v);
/// Options given as texts, for the library's parsers.
std::vector<std::string> texts(const char* const* args, std::size_t n, const char* name);
/// Vertices as vec3d, each finite, or PT_NON_FINITE "name: point i holds a NaN or an infinity".
std::vector<vec3d> finite_points(const double* xyz, std::size_t n, const std::string& name);

/// A long call's events and cancel flag as the scene library's callbacks.
std::function<bool()> cancelled_by(const pt_cancel* cancel);

}  // namespace pt_abi

/// The handles (opaque to callers).
struct pt_cancel {
  std::atomic<bool> raised{false};
};
struct pt_text {
  std::string bytes;
};
