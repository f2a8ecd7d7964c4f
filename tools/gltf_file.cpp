#include "gltf_file.hpp"

#include <algorithm>
#include <cstdint>

#include "errors.hpp"
#include "output_files.hpp"

namespace tween {
namespace {

constexpr std::string_view data_uri = "\"data:application/octet-stream;base64,";

/// Appends the base64 of `in` (a multiple of 3 bytes unless it is the last
/// piece, so that pieces encoded one after another make the whole).
void append_base64(std::string_view in, std::string& out) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  out.reserve(out.size() + (in.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < in.size(); i += 3) {
    std::uint32_t v = std::uint32_t(static_cast<unsigned char>(in[i])) << 16;
    if (i + 1 < in.size()) v |= std::uint32_t(static_cast<unsigned char>(in[i + 1])) << 8;
    if (i + 2 < in.size()) v |= std::uint32_t(static_cast<unsigned char>(in[i + 2]));
    out += t[(v >> 18) & 63];
    out += t[(v >> 12) & 63];
    out += i + 1 < in.size() ? t[(v >> 6) & 63] : '=';
    out += i + 2 < in.size() ? t[v & 63] : '=';
  }
}

}  // namespace

void frame_glb(const std::string& path, std::string json, std::size_t bin, gltf_bytes& out) {
  while (json.size() % 4) json.push_back(' ');
  const std::size_t padding = (4 - bin % 4) % 4;
  const std::uint64_t total = 12 + 8 + std::uint64_t(json.size()) + (bin ? 8 + std::uint64_t(bin) + padding : 0);
  if (total > 0xFFFFFFFFu)
    throw io_error(path + ": the GLB would take " + std::to_string(total) +
                   " bytes, past the format's 4 GiB limit (write frames, or fewer vertices)");
  std::string& h = out.head;
  h.clear();
  h.reserve(28 + json.size());
  const auto put = [&](std::uint32_t v) {
    for (int b = 0; b < 4; ++b) h.push_back(char((v >> (8 * b)) & 0xFF));  // little-endian on any host
  };
  put(0x46546C67u);  // "glTF"
  put(2);
  put(std::uint32_t(total));
  put(std::uint32_t(json.size()));
  put(0x4E4F534Au);  // "JSON"
  h += json;
  if (bin) {
    put(std::uint32_t(bin + padding));
    put(0x004E4942u);  // "BIN\0"
  }
  out.bin_base64 = false;
  out.tail.assign(padding, '\0');
}

void frame_gltf_data_uri(const std::string& path, const std::string& json, gltf_bytes& out) {
  const std::size_t at = json.find(data_uri);
  if (at == std::string::npos) throw io_error(path + ": the glTF document has no data URI for its buffer");
  const std::size_t split = at + data_uri.size();
  out.head.assign(json, 0, split);
  out.tail.assign(json, split, std::string::npos);
  out.bin_base64 = true;
}

void write_gltf(output_set& outputs, std::size_t i, const gltf_bytes& bytes) {
  const std::string_view bin(reinterpret_cast<const char*>(bytes.bin.data()), bytes.bin.size());
  if (!bytes.bin_base64) {
    outputs.write(i, {bytes.head, bin, bytes.tail});
    return;
  }
  outputs.write_with(i, [&](const output_set::sink& put) {
    put(bytes.head);
    std::string text;
    constexpr std::size_t chunk = 3 << 20;  // 3 MiB of bytes, 4 MiB of text at a time
    for (std::size_t at = 0; at < bin.size(); at += chunk) {
      text.clear();
      append_base64(bin.substr(at, std::min(chunk, bin.size() - at)), text);
      put(text);
    }
    put(bytes.tail);
  });
}

std::string base64(std::string_view bytes) {
  std::string out;
  append_base64(bytes, out);
  return out;
}

}  // namespace tween
