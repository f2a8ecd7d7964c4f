#pragma once
// Helpers of the stage tests: a temporary directory and small files in it.

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace stage_test {

/// A fresh directory, removed with everything in it at the end of scope.
struct temp_dir {
  std::filesystem::path path;
  temp_dir() {
    std::mt19937_64 g(std::random_device{}());
    path = std::filesystem::temp_directory_path() / ("posetween_stage_" + std::to_string(g()));
    std::filesystem::create_directories(path);
  }
  ~temp_dir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::string file(const std::string& name, const std::string& bytes) const {
    const std::string p = (path / name).string();
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }
  std::string operator/(const std::string& name) const { return (path / name).string(); }
};

/// A unit cube's 8 corners and 6 quads, as OBJ text, moved by `dx` along x.
inline std::string cube_obj(double dx = 0) {
  std::string s;
  for (int i = 0; i < 8; ++i)
    s += "v " + std::to_string((i & 1) + dx) + " " + std::to_string((i >> 1) & 1) + " " + std::to_string(i >> 2) + "\n";
  s += "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
  return s;
}

}  // namespace stage_test
