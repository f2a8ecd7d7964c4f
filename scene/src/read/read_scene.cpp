// read_scene: the file checks every format shares, the dispatch to a format
// family, and the validation of what it read.

#include <posetween/scene/read.hpp>

#ifndef _WIN32
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#endif

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "common/files.hpp"
#include "read/readers.hpp"

namespace posetween::scene {
namespace readers {

void fail(const std::string& path, const std::string& why) { throw io_error(path + ": " + why); }

#ifdef _WIN32
// Windows: through std::filesystem and a stream opened with the wide API
// (the path is UTF-8 text); no FIFOs, devices or sockets to tell apart.
std::uint64_t regular_file_size(const std::string& path) {
  std::error_code ec;
  const auto p = files::path_of(path);
  const auto st = std::filesystem::status(p, ec);
  if (st.type() == std::filesystem::file_type::not_found) fail(path, "no such file");
  if (ec) fail(path, "cannot open: " + ec.message());
  if (std::filesystem::is_directory(st)) fail(path, "is a directory, not a mesh file");
  if (!std::filesystem::is_regular_file(st)) fail(path, "is not a regular file");
  const auto size = std::filesystem::file_size(p, ec);
  if (ec) fail(path, "cannot open: " + ec.message());
  return std::uint64_t(size);
}

std::string read_bytes(const std::string& path, std::uint64_t size) {
  std::ifstream in(files::path_of(path), std::ios::binary);
  if (!in) fail(path, std::string("cannot open: ") + std::strerror(errno));
  std::string bytes(std::size_t(size), '\0');
  in.read(bytes.data(), std::streamsize(bytes.size()));
  const std::size_t got = std::size_t(in.gcount());
  if (got < bytes.size())
    fail(path, "changed while being read: " + std::to_string(got) + " bytes, not " + std::to_string(size));
  return bytes;
}
#else
std::uint64_t regular_file_size(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    if (errno == ENOENT || errno == ENOTDIR) fail(path, "no such file");
    fail(path, std::string("cannot open: ") + std::strerror(errno));
  }
  if (S_ISDIR(st.st_mode)) fail(path, "is a directory, not a mesh file");
  if (S_ISFIFO(st.st_mode)) fail(path, "is a FIFO (named pipe), not a mesh file");
  if (S_ISCHR(st.st_mode) || S_ISBLK(st.st_mode)) fail(path, "is a device, not a mesh file");
  if (S_ISSOCK(st.st_mode)) fail(path, "is a socket, not a mesh file");
  if (!S_ISREG(st.st_mode)) fail(path, "is not a regular file");
  if (::access(path.c_str(), R_OK) != 0) fail(path, std::string("cannot open: ") + std::strerror(errno));
  return std::uint64_t(st.st_size);
}

std::string read_bytes(const std::string& path, std::uint64_t size) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) fail(path, std::string("cannot open: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    fail(path, "is not a regular file");
  }
  std::string bytes(std::size_t(size), '\0');
  std::size_t got = 0;
  while (got < bytes.size()) {
    const ssize_t n = ::read(fd, &bytes[got], bytes.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      fail(path, std::string("read failed: ") + std::strerror(err));
    }
    if (n == 0) break;
    got += std::size_t(n);
  }
  ::close(fd);
  if (got < bytes.size())
    fail(path, "changed while being read: " + std::to_string(got) + " bytes, not " + std::to_string(size));
  return bytes;
}
#endif

}  // namespace readers

namespace {

namespace fs = std::filesystem;
using readers::fail;

/// The file's format and size, or a refusal: missing, not a regular file,
/// unsupported, unreadable or empty.
std::pair<mesh_format, std::uint64_t> check_file(const std::string& path) {
  const std::uint64_t size = readers::regular_file_size(path);
  const auto format = format_of(path);
  if (!format)
    fail(path, "unsupported format '" + files::text_of(files::path_of(path).extension()) +
                   "' (supported: .obj .off .ply .stl .gltf .glb)");
  if (size == 0) fail(path, "empty file");
  return {*format, size};
}

/// What every reader's result must satisfy.
void validate(const std::string& path, mesh_format format, scene_data& s) {
  mesh& m = s.geometry;
  if (m.positions.empty()) fail(path, std::string("no vertices (empty, or not a valid ") + name_of(format) + " file)");
  for (std::size_t i = 0; i < m.positions.size(); ++i)
    if (!posetween::detail::finite(m.positions[i]))
      fail(path, "vertex " + std::to_string(i) + " has a non-finite coordinate");
  for (const std::uint32_t i : m.face_indices)
    if (i >= m.positions.size()) fail(path, "a face refers to vertex " + std::to_string(i) + ", past the last vertex");
  // Attributes are one per vertex or none (a reader's bug otherwise; the
  // later stages index them by vertex).
  if (!m.normals.empty() && m.normals.size() != m.positions.size())
    fail(path, "has " + std::to_string(m.normals.size()) + " normals for " + std::to_string(m.positions.size()) + " vertices");
  if (!m.texcoords.empty() && m.texcoords.size() != m.positions.size())
    fail(path, "has " + std::to_string(m.texcoords.size()) + " texture coordinates for " +
                   std::to_string(m.positions.size()) + " vertices");
  // Normals that are not finite would poison every frame: drop them.
  for (const auto& n : m.normals)
    if (!posetween::detail::finite(n)) {
      m.normals.clear();
      s.warnings.push_back("non-finite normals were dropped");
      break;
    }
}

}  // namespace

scene_data read_scene(const std::string& path) {
  const auto [format, size] = check_file(path);
  scene_data s = is_gltf(format)               ? readers::read_gltf(path, size)
            : format == mesh_format::ply ? readers::read_ply(path, size)
            : format == mesh_format::obj ? readers::read_obj(path, size)
                                         : readers::read_openmesh(path, format, size);
  validate(path, format, s);
  return s;
}

}  // namespace posetween::scene
