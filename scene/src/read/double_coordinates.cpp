// The double-precision scans of double_coordinates.hpp.

#include "common/files.hpp"
#include "read/double_coordinates.hpp"

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

namespace posetween::scene {

/// The vertices of an ASCII OFF file, parsed in double.
std::vector<vec3d> scan_off(const std::string& path, std::uint64_t count) {
  std::ifstream in(files::path_of(path), std::ios::binary);
  std::vector<vec3d> out;
  std::string line;
  int header = 0;  // "OFF", then the counts line
  while (out.size() < count && std::getline(in, line)) {
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (header < 2) {
      // "OFF" may share its line with the counts.
      std::istringstream w(line);
      std::string tok;
      int tokens = 0;
      while (w >> tok) ++tokens;
      if (header == 0 && tokens > 1) header = 1;
      ++header;
      continue;
    }
    std::istringstream w(line);
    double x = 0, y = 0, z = 0;
    w >> x >> y >> z;
    out.emplace_back(x, y, z);
  }
  return out;
}

std::optional<std::string> non_finite_word(const std::string& path) {
  std::ifstream in(files::path_of(path), std::ios::binary);
  std::string word;
  while (in >> word) {
    std::string w = word;
    for (auto& c : w) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (w == "nan" || w == "inf" || w == "-inf" || w == "+inf" || w == "-nan" || w == "infinity") return word;
  }
  return std::nullopt;
}

}  // namespace posetween::scene
