#pragma once
// The bytes of a glTF 2.0 file, held in pieces and written one after
// another, so that the mesh's buffer goes to the file from where it lies:
// - GLB, the binary container (glTF spec, section 4.4): a 12-byte header,
//   a JSON chunk padded with spaces, the BIN chunk (the buffer itself)
//   padded with zeros, 32-bit little-endian lengths, at most 4 GiB;
// - .gltf with the buffer in a data URI: the JSON up to the URI's comma,
//   the buffer in base64 (encoded as it is written), the rest of the JSON.
// tinygltf's writers copy the buffer and then the whole file (for ten
// million vertices, 960 MB at the peak for a GLB, 2.5 GB for a .gltf) and
// do not check GLB's 4 GiB limit.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace tween {

class output_set;

/// An encoded glTF file: `head`, then `bin` (raw, or in base64), then
/// `tail`.
struct gltf_bytes {
  std::string head;
  std::vector<unsigned char> bin;
  bool bin_base64 = false;
  std::string tail;
};

/// A GLB of `json` and `bin_size` bytes of BIN data (out.bin's, or about
/// to be): sets out.head to the header, the JSON chunk and the BIN chunk's
/// header, and out.tail to the BIN data's padding (no BIN chunk without
/// data). Throws io_error naming `path` past 4 GiB.
void frame_glb(const std::string& path, std::string json, std::size_t bin_size, gltf_bytes& out);

/// A .gltf whose first data URI (`data:application/octet-stream;base64,`,
/// empty in `json`) is buffer 0, held in out.bin: splits `json` around
/// it. Throws io_error naming `path` if `json` has no such URI.
void frame_gltf_data_uri(const std::string& path, const std::string& json, gltf_bytes& out);

/// Writes `bytes` as output i of `outputs` (output_set::write).
void write_gltf(output_set& outputs, std::size_t i, const gltf_bytes& bytes);

/// RFC 4648 base64, with padding.
std::string base64(std::string_view bytes);

}  // namespace tween
