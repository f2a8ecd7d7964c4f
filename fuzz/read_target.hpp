#pragma once
// The reading targets: the fuzzer's bytes become a file with the format's
// extension, read by read_scene (the function tween_cli calls, validation
// included). A refusal (io_error) is the right answer to bad bytes; any
// other exception, a crash, a hang or a sanitizer report is a finding. A
// scene that is read must keep read_scene's promises (checked below), and
// its parts are then grouped the two ways tween_cli offers.

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "fuzz_check.hpp"
#include "match/parts.hpp"
#include <posetween/scene/read.hpp>

namespace posetween::scene::fuzz {

/// A private directory for this process's input file (in /dev/shm when
/// there is one, so the file never reaches a disk).
inline const std::string& scratch_dir() {
  static const std::string dir = [] {
    const char* base = ::access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
    std::string tmpl = std::string(base) + "/posetween-fuzz-XXXXXX";
    if (!::mkdtemp(&tmpl[0])) std::abort();
    return tmpl;
  }();
  return dir;
}

inline void check_scene(const scene_data& s) {
  const mesh& m = s.geometry;
  const std::size_t n = m.positions.size();
  FUZZ_CHECK(n > 0);
  FUZZ_CHECK(m.normals.empty() || m.normals.size() == n);
  FUZZ_CHECK(m.texcoords.empty() || m.texcoords.size() == n);
  std::size_t corners = 0;
  for (const std::uint32_t k : m.face_sizes) corners += k;
  FUZZ_CHECK(corners == m.face_indices.size());
  FUZZ_CHECK(m.corner_texcoords.empty() || m.corner_texcoords.size() == corners);
  for (const std::uint32_t i : m.face_indices) FUZZ_CHECK(i < n);
  for (const vec3d& p : m.positions) FUZZ_CHECK(posetween::detail::finite(p));
  // Parts: in range, ascending, and every vertex in exactly one of them.
  std::vector<int> owner(n, 0);
  for (const part& p : s.parts) {
    for (std::size_t k = 0; k < p.vertices.size(); ++k) {
      FUZZ_CHECK(p.vertices[k] < n);
      FUZZ_CHECK(k == 0 || p.vertices[k - 1] < p.vertices[k]);
      ++owner[p.vertices[k]];
    }
    for (const std::uint32_t f : p.faces) FUZZ_CHECK(f < m.face_sizes.size());
    FUZZ_CHECK(p.node < int(s.nodes.size()));
  }
  for (const int c : owner) FUZZ_CHECK(c == 1);
  for (const scene_node& node : s.nodes) FUZZ_CHECK(node.parent < int(s.nodes.size()));
}

inline int read_one(const std::uint8_t* data, std::size_t size, const char* extension) {
  const std::string path = scratch_dir() + "/input" + extension;
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    if (!out) std::abort();
  }
  try {
    const scene_data s = read_scene(path);
    check_scene(s);
    for (const parts_mode mode : {parts_mode::automatic, parts_mode::components}) {
      scene_data grouped = s;
      grouped.parts = parts_of(s, mode, "input");
      check_scene(grouped);
    }
  } catch (const io_error&) {
    // refused with a message: the right outcome for bad bytes
  }
  return 0;
}

}  // namespace posetween::scene::fuzz

#define POSETWEEN_READ_TARGET(extension)                                           \
  extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) { \
    return posetween::scene::fuzz::read_one(data, size, extension);                          \
  }
