#pragma once
// The bytes of a glTF 2.0 file around its buffer, so that the buffer goes
// to the file a piece at a time as it is made, never held whole:
// - GLB, the binary container (glTF spec, section 4.4): a 12-byte header,
//   a JSON chunk padded with spaces, the BIN chunk (the buffer) padded with
//   zeros, 32-bit little-endian lengths, at most 4 GiB in all;
// - .gltf with the buffer in a data URI: the JSON up to the URI's comma,
//   the buffer in base64, the rest of the JSON.
// tinygltf's writers hold the buffer, copy it, then hold the whole file
// (for ten million vertices and a morph target: a GLB of 480 MB, a .gltf
// of 640 MB, each held about three times over), and do not check GLB's
// 4 GiB limit.

#include <cstddef>
#include <string>
#include <string_view>

#include "write/byte_sink.hpp"

namespace posetween::scene {

struct around_buffer {
  std::string before, after;
};

/// A GLB of `json` and `bin_size` bytes of BIN data: the header, the JSON
/// chunk and the BIN chunk's header before the data, its padding after (no
/// BIN chunk without data). Throws io_error naming `path` past 4 GiB.
around_buffer glb_around(const std::string& path, std::string json, std::size_t bin_size);

/// A .gltf whose buffer 0 is the first data URI of `json`
/// (`data:application/octet-stream;base64,`, empty): the JSON before the
/// buffer's base64 and after it. Throws io_error naming `path` if `json`
/// has no such URI.
around_buffer data_uri_around(const std::string& path, const std::string& json);

/// RFC 4648 base64, with padding, of the bytes written to it in pieces of
/// any size, handed on to `put` a few MiB at a time.
class base64_stream {
 public:
  explicit base64_stream(const byte_sink& put) : put_(put) {}
  void write(std::string_view bytes);
  /// The last bytes (and padding); call once, at the end.
  void finish();

 private:
  const byte_sink& put_;
  std::string carry_;  // 0 to 2 bytes not yet encoded
  std::string text_;
};

/// RFC 4648 base64 of `bytes`, whole.
std::string base64(std::string_view bytes);

}  // namespace posetween::scene
