#pragma once
// The few file operations the stages make below std::filesystem, one
// implementation per platform: POSIX descriptors on Linux, the wide (UTF-16)
// API on Windows, where a narrow path is read in the ANSI code page and a
// user called Jérôme could not open C:\Users\Jérôme\start.obj. Every path
// here is UTF-8 text, as the job and the C ABI give it.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

namespace posetween::scene::files {

/// UTF-8 text as a filesystem path (on Windows: converted to UTF-16).
std::filesystem::path path_of(const std::string& utf8);
/// A path as UTF-8 text again.
std::string text_of(const std::filesystem::path& p);

/// Why the last failure of this thread's call failed (strerror of errno).
std::string last_reason();

/// A new file, truncated, for writing only, not inherited by child processes;
/// -1 on failure (last_reason says why).
int create_for_writing(const std::string& utf8);
/// Writes up to n bytes; the count written, or -1 (EINTR retried inside).
long long write_some(int fd, const char* data, std::size_t n);
/// 0 on success.
int close_file(int fd);
/// Removes a file; 0 on success.
int remove_file(const std::string& utf8);
/// Renames over an existing file; 0 on success.
int rename_over(const std::string& from, const std::string& to);

/// This process's id (for temporary names).
long process_id();

}  // namespace posetween::scene::files
