#include "read/gltf_draco.hpp"

#include <cstring>

#include <draco/compression/decode.h>
#include <draco/core/decoder_buffer.h>
#include <draco/mesh/mesh.h>
#include <tiny_gltf.h>

#include "read/readers.hpp"

namespace posetween::scene::readers {
namespace {

using json = nlohmann::json;

void put_u32(std::string& s, std::size_t at, std::uint32_t v) { std::memcpy(&s[at], &v, 4); }

std::string mesh_name(const tinygltf::Model& m, int mesh) {
  const std::string& name = m.meshes[std::size_t(mesh)].name;
  return "mesh " + std::to_string(mesh) + (name.empty() ? "" : " '" + name + "'");
}

}  // namespace

bool drop_draco_indices(json& doc) {
  bool changed = false;
  if (doc.is_object() && doc.contains("meshes") && doc["meshes"].is_array())
    for (json& mesh : doc["meshes"])
      if (mesh.is_object() && mesh.contains("primitives") && mesh["primitives"].is_array())
        for (json& prim : mesh["primitives"])
          if (prim.is_object() && prim.contains("extensions") && prim["extensions"].is_object() &&
              prim["extensions"].contains(draco_extension))
            changed = prim.erase("indices") > 0 || changed;
  return changed;
}

std::string glb_with_json(const std::string& glb, std::size_t json_chunk_end, const std::string& text) {
  std::string padded = text;
  padded.append((4 - padded.size() % 4) % 4, ' ');
  std::string out = glb.substr(0, 12);
  out.append(8, '\0');
  out += padded;
  out.append(glb, json_chunk_end, std::string::npos);
  put_u32(out, 8, std::uint32_t(out.size()));
  put_u32(out, 12, std::uint32_t(padded.size()));
  put_u32(out, 16, 0x4E4F534Au);  // "JSON"
  return out;
}

draco_decoder::draco_decoder(const std::string& path, const tinygltf::Model& model) : path_(path), model_(model) {}
draco_decoder::~draco_decoder() = default;

bool draco_decoder::compressed(const tinygltf::Primitive& prim) {
  return prim.extensions.count(draco_extension) > 0;
}

const draco::Mesh& draco_decoder::decoded(int view, const std::string& where, std::uint64_t max_points) {
  const auto found = meshes_.find(view);
  if (found != meshes_.end()) return *found->second;
  const std::string what = where + ": its Draco data (bufferView " + std::to_string(view) + ")";
  if (view < 0 || std::size_t(view) >= model_.bufferViews.size()) fail(path_, what + " is not a bufferView of the file");
  const tinygltf::BufferView& v = model_.bufferViews[std::size_t(view)];
  if (v.buffer < 0 || std::size_t(v.buffer) >= model_.buffers.size()) fail(path_, what + " refers to a missing buffer");
  const std::vector<unsigned char>& bytes = model_.buffers[std::size_t(v.buffer)].data;
  if (v.byteOffset > bytes.size() || v.byteLength > bytes.size() - v.byteOffset)
    fail(path_, what + " reaches past the end of its buffer");
  draco::DecoderBuffer in;
  in.Init(reinterpret_cast<const char*>(bytes.data() + v.byteOffset), v.byteLength);
  draco::Decoder decoder;
  auto result = decoder.DecodeMeshFromBuffer(&in);
  if (!result.ok()) fail(path_, what + " cannot be decoded: " + result.status().error_msg_string());
  std::unique_ptr<draco::Mesh> mesh = std::move(result).value();
  if (mesh->num_points() > max_points)
    fail(path_, what + " decodes to " + std::to_string(mesh->num_points()) + " points, more than a file of its size can mean");
  return *meshes_.emplace(view, std::move(mesh)).first->second;
}

draco_geometry draco_decoder::geometry(const tinygltf::Primitive& prim, int mesh_index, std::uint64_t max_points) {
  const std::string where = mesh_name(model_, mesh_index);
  const tinygltf::Value& ext = prim.extensions.at(draco_extension);
  if (prim.mode != -1 && prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != TINYGLTF_MODE_TRIANGLE_STRIP)
    fail(path_, where + ": " + draco_extension + " compresses triangles and triangle strips only, not primitive mode " +
                    std::to_string(prim.mode));
  if (!ext.IsObject() || !ext.Get("bufferView").IsInt() || !ext.Get("attributes").IsObject())
    fail(path_, where + ": its " + std::string(draco_extension) + " needs an integer 'bufferView' and an 'attributes' object");
  const draco::Mesh& m = decoded(ext.Get("bufferView").Get<int>(), where, max_points);

  draco_geometry g;
  g.points = m.num_points();
  const tinygltf::Value& ids = ext.Get("attributes");
  const auto take = [&](const char* name, int width, std::vector<double>& out) {
    if (!ids.Has(name)) return;
    const tinygltf::Value& id = ids.Get(name);
    if (!id.IsInt() || id.Get<int>() < 0) fail(path_, where + ": its Draco attribute id for " + name + " is not a count");
    const draco::PointAttribute* a = m.GetAttributeByUniqueId(std::uint32_t(id.Get<int>()));
    if (!a) fail(path_, where + ": its Draco data has no attribute " + std::to_string(id.Get<int>()) + " (for " + name + ")");
    if (a->num_components() < width)
      fail(path_, where + ": its Draco " + name + " has " + std::to_string(int(a->num_components())) +
                      " components, not " + std::to_string(width));
    out.resize(g.points * std::size_t(width));
    for (draco::PointIndex i(0); i < m.num_points(); ++i)
      if (!a->ConvertValue<double>(a->mapped_index(i), std::int8_t(width), &out[i.value() * std::size_t(width)]))
        fail(path_, where + ": its Draco " + name + " values cannot be read as numbers");
  };
  take("POSITION", 3, g.positions);
  take("NORMAL", 3, g.normals);
  take("TEXCOORD_0", 2, g.texcoords);
  g.triangles.reserve(std::size_t(m.num_faces()) * 3);
  for (draco::FaceIndex f(0); f < m.num_faces(); ++f)
    for (const draco::PointIndex& p : m.face(f)) {
      if (p.value() >= m.num_points()) fail(path_, where + ": a Draco face points past the end of its points");
      g.triangles.push_back(p.value());
    }
  return g;
}

}  // namespace posetween::scene::readers
