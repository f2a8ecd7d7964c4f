#include "write/output_files.hpp"

#include "common/files.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <shared_mutex>
#include <stdexcept>
#include <system_error>
#include <vector>


namespace posetween::scene {
namespace {
namespace fs = std::filesystem;

std::string reason(int err) { return std::strerror(err); }

/// Every file operation of every output_set holds this gate shared; the
/// emergency exit (abandon_all) takes it exclusively and never gives it
/// back, so that no file appears after it has cleaned up. The registry of
/// live sets changes under the exclusive lock. Never destroyed: the
/// signal watcher may use it while the process exits.
std::shared_mutex& gate() {
  static auto* m = new std::shared_mutex;
  return *m;
}
std::vector<output_set*>& registry() {
  static auto* r = new std::vector<output_set*>;
  return *r;
}
}  // namespace

std::string frame_pattern::path(long number) const {
  std::string digits = std::to_string(number < 0 ? -number : number);
  const std::size_t sign = number < 0 ? 1 : 0;
  if (int(digits.size() + sign) < width)
    digits.insert(0, std::size_t(width) - digits.size() - sign, zero_pad ? '0' : ' ');
  if (number < 0) digits.insert(zero_pad ? 0 : digits.find_first_not_of(' '), "-");
  return prefix + digits + suffix;
}

std::optional<frame_pattern> parse_pattern(const std::string& path) {
  frame_pattern p;
  std::string* part = &p.prefix;
  bool found = false;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (path[i] != '%') {
      part->push_back(path[i]);
      continue;
    }
    if (i + 1 < path.size() && path[i + 1] == '%') {
      part->push_back('%');
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    if (j < path.size() && path[j] == '0') {
      p.zero_pad = true;
      ++j;
    }
    std::size_t w = j;
    while (j < path.size() && std::isdigit(static_cast<unsigned char>(path[j]))) ++j;
    if (j > w) p.width = std::stoi(path.substr(w, j - w));
    if (j >= path.size() || (path[j] != 'd' && path[j] != 'i'))
      throw std::invalid_argument("'" + path + "': a frame pattern takes one integer conversion such as %04d");
    if (found) throw std::invalid_argument("'" + path + "': the frame pattern has more than one % conversion");
    if (p.width > 32) throw std::invalid_argument("'" + path + "': frame number width over 32");
    found = true;
    part = &p.suffix;
    i = j;
  }
  if (!found) return std::nullopt;
  if (p.suffix.find('/') != std::string::npos)
    throw std::invalid_argument("'" + path + "': the frame number must be in the file name, not a directory");
  return p;
}

output_set::output_set(std::vector<std::string> inputs) : inputs_(std::move(inputs)) {
  std::unique_lock lock(gate());
  registry().push_back(this);
}

output_set::~output_set() {
  if (!committed_) rollback();
  std::unique_lock lock(gate());
  auto& r = registry();
  r.erase(std::remove(r.begin(), r.end(), this), r.end());
}

bool output_set::any_planned() {
  std::shared_lock lock(gate());
  for (const output_set* s : registry())
    if (!s->entries_.empty() || !s->created_dirs_.empty()) return true;
  return false;
}

void output_set::abandon_all() noexcept {
  gate().lock();  // held until the process ends
  for (output_set* s : registry())
    if (!s->committed_) s->rollback_locked();
}

void output_set::plan(const std::vector<std::string>& finals) {
  std::shared_lock lock(gate());
  for (const auto& f : finals) {
    const fs::path path = files::path_of(f);
    const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
    std::error_code ec;
    if (!fs::exists(dir, ec)) {
      // Create the missing levels one by one, remembering them for a rollback.
      std::vector<fs::path> missing;
      for (fs::path d = dir; !d.empty() && !fs::exists(d, ec); d = d.parent_path()) missing.push_back(d);
      for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
        if (!fs::create_directory(*it, ec) && ec)
          throw output_error(f + ": cannot create directory '" + files::text_of(*it) + "': " + ec.message());
        created_dirs_.push_back(files::text_of(*it));
      }
    } else if (!fs::is_directory(dir, ec)) {
      throw output_error(f + ": '" + files::text_of(dir) + "' is not a directory");
    }
    if (fs::is_directory(path, ec)) throw std::invalid_argument("'" + f + "' is a directory");
    for (const auto& in : inputs_)
      if (fs::exists(path, ec) && fs::equivalent(path, files::path_of(in), ec))
        throw std::invalid_argument("output '" + f + "' is the input '" + in + "'; refusing to overwrite it");
    entry e;
    e.final_path = f;
    e.existed = fs::exists(path, ec);
    e.temp_path = files::text_of(dir / files::path_of("." + files::text_of(path.filename()) + ".tmp-" +
                                                      std::to_string(files::process_id())));
    entries_.push_back(std::move(e));
  }
}

void output_set::write_with(std::size_t i, const std::function<void(const sink& put)>& produce) {
  // The gate is held for each file operation, not for the whole file: the
  // pieces are made between them (a frame of ten million vertices takes
  // seconds to encode), and an emergency exit waits for one piece's write
  // at most (then this thread waits at the gate until the process ends).
  entry& e = entries_[i];
  int fd = -1;
  {
    std::shared_lock lock(gate());
    fd = files::create_for_writing(e.temp_path);
    if (fd < 0) throw output_error(e.final_path + ": cannot create: " + reason(errno));
    e.written = true;  // from here on a rollback removes it
  }
  struct closer {
    int fd;
    ~closer() {
      if (fd >= 0) files::close_file(fd);
    }
  } file{fd};
  produce([&](std::string_view bytes) {
    std::shared_lock lock(gate());
    const char* p = bytes.data();
    std::size_t left = bytes.size();
    while (left > 0) {
      const long long n = files::write_some(fd, p, left);
      if (n < 0) throw output_error(e.final_path + ": write failed: " + reason(errno));
      p += n;
      left -= std::size_t(n);
    }
  });
  std::shared_lock lock(gate());
  file.fd = -1;
  if (files::close_file(fd) != 0) throw output_error(e.final_path + ": write failed: " + reason(errno));
}

void output_set::commit() {
  std::shared_lock lock(gate());
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    entry& e = entries_[i];
    if (!e.written) continue;
    if (files::rename_over(e.temp_path, e.final_path) != 0) {
      const int err = errno;
      for (std::size_t j = 0; j < i; ++j)  // undo this run's new files
        if (!entries_[j].existed) files::remove_file(entries_[j].final_path);
      rollback_locked();
      throw output_error(e.final_path + ": cannot move into place: " + reason(err));
    }
    e.written = false;
  }
  committed_ = true;
}

void output_set::rollback() noexcept {
  std::shared_lock lock(gate());
  rollback_locked();
}

void output_set::rollback_locked() noexcept {
  for (auto& e : entries_) {
    if (e.written) files::remove_file(e.temp_path);
    e.written = false;
  }
  for (auto it = created_dirs_.rbegin(); it != created_dirs_.rend(); ++it) {
    std::error_code ec;
    fs::remove(files::path_of(*it), ec);  // only succeeds if empty: never removes anything else
  }
  created_dirs_.clear();
}

}  // namespace posetween::scene
