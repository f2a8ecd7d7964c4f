#pragma once
// KHR_draco_mesh_compression for the glTF reader: the primitives whose
// geometry is a Draco-compressed bufferView, decoded by Debian's libdraco.
//
// tinygltf 2.7 (Debian's, built without TINYGLTF_ENABLE_DRACO) refuses such
// a file outright, since the indices accessor of a compressed primitive has
// no bufferView; and its own Draco path indexes bufferViews, buffers and
// attributes unchecked. So the reader hands tinygltf the document without
// those `indices` (nothing else changes), then decodes each compressed
// bufferView here, checked, once however many primitives or nodes use it.

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace tinygltf {
class Model;
struct Primitive;
}  // namespace tinygltf

namespace draco {
class Mesh;
}  // namespace draco

namespace posetween::scene::readers {

/// The extension's name, as it stands in the JSON.
inline constexpr const char* draco_extension = "KHR_draco_mesh_compression";

/// Removes the `indices` of every primitive of a glTF document that has
/// KHR_draco_mesh_compression (they describe the decoded data, which the
/// decoder gives); whether there were any.
bool drop_draco_indices(nlohmann::json& doc);

/// A GLB's bytes with its JSON chunk replaced by `json` (padded with spaces
/// to 4 bytes, as the GLB format asks), every later chunk as it was.
std::string glb_with_json(const std::string& glb, std::size_t json_chunk_end, const std::string& json);

/// One compressed primitive's geometry: its points' attributes (3 doubles a
/// point for positions and normals, 2 for texture coordinates; empty for an
/// attribute the compressed data does not hold) and its triangles.
struct draco_geometry {
  std::size_t points = 0;
  std::vector<double> positions, normals, texcoords;
  std::vector<std::uint32_t> triangles;
};

/// Decodes the primitives of a model that carry KHR_draco_mesh_compression,
/// each compressed bufferView once.
class draco_decoder {
 public:
  draco_decoder(const std::string& path, const tinygltf::Model& model);
  ~draco_decoder();

  /// Whether `prim` is compressed.
  static bool compressed(const tinygltf::Primitive& prim);

  /// The geometry of compressed primitive `prim` (of mesh `mesh`, for the
  /// messages): the attributes the extension maps, checked (an id the data
  /// does not have, too few components, a point count past `max_points`,
  /// undecodable bytes: refused, naming the file and the mesh).
  draco_geometry geometry(const tinygltf::Primitive& prim, int mesh, std::uint64_t max_points);

 private:
  const draco::Mesh& decoded(int view, const std::string& where, std::uint64_t max_points);

  const std::string& path_;
  const tinygltf::Model& model_;
  std::map<int, std::unique_ptr<draco::Mesh>> meshes_;
};

}  // namespace posetween::scene::readers
