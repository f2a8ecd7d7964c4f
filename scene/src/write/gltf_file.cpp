#include "write/gltf_file.hpp"

#include <cstdint>

#include <posetween/scene/errors.hpp>

namespace posetween::scene {
namespace {

constexpr std::string_view data_uri = "\"data:application/octet-stream;base64,";

/// Appends the base64 of `in`; a piece that is not the last must be a
/// multiple of 3 bytes, so that pieces encoded in turn make the whole.
void append_base64(std::string_view in, std::string& out) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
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

around_buffer glb_around(const std::string& path, std::string json, std::size_t bin) {
  while (json.size() % 4) json.push_back(' ');
  const std::size_t padding = (4 - bin % 4) % 4;
  const std::uint64_t total = 12 + 8 + std::uint64_t(json.size()) + (bin ? 8 + std::uint64_t(bin) + padding : 0);
  if (total > 0xFFFFFFFFu)
    throw output_error(path + ": the GLB would take " + std::to_string(total) +
                   " bytes, past the format's 4 GiB limit (write frames, or fewer vertices)");
  around_buffer out;
  std::string& h = out.before;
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
  out.after.assign(padding, '\0');
  return out;
}

around_buffer data_uri_around(const std::string& path, const std::string& json) {
  const std::size_t at = json.find(data_uri);
  if (at == std::string::npos) throw io_error(path + ": the glTF document has no data URI for its buffer");
  const std::size_t split = at + data_uri.size();
  return {json.substr(0, split), json.substr(split)};
}

void base64_stream::write(std::string_view bytes) {
  constexpr std::size_t piece = 3 << 20;  // 3 MiB of bytes, 4 MiB of text
  while (!bytes.empty()) {
    if (!carry_.empty() || bytes.size() < 3) {  // complete a group of 3 first
      const std::size_t take = std::min(bytes.size(), 3 - carry_.size());
      carry_.append(bytes.substr(0, take));
      bytes.remove_prefix(take);
      if (carry_.size() == 3) {
        append_base64(carry_, text_);
        carry_.clear();
      }
      continue;
    }
    const std::size_t whole = std::min(bytes.size() / 3 * 3, piece);
    append_base64(bytes.substr(0, whole), text_);
    bytes.remove_prefix(whole);
    if (text_.size() >= piece / 3 * 4) {
      put_(text_);
      text_.clear();
    }
  }
}

void base64_stream::finish() {
  append_base64(carry_, text_);
  carry_.clear();
  if (!text_.empty()) put_(text_);
  text_.clear();
}

std::string base64(std::string_view bytes) {
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  append_base64(bytes, out);
  return out;
}

}  // namespace posetween::scene
