#include "read/read_all.hpp"

#include <cstdint>
#include <filesystem>

#include <posetween/scene/read.hpp>

#include "common/formats.hpp"

namespace posetween::scene {

std::vector<std::future<scene_data>> read_scenes(const std::vector<std::string>& paths) {
  bool together = paths.size() > 1;
  std::uintmax_t bytes = 0;
  for (const auto& p : paths) {
    const auto f = format_of(p);
    together = together && f && (*f == mesh_format::ply || *f == mesh_format::obj || is_gltf(*f));
    std::error_code ec;
    const auto size = std::filesystem::file_size(p, ec);
    bytes += ec ? 0 : size;
  }
  // A reader holds its file's bytes and the mesh it makes: past 256 MB of
  // input, one at a time, so that the peak is one file's reading, not all.
  together = together && bytes <= (std::uintmax_t(256) << 20);
  std::vector<std::future<scene_data>> out;
  for (const auto& p : paths)
    out.push_back(std::async(together ? std::launch::async : std::launch::deferred, [p] { return read_scene(p); }));
  return out;
}


}  // namespace posetween::scene
