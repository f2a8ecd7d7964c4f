#include "common/files.hpp"

#include <cerrno>
#include <cstring>
#include <system_error>

#ifdef _WIN32
#include <fcntl.h>
#include <io.h>
#include <process.h>
#include <sys/stat.h>
#include <windows.h>
#else
#include <fcntl.h>
#include <unistd.h>
#endif

namespace posetween::scene::files {

std::filesystem::path path_of(const std::string& utf8) {
#ifdef _WIN32
  return std::filesystem::u8path(utf8);
#else
  return std::filesystem::path(utf8);
#endif
}

std::string text_of(const std::filesystem::path& p) {
#ifdef _WIN32
  const auto u8 = p.u8string();
  return std::string(u8.begin(), u8.end());
#else
  return p.string();
#endif
}

std::string last_reason() { return std::strerror(errno); }

int create_for_writing(const std::string& utf8) {
#ifdef _WIN32
  // A mode, so that the file is not made read-only (tinygltf 2.7's _wopen
  // forgets it: a second write then fails for a non-administrator).
  return ::_wopen(path_of(utf8).c_str(), _O_WRONLY | _O_CREAT | _O_TRUNC | _O_BINARY | _O_NOINHERIT,
                  _S_IREAD | _S_IWRITE);
#else
  return ::open(utf8.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
#endif
}

long long write_some(int fd, const char* data, std::size_t n) {
  for (;;) {
#ifdef _WIN32
    const int chunk = int(n > (1u << 30) ? (1u << 30) : n);
    const long long r = ::_write(fd, data, unsigned(chunk));
#else
    const long long r = ::write(fd, data, n);
#endif
    if (r < 0 && errno == EINTR) continue;
    return r;
  }
}

int close_file(int fd) {
#ifdef _WIN32
  return ::_close(fd);
#else
  return ::close(fd);
#endif
}

int remove_file(const std::string& utf8) {
  std::error_code ec;
  if (std::filesystem::remove(path_of(utf8), ec)) return 0;
  errno = ec ? ec.value() : ENOENT;
  return -1;
}

int rename_over(const std::string& from, const std::string& to) {
#ifdef _WIN32
  if (::MoveFileExW(path_of(from).c_str(), path_of(to).c_str(), MOVEFILE_REPLACE_EXISTING | MOVEFILE_WRITE_THROUGH))
    return 0;
  errno = EACCES;
  return -1;
#else
  return ::rename(from.c_str(), to.c_str());
#endif
}

long process_id() {
#ifdef _WIN32
  return long(::_getpid());
#else
  return long(::getpid());
#endif
}

}  // namespace posetween::scene::files
