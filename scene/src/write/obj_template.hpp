#pragma once
// OBJ frames that keep START's own file: every line as it was ('mtllib',
// 'usemtl', 'o', 'g', 'vt', 'f', 's', comments) except the 'v' and 'vn'
// lines, which carry each frame's positions and normals (each 'vn' turned
// with the body of the first vertex that uses it). 'mtllib' paths are
// rewritten to resolve from the output's folder, so the frames render with
// their materials (the .mtl file and its textures stay where they are).

#include <cstdint>
#include <string>
#include <vector>

#include "write/encode_mesh.hpp"
#include <posetween/scene/types.hpp>

namespace posetween::scene {

class obj_template {
 public:
  /// START's lines, read once; throws io_error if the file cannot be read
  /// again or no longer has `vertices` 'v' lines.
  obj_template(const std::string& start_path, std::size_t vertices, const std::string& output_path);
  /// True if the file has anything a plain frame would lose (materials,
  /// objects or groups).
  bool worth_keeping() const { return worth_; }
  /// The frame's bytes: START's lines with these positions, and START's
  /// normals turned by `rotation_of(vertex)`.
  template <class F>
  void encode(byte_stream& out, const std::vector<vec3d>& positions, F&& rotation_of, number_format numbers) const {
    std::string& s = out.s;
    std::size_t v = 0, n = 0;
    for (const line& l : lines_) {
      if (l.what == kind::vertex) {
        put("v ", positions[v++], numbers, s);
        s += l.text;
      } else if (l.what == kind::normal) {
        const vec3d d = normal_vertex_[n] < 0 ? normals_[n] : rotation_of(std::uint32_t(normal_vertex_[n])) * normals_[n];
        put("vn ", d, numbers, s);
        ++n;
      } else {
        s += l.text;
      }
      s += '\n';
      out.step();
    }
    out.finish();
  }

 private:
  enum class kind { text, vertex, normal };
  struct line {
    kind what;
    std::string text;  // the whole line (text), or what follows x y z (vertex)
  };
  void attach_normals(const std::string& line, std::size_t from, std::size_t vertices_so_far);
  static void put(const char* key, const vec3d& p, number_format numbers, std::string& out);
  std::vector<line> lines_;
  std::vector<vec3d> normals_;            // START's 'vn' values
  std::vector<std::int64_t> normal_vertex_;  // the first vertex that uses each, or -1
  bool worth_ = false;
};

}  // namespace posetween::scene
