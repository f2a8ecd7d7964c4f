#include "common/text_encoding.hpp"

#include <cstdint>

#include <posetween/scene/errors.hpp>

namespace posetween::scene {
namespace {

void put_utf8(std::string& out, std::uint32_t c) {
  if (c < 0x80) {
    out += char(c);
  } else if (c < 0x800) {
    out += char(0xC0 | (c >> 6));
    out += char(0x80 | (c & 0x3F));
  } else if (c < 0x10000) {
    out += char(0xE0 | (c >> 12));
    out += char(0x80 | ((c >> 6) & 0x3F));
    out += char(0x80 | (c & 0x3F));
  } else {
    out += char(0xF0 | (c >> 18));
    out += char(0x80 | ((c >> 12) & 0x3F));
    out += char(0x80 | ((c >> 6) & 0x3F));
    out += char(0x80 | (c & 0x3F));
  }
}

}  // namespace

std::string as_utf8(const std::string& path, std::string bytes) {
  const auto at = [&](std::size_t i) { return std::uint8_t(bytes[i]); };
  if (bytes.size() >= 3 && at(0) == 0xEF && at(1) == 0xBB && at(2) == 0xBF) return bytes.erase(0, 3);
  const bool big = bytes.size() >= 2 && at(0) == 0xFE && at(1) == 0xFF;
  const bool little = bytes.size() >= 2 && at(0) == 0xFF && at(1) == 0xFE;
  if (!big && !little) return bytes;
  if (bytes.size() % 2) throw io_error(path + ": UTF-16 text (it starts with a byte-order mark) of an odd number of bytes");
  const auto unit = [&](std::size_t i) -> std::uint32_t {
    return big ? std::uint32_t(at(i)) << 8 | at(i + 1) : std::uint32_t(at(i + 1)) << 8 | at(i);
  };
  std::string out;
  out.reserve(bytes.size() / 2);
  for (std::size_t i = 2; i < bytes.size(); i += 2) {
    const std::uint32_t u = unit(i);
    if (u >= 0xD800 && u < 0xDC00 && i + 2 < bytes.size() && unit(i + 2) >= 0xDC00 && unit(i + 2) < 0xE000) {
      put_utf8(out, 0x10000 + ((u - 0xD800) << 10) + (unit(i + 2) - 0xDC00));
      i += 2;
    } else {
      put_utf8(out, u >= 0xD800 && u < 0xE000 ? 0xFFFD : u);
    }
  }
  return out;
}

}  // namespace posetween::scene
