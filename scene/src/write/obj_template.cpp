#include "write/obj_template.hpp"

#include <charconv>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "common/files.hpp"
#include "common/text_encoding.hpp"

namespace posetween::scene {
namespace {

namespace fs = std::filesystem;

void number(std::string& s, double v, number_format nf) {
  char buf[40];
  const auto r = nf.digits <= 0 ? std::to_chars(buf, buf + sizeof buf, float(v))
                                : std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, nf.digits);
  s.append(buf, r.ptr);
}

/// What follows the first three numbers of a 'v' line (a w or a colour).
std::string after_xyz(const std::string& line, std::size_t start) {
  const char* p = line.c_str() + start;
  for (int c = 0; c < 3; ++c) {
    char* next = nullptr;
    std::strtod(p, &next);
    if (next == p) break;
    p = next;
  }
  std::string tail(p);
  while (!tail.empty() && (tail.back() == '\r' || tail.back() == ' ')) tail.pop_back();
  return tail;
}

}  // namespace

/// Each 'vn' a face corner names is attached to that corner's vertex (the
/// first one that names it); indices may be negative (relative).
void obj_template::attach_normals(const std::string& l, std::size_t from, std::size_t vertices_so_far) {
  std::size_t p = from;
  while (p < l.size()) {
    const std::size_t b = l.find_first_not_of(" \t", p);
    if (b == std::string::npos) break;
    const std::size_t e = std::min(l.find_first_of(" \t", b), l.size());
    const std::string corner = l.substr(b, e - b);
    p = e;
    const std::size_t s1 = corner.find('/'), s2 = s1 == std::string::npos ? s1 : corner.find('/', s1 + 1);
    if (s2 == std::string::npos) continue;
    const long vi = std::strtol(corner.c_str(), nullptr, 10), ni = std::strtol(corner.c_str() + s2 + 1, nullptr, 10);
    const long vertex = vi < 0 ? long(vertices_so_far) + vi : vi - 1;
    const long normal = ni < 0 ? long(normals_.size()) + ni : ni - 1;
    if (vertex >= 0 && normal >= 0 && std::size_t(normal) < normals_.size() && normal_vertex_[std::size_t(normal)] < 0)
      normal_vertex_[std::size_t(normal)] = vertex;
  }
}

obj_template::obj_template(const std::string& start_path, std::size_t vertices, const std::string& output_path) {
  std::ifstream file(files::path_of(start_path), std::ios::binary);
  if (!file) throw io_error(start_path + ": cannot read it again to write the frames");
  std::istringstream in(as_utf8(start_path, std::string(std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>())));
  const fs::path from = files::path_of(start_path).parent_path();
  const fs::path to = fs::absolute(output_path).parent_path();
  std::string l;
  std::size_t v = 0;
  while (std::getline(in, l)) {
    if (!l.empty() && l.back() == '\r') l.pop_back();
    const std::size_t i = l.find_first_not_of(" \t");
    const std::string key = i == std::string::npos ? "" : l.substr(i, l.find_first_of(" \t", i) - i);
    if (key == "v") {
      lines_.push_back({kind::vertex, after_xyz(l, i + 1)});
      ++v;
    } else if (key == "vn") {
      lines_.push_back({kind::normal, ""});
      double c[3] = {0, 0, 1};
      const char* p = l.c_str() + i + 2;
      for (double& x : c) {
        char* next = nullptr;
        x = std::strtod(p, &next);
        p = next;
      }
      normals_.emplace_back(c[0], c[1], c[2]);
      normal_vertex_.push_back(-1);
    } else if (key == "f") {
      lines_.push_back({kind::text, l});
      attach_normals(l, i + 1, v);
    } else if (key == "mtllib") {
      worth_ = true;
      std::string name = l.substr(l.find_first_not_of(" \t", i + 6) == std::string::npos ? l.size()
                                                                                          : l.find_first_not_of(" \t", i + 6));
      std::error_code ec;
      const fs::path rel = fs::relative(fs::weakly_canonical(from / name, ec), fs::weakly_canonical(to, ec), ec);
      lines_.push_back({kind::text, "mtllib " + (ec || rel.empty() ? name : rel.generic_string())});
    } else {
      worth_ = worth_ || key == "usemtl" || key == "o" || key == "g" || key == "l" || key == "p";
      lines_.push_back({kind::text, l});
    }
  }
  if (v != vertices)
    throw io_error(start_path + ": has " + std::to_string(v) + " 'v' lines, not the " + std::to_string(vertices) +
                   " vertices read from it (did it change while running?)");
}

void obj_template::put(const char* key, const vec3d& p, number_format numbers, std::string& out) {
  out += key;
  number(out, p.x, numbers);
  out += ' ';
  number(out, p.y, numbers);
  out += ' ';
  number(out, p.z, numbers);
}

}  // namespace posetween::scene
