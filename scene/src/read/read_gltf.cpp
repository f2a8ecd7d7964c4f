// glTF and GLB through tinygltf: every triangle primitive of the default
// scene, node world transforms applied (normals by the inverse transpose,
// winding flipped under a negative determinant), each mesh node a part.
// Accessors are bounds-checked against their buffers before a byte is read.

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <limits>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>
#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include "common/files.hpp"
#include "read/gltf_draco.hpp"
#include "read/readers.hpp"

namespace posetween::scene::readers {
namespace {

/// One component of an accessor element as a double (normalised integers
/// mapped as the spec says); false for a component type glTF does not have.
bool component_value(int type, bool normalized, const unsigned char* p, double& v) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: { float f; std::memcpy(&f, p, 4); v = f; return true; }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: v = normalized ? *p / 255.0 : *p; return true;
    case TINYGLTF_COMPONENT_TYPE_BYTE: { std::int8_t s; std::memcpy(&s, p, 1); v = normalized ? std::max(s / 127.0, -1.0) : s; return true; }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { std::uint16_t u; std::memcpy(&u, p, 2); v = normalized ? u / 65535.0 : u; return true; }
    case TINYGLTF_COMPONENT_TYPE_SHORT: { std::int16_t s; std::memcpy(&s, p, 2); v = normalized ? std::max(s / 32767.0, -1.0) : s; return true; }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { std::uint32_t u; std::memcpy(&u, p, 4); v = u; return true; }
    default: return false;
  }
}

/// Where an accessor's elements are: the first byte and the stride, with
/// the accessor, its view and its buffer checked so that no element reaches
/// past the buffer (nor overflows the arithmetic on the way).
struct accessor_span {
  const unsigned char* base;
  std::size_t stride;
  int component_size;
};

accessor_span span_of(const tinygltf::Model& m, const tinygltf::Accessor& a, int width, const std::string& path,
                      const std::string& what) {
  if (a.sparse.isSparse) fail(path, what + ": sparse accessors are not supported");
  if (tinygltf::GetNumComponentsInType(std::uint32_t(a.type)) != width) fail(path, what + ": unexpected accessor type");
  if (a.bufferView < 0 || std::size_t(a.bufferView) >= m.bufferViews.size())
    fail(path, what + ": accessor without buffer data");
  const auto& view = m.bufferViews[std::size_t(a.bufferView)];
  if (view.buffer < 0 || std::size_t(view.buffer) >= m.buffers.size()) fail(path, what + ": bad buffer");
  const auto& buffer = m.buffers[std::size_t(view.buffer)].data;
  const int csize = tinygltf::GetComponentSizeInBytes(std::uint32_t(a.componentType));
  if (csize <= 0) fail(path, what + ": bad component type");
  const std::size_t elem = std::size_t(csize) * std::size_t(width);
  const std::size_t stride = view.byteStride ? view.byteStride : elem;
  if (a.count > 0) {
    const bool fits = view.byteOffset <= buffer.size() && view.byteLength <= buffer.size() - view.byteOffset &&
                      a.count <= buffer.size() && stride <= buffer.size() && a.byteOffset <= view.byteLength &&
                      stride * (a.count - 1) + elem <= view.byteLength - a.byteOffset;
    if (!fits) fail(path, what + ": accessor reaches past the end of its buffer");
  }
  return {buffer.data() + view.byteOffset + a.byteOffset, stride, csize};
}

/// Reads accessor `index` as `width` doubles per element, bounds checked.
std::vector<double> read_accessor(const tinygltf::Model& m, int index, int width, const std::string& path,
                                  const char* what) {
  if (index < 0 || std::size_t(index) >= m.accessors.size()) fail(path, std::string(what) + ": no such accessor");
  const auto& a = m.accessors[std::size_t(index)];
  const accessor_span span = span_of(m, a, width, path, what);
  std::vector<double> out(a.count * std::size_t(width));
  for (std::size_t i = 0; i < a.count; ++i)
    for (int c = 0; c < width; ++c)
      if (!component_value(a.componentType, a.normalized, span.base + i * span.stride + std::size_t(c * span.component_size),
                           out[i * std::size_t(width) + std::size_t(c)]))
        fail(path, std::string(what) + ": unsupported component type");
  return out;
}

glm::dmat4 local_matrix(const tinygltf::Node& n) {
  if (n.matrix.size() == 16) return glm::make_mat4(n.matrix.data());
  glm::dmat4 m(1.0);
  if (n.translation.size() == 3) m = glm::translate(m, glm::dvec3(n.translation[0], n.translation[1], n.translation[2]));
  if (n.rotation.size() == 4)
    m = m * glm::mat4_cast(glm::dquat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]));
  if (n.scale.size() == 3) m = glm::scale(m, glm::dvec3(n.scale[0], n.scale[1], n.scale[2]));
  return m;
}

bool load_image_nothing(tinygltf::Image*, const int, std::string*, std::string*, int, int,
                        const unsigned char*, int, void*) {
  return true;  // posetween moves geometry; images are neither needed nor checked
}

/// tinygltf's file reader for external buffers and images: regular files
/// only (never a FIFO, a device such as /dev/zero, a directory), read once
/// to the size they have when opened.
bool read_external(std::vector<unsigned char>* out, std::string* err, const std::string& path, void*) {
  try {
    const std::uint64_t size = regular_file_size(path);
    const std::string bytes = read_bytes(path, size);
    out->assign(bytes.begin(), bytes.end());
    return true;
  } catch (const io_error& e) {
    if (err) *err += e.what();
    return false;
  }
}

bool exists_regular(const std::string& path, void*) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

/// How deeply the JSON text nests arrays and objects (outside strings),
/// stopping as soon as it exceeds `limit`. tinygltf converts `extras` and
/// `extensions` recursively: a document nested thousands deep overflows the
/// stack there, so it is refused before tinygltf sees it.
int json_depth(const char* p, const char* end, int limit) {
  int depth = 0, deepest = 0;
  bool in_string = false;
  for (; p < end; ++p) {
    const char c = *p;
    if (in_string) {
      if (c == '\\') ++p;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
      if (deepest > limit) break;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return deepest;
}

/// Deeper than any glTF needs (the schema nests about 6 levels; `extras` are
/// free-form), shallow enough for tinygltf's recursion on a small stack.
constexpr int max_json_depth = 64;

/// Refuses a glTF 1.0 document by name (tinygltf reads 2.0 only, and says
/// "has no scene" or "asset object not found" of a 1.0 file).
void refuse_gltf_1(const std::string& path, const nlohmann::json& doc) {
  if (doc.is_discarded() || !doc.is_object()) return;
  // 1.0: asset.version "1.x", or its collections are objects keyed by id
  // (2.0's are arrays)
  const auto asset = doc.find("asset");
  bool v1 = asset != doc.end() && asset->is_object() && asset->contains("version") && (*asset)["version"].is_string() &&
            (*asset)["version"].get<std::string>().rfind("1", 0) == 0;
  for (const char* key : {"scenes", "nodes", "meshes", "accessors"})
    v1 = v1 || (doc.contains(key) && doc[key].is_object());
  if (v1) fail(path, "a glTF 1.0 document: only glTF 2.0 is read (convert it, e.g. with Blender or gltf-pipeline)");
}

/// The JSON chunk of a GLB (the whole text of a .gltf), or a refusal.
std::pair<const char*, const char*> json_text(const std::string& path, const std::string& bytes, bool binary) {
  const char* begin = bytes.data();
  const char* end = begin + bytes.size();
  if (!binary) return {begin, end};
  std::uint32_t header[5];
  if (bytes.size() < sizeof header) fail(path, "not a valid GLB file: shorter than its header");
  std::memcpy(header, begin, sizeof header);
  if (header[0] != 0x46546C67u) fail(path, "not a valid GLB file: no 'glTF' magic");
  if (header[1] == 1) fail(path, "a glTF 1.0 GLB: only glTF 2.0 is read (convert it, e.g. with Blender or gltf-pipeline)");
  if (header[4] != 0x4E4F534Au) fail(path, "not a valid GLB file: its first chunk is not JSON");
  if (header[3] > bytes.size() - sizeof header) fail(path, "not a valid GLB file: its JSON chunk reaches past the end");
  return {begin + sizeof header, begin + sizeof header + header[3]};
}

tinygltf::Model load_model(const std::string& path, std::uint64_t size) {
  const bool binary = format_of(path) == mesh_format::glb;
  if (size > std::numeric_limits<std::uint32_t>::max())  // tinygltf takes 32-bit sizes; GLB's own lengths are 32 bits
    fail(path, "larger than 4 GiB, which glTF cannot address");
  const std::string bytes = read_bytes(path, size);
  const auto [json_begin, json_end] = json_text(path, bytes, binary);
  if (json_depth(json_begin, json_end, max_json_depth) > max_json_depth)
    fail(path, "its JSON nests deeper than " + std::to_string(max_json_depth) + " levels");
  nlohmann::json doc = nlohmann::json::parse(json_begin, json_end, nullptr, false);
  refuse_gltf_1(path, doc);
  // Compressed primitives: tinygltf is given the document without their
  // indices (see gltf_draco.hpp); any other file exactly as it is.
  std::string edited;
  if (drop_draco_indices(doc)) {
    edited = doc.dump();
    if (binary) edited = glb_with_json(bytes, std::size_t(json_end - bytes.data()), edited);
    if (edited.size() > std::numeric_limits<std::uint32_t>::max()) fail(path, "larger than 4 GiB, which glTF cannot address");
  }
  const std::string& input = edited.empty() ? bytes : edited;

  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(load_image_nothing, nullptr);
  tinygltf::FsCallbacks fs{};
  fs.FileExists = exists_regular;
  fs.ExpandFilePath = tinygltf::ExpandFilePath;  // the identity in tinygltf 2.7 (no wordexp)
  fs.ReadWholeFile = read_external;
  fs.WriteWholeFile = nullptr;
  loader.SetFsCallbacks(fs);
  tinygltf::Model model;
  std::string err, warn;
  std::string dir = files::text_of(files::path_of(path).parent_path());
  if (dir.empty()) dir = ".";
  const bool ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, reinterpret_cast<const unsigned char*>(input.data()),
                                                       unsigned(input.size()), dir)
                         : loader.LoadASCIIFromString(&model, &err, &warn, input.data(), unsigned(input.size()), dir);
  if (!ok) {
    std::string why = err.empty() ? "tinygltf could not read it" : err;
    while (!why.empty() && (why.back() == '\n' || why.back() == ' ')) why.pop_back();
    std::replace(why.begin(), why.end(), '\n', ' ');
    fail(path, "not a valid " + std::string(binary ? "GLB" : "glTF") + " file: " + why);
  }
  if (model.scenes.empty()) fail(path, "has no scene");
  return model;
}

/// Appends the primitives of the default scene's mesh nodes to a scene.
class scene_builder {
 public:
  scene_builder(const std::string& path, const tinygltf::Model& model, std::uint64_t budget)
      : path_(path), model_(model), budget_(budget), draco_(path, model) {}

  /// Walks the tree under each root without recursion (a chain of 100,000
  /// nodes is a valid file): every node at most once, so a cycle or a node
  /// with two parents is refused, not walked forever or exponentially.
  /// Counts the vertices it will create first, against `budget`.
  void walk(const std::vector<int>& roots) {
    std::vector<bool> seen(model_.nodes.size(), false);
    struct item {
      int node, parent;
    };
    std::vector<item> order, todo;
    for (auto it = roots.rbegin(); it != roots.rend(); ++it) todo.push_back({*it, -1});
    std::uint64_t vertices = 0;
    while (!todo.empty()) {
      const item at = todo.back();
      todo.pop_back();
      if (at.node < 0 || std::size_t(at.node) >= model_.nodes.size()) fail(path_, "a scene refers to a missing node");
      if (seen[std::size_t(at.node)]) fail(path_, "its node hierarchy has a cycle or a node with two parents");
      seen[std::size_t(at.node)] = true;
      order.push_back(at);
      const auto& node = model_.nodes[std::size_t(at.node)];
      vertices += vertices_of(node.mesh);
      if (vertices > budget_)
        fail(path_, "its nodes instance more than " + std::to_string(budget_) + " vertices, more than a file of its size can mean");
      for (auto c = node.children.rbegin(); c != node.children.rend(); ++c) todo.push_back({*c, at.node});
    }
    out_.nodes.resize(model_.nodes.size());
    for (const item& at : order) {  // depth first, parents before children
      const auto& node = model_.nodes[std::size_t(at.node)];
      scene_node& info = out_.nodes[std::size_t(at.node)];
      info.name = node.name;
      info.parent = at.parent;
      info.mesh = node.mesh;
      info.local = local_matrix(node);
      info.world = at.parent < 0 ? info.local : out_.nodes[std::size_t(at.parent)].world * info.local;
      if (node.mesh >= 0) add_mesh_node(at.node, node, info.world);
    }
  }

  scene_data finish() {
    if (!all_normals_) out_.geometry.normals.clear();
    if (!all_texcoords_) out_.geometry.texcoords.clear();
    if (skipped_) out_.warnings.push_back(std::to_string(skipped_) + " primitives without positions or of an unknown mode were skipped");
    if (out_.geometry.positions.empty()) fail(path_, "no primitive with positions in its default scene");
    return std::move(out_);
  }

 private:
  void add_mesh_node(int index, const tinygltf::Node& node, const glm::dmat4& world) {
    if (std::size_t(node.mesh) >= model_.meshes.size()) fail(path_, "a node refers to a missing mesh");
    const auto& m = model_.meshes[std::size_t(node.mesh)];
    part p;
    p.name = node.name.empty() ? m.name : node.name;
    p.node = index;
    const std::size_t v0 = out_.geometry.positions.size(), f0 = out_.geometry.face_sizes.size();
    for (const auto& prim : m.primitives) add_primitive(prim, node.mesh, world);
    for (std::size_t v = v0; v < out_.geometry.positions.size(); ++v) p.vertices.push_back(std::uint32_t(v));
    for (std::size_t f = f0; f < out_.geometry.face_sizes.size(); ++f) p.faces.push_back(std::uint32_t(f));
    if (!p.vertices.empty()) out_.parts.push_back(std::move(p));
  }

  void add_primitive(const tinygltf::Primitive& prim, int mesh_index, const glm::dmat4& world) {
    // Every primitive mode: triangles, strips and fans become triangles;
    // points and lines (0 to 3: a scan, a wireframe) are vertices of the
    // part without faces, which moves as rigidly as the rest.
    if (prim.mode < -1 || prim.mode > TINYGLTF_MODE_TRIANGLE_FAN) { ++skipped_; return; }
    if (prim.attributes.find("POSITION") == prim.attributes.end()) { ++skipped_; return; }
    // A compressed primitive's attributes and triangles come from its Draco
    // data; an attribute the extension does not map, from its accessor.
    draco_geometry packed;
    const bool draco = draco_decoder::compressed(prim);
    if (draco) packed = draco_.geometry(prim, mesh_index, budget_);
    const auto attribute = [&](const char* name, int width, const std::vector<double>& decoded, std::vector<double>& out) {
      if (!decoded.empty()) { out = decoded; return true; }
      const auto it = prim.attributes.find(name);
      if (it == prim.attributes.end()) return false;
      out = read_accessor(model_, it->second, width, path_, name);
      return true;
    };
    mesh& out = out_.geometry;
    std::vector<double> p, n, t;
    attribute("POSITION", 3, packed.positions, p);
    const std::size_t base = out.positions.size(), count = p.size() / 3;
    if (count > budget_ - std::min<std::uint64_t>(budget_, base))
      fail(path_, "its primitives hold more than " + std::to_string(budget_) + " vertices, more than a file of its size can mean");
    for (std::size_t i = 0; i < count; ++i) {
      const glm::dvec4 w = world * glm::dvec4(p[3 * i], p[3 * i + 1], p[3 * i + 2], 1.0);
      out.positions.emplace_back(w.x, w.y, w.z);
    }
    if (all_normals_ && attribute("NORMAL", 3, packed.normals, n)) add_normals(n, glm::inverseTranspose(glm::dmat3(world)), base, count);
    else all_normals_ = false;
    if (all_texcoords_ && attribute("TEXCOORD_0", 2, packed.texcoords, t)) add_texcoords(t, base, count);
    else all_texcoords_ = false;
    const bool flip = glm::determinant(glm::dmat3(world)) < 0;
    if (draco) {
      for (const std::uint32_t i : packed.triangles)
        if (i >= count) fail(path_, "a Draco triangle points past the end of its primitive's POSITION values");
      add_triangles(packed.triangles, TINYGLTF_MODE_TRIANGLES, base, flip);
      return;
    }
    const int mode = prim.mode == -1 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
    const std::vector<std::uint32_t> idx = indices_of(prim, count);
    if (mode >= TINYGLTF_MODE_TRIANGLES) add_triangles(idx, mode, base, flip);
    else add_points_and_lines(idx, mode, base);
  }

  /// Points (mode 0), separate lines (1), a loop (2) or a strip (3), for the
  /// outputs that can hold them (OBJ 'p' and 'l').
  void add_points_and_lines(const std::vector<std::uint32_t>& idx, int mode, std::size_t base) {
    mesh& out = out_.geometry;
    const auto line = [&](std::size_t from, std::size_t n, bool loop) {
      if (n < 2) return;
      out.line_sizes.push_back(std::uint32_t(n + (loop ? 1 : 0)));
      for (std::size_t k = 0; k < n; ++k) out.line_indices.push_back(std::uint32_t(base) + idx[from + k]);
      if (loop) out.line_indices.push_back(std::uint32_t(base) + idx[from]);
    };
    if (mode == TINYGLTF_MODE_POINTS)
      for (const std::uint32_t i : idx) out.point_indices.push_back(std::uint32_t(base) + i);
    else if (mode == TINYGLTF_MODE_LINE)
      for (std::size_t k = 0; k + 1 < idx.size(); k += 2) line(k, 2, false);
    else
      line(0, idx.size(), mode == TINYGLTF_MODE_LINE_LOOP && idx.size() > 2);
  }

  void add_normals(const std::vector<double>& n, const glm::dmat3& nmat, std::size_t base, std::size_t count) {
    if (n.size() != count * 3) fail(path_, "NORMAL and POSITION counts differ");
    auto& normals = out_.geometry.normals;
    normals.resize(base);
    for (std::size_t i = 0; i < count; ++i) normals.push_back(nmat * vec3d(n[3 * i], n[3 * i + 1], n[3 * i + 2]));
  }

  void add_texcoords(const std::vector<double>& t, std::size_t base, std::size_t count) {
    if (t.size() / 2 != count) fail(path_, "TEXCOORD_0 and POSITION counts differ");
    auto& uv = out_.geometry.texcoords;
    uv.resize(base);
    for (std::size_t i = 0; i < count; ++i) uv.emplace_back(t[2 * i], t[2 * i + 1]);
  }

  /// The primitive's vertex indices (its own, or 0, 1, ... without an accessor).
  std::vector<std::uint32_t> indices_of(const tinygltf::Primitive& prim, std::size_t count) const {
    std::vector<std::uint32_t> idx;
    if (prim.indices >= 0) {
      const int type = std::size_t(prim.indices) < model_.accessors.size() ? model_.accessors[std::size_t(prim.indices)].componentType : -1;
      if (type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
          type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        fail(path_, "indices: not an accessor of unsigned integers");
      for (const double v : read_accessor(model_, prim.indices, 1, path_, "indices")) {
        if (!(v >= 0 && v < double(count))) fail(path_, "an index points past the end of its primitive's vertices");
        idx.push_back(std::uint32_t(v));
      }
    } else {
      for (std::size_t i = 0; i < count; ++i) idx.push_back(std::uint32_t(i));
    }
    return idx;
  }

  /// Triangles (mode 4), a strip (5: triangle i is i, i+1, i+2, every other
  /// one turned to keep the winding) or a fan (6: 0, i+1, i+2); degenerate
  /// triangles of strips (a repeated index, used to join strips) are dropped.
  void add_triangles(const std::vector<std::uint32_t>& idx, int mode, std::size_t base, bool flip) {
    if (mode == TINYGLTF_MODE_TRIANGLES && idx.size() % 3)
      fail(path_, "a triangle primitive's index count is not a multiple of 3");
    mesh& out = out_.geometry;
    const auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
      if (a == b || b == c || a == c) return;
      out.face_sizes.push_back(3);
      out.face_indices.push_back(std::uint32_t(base) + a);
      out.face_indices.push_back(std::uint32_t(base) + (flip ? c : b));
      out.face_indices.push_back(std::uint32_t(base) + (flip ? b : c));
    };
    if (mode == TINYGLTF_MODE_TRIANGLES) {
      for (std::size_t i = 0; i + 2 < idx.size(); i += 3) {
        out.face_sizes.push_back(3);
        out.face_indices.push_back(std::uint32_t(base) + idx[i]);
        out.face_indices.push_back(std::uint32_t(base) + idx[flip ? i + 2 : i + 1]);
        out.face_indices.push_back(std::uint32_t(base) + idx[flip ? i + 1 : i + 2]);
      }
    } else if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
      for (std::size_t i = 0; i + 2 < idx.size(); ++i)
        i % 2 ? add(idx[i + 1], idx[i], idx[i + 2]) : add(idx[i], idx[i + 1], idx[i + 2]);
    } else {
      for (std::size_t i = 1; i + 1 < idx.size(); ++i) add(idx[0], idx[i], idx[i + 1]);
    }
  }

  /// The POSITION vertices of mesh `index` (0 for none or a bad index, which
  /// add_mesh_node refuses later).
  std::uint64_t vertices_of(int index) const {
    if (index < 0 || std::size_t(index) >= model_.meshes.size()) return 0;
    std::uint64_t n = 0;
    for (const auto& prim : model_.meshes[std::size_t(index)].primitives) {
      const auto it = prim.attributes.find("POSITION");
      if (it == prim.attributes.end() || it->second < 0 || std::size_t(it->second) >= model_.accessors.size()) continue;
      // As many as the view can hold (3 bytes a vertex at the least); a
      // count past that is refused when the accessor is read.
      const auto& a = model_.accessors[std::size_t(it->second)];
      if (a.bufferView >= 0 && std::size_t(a.bufferView) < model_.bufferViews.size())
        n += std::min<std::uint64_t>(a.count, model_.bufferViews[std::size_t(a.bufferView)].byteLength / 3);
      else if (draco_decoder::compressed(prim))
        n += a.count;  // what the compressed data claims (add_primitive checks what it holds)
    }
    return n;
  }

  const std::string& path_;
  const tinygltf::Model& model_;
  const std::uint64_t budget_;
  draco_decoder draco_;
  scene_data out_;
  bool all_normals_ = true, all_texcoords_ = true;
  std::size_t skipped_ = 0;
};

}  // namespace

scene_data read_gltf(const std::string& path, std::uint64_t size) {
  const tinygltf::Model model = load_model(path, size);
  const int scene_index =
      model.defaultScene >= 0 && std::size_t(model.defaultScene) < model.scenes.size() ? model.defaultScene : 0;
  // Instancing repeats a mesh's vertices per node: at most what 64 times the
  // file's bytes would hold as doubles, plus a million, and never past the
  // 32-bit vertex indices.
  const std::uint64_t budget = std::min<std::uint64_t>(std::numeric_limits<std::uint32_t>::max(),
                                                       64 * size / 24 + 1000000);
  scene_builder b(path, model, budget);
  b.walk(model.scenes[std::size_t(scene_index)].nodes);
  return b.finish();
}

}  // namespace posetween::scene::readers
