// glTF and GLB through tinygltf: every triangle primitive of the default
// scene, node world transforms applied (normals by the inverse transpose,
// winding flipped under a negative determinant), each mesh node a part.
// Accessors are bounds-checked against their buffers before a byte is read.

#include <algorithm>
#include <cstring>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat4x4.hpp>
#include <tiny_gltf.h>

#include "readers.hpp"

namespace tween::readers {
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

tinygltf::Model load_model(const std::string& path) {
  tinygltf::TinyGLTF loader;
  loader.SetImageLoader(load_image_nothing, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  const bool binary = format_of(path) == mesh_format::glb;
  const bool ok = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                         : loader.LoadASCIIFromFile(&model, &err, &warn, path);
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
  scene_builder(const std::string& path, const tinygltf::Model& model) : path_(path), model_(model) {}

  void visit(int index, int parent_index, const glm::dmat4& parent) {
    if (index < 0 || std::size_t(index) >= model_.nodes.size()) fail(path_, "a scene refers to a missing node");
    if (std::find(visiting_.begin(), visiting_.end(), index) != visiting_.end())
      fail(path_, "its node hierarchy has a cycle");
    visiting_.push_back(index);
    const auto& node = model_.nodes[std::size_t(index)];
    const glm::dmat4 local = local_matrix(node);
    const glm::dmat4 world = parent * local;
    if (out_.nodes.size() < model_.nodes.size()) out_.nodes.resize(model_.nodes.size());
    scene_node& info = out_.nodes[std::size_t(index)];
    info.name = node.name;
    info.parent = parent_index;
    info.mesh = node.mesh;
    info.local = local;
    info.world = world;
    if (node.mesh >= 0) add_mesh_node(index, node, world);
    for (const int child : node.children) visit(child, index, world);
    visiting_.pop_back();
  }

  scene finish() {
    if (!all_normals_) out_.geometry.normals.clear();
    if (!all_texcoords_) out_.geometry.texcoords.clear();
    if (skipped_) out_.warnings.push_back(std::to_string(skipped_) + " primitives that are not triangles were skipped");
    if (out_.geometry.positions.empty()) fail(path_, "no triangle primitive in its default scene");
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
    for (const auto& prim : m.primitives) add_primitive(prim, world);
    for (std::size_t v = v0; v < out_.geometry.positions.size(); ++v) p.vertices.push_back(std::uint32_t(v));
    for (std::size_t f = f0; f < out_.geometry.face_sizes.size(); ++f) p.faces.push_back(std::uint32_t(f));
    if (!p.vertices.empty()) out_.parts.push_back(std::move(p));
  }

  void add_primitive(const tinygltf::Primitive& prim, const glm::dmat4& world) {
    if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1) { ++skipped_; return; }
    const auto pos_it = prim.attributes.find("POSITION");
    if (pos_it == prim.attributes.end()) { ++skipped_; return; }
    mesh& out = out_.geometry;
    const std::vector<double> p = read_accessor(model_, pos_it->second, 3, path_, "POSITION");
    const std::size_t base = out.positions.size(), count = p.size() / 3;
    for (std::size_t i = 0; i < count; ++i) {
      const glm::dvec4 w = world * glm::dvec4(p[3 * i], p[3 * i + 1], p[3 * i + 2], 1.0);
      out.positions.emplace_back(w.x, w.y, w.z);
    }
    add_normals(prim, glm::inverseTranspose(glm::dmat3(world)), base, count);
    add_texcoords(prim, base, count);
    add_triangles(prim, base, count, glm::determinant(glm::dmat3(world)) < 0);
  }

  void add_normals(const tinygltf::Primitive& prim, const glm::dmat3& nmat, std::size_t base, std::size_t count) {
    const auto it = prim.attributes.find("NORMAL");
    if (it == prim.attributes.end() || !all_normals_) {
      all_normals_ = false;
      return;
    }
    const std::vector<double> n = read_accessor(model_, it->second, 3, path_, "NORMAL");
    if (n.size() != count * 3) fail(path_, "NORMAL and POSITION counts differ");
    auto& normals = out_.geometry.normals;
    normals.resize(base);
    for (std::size_t i = 0; i < count; ++i) normals.push_back(nmat * vec3d(n[3 * i], n[3 * i + 1], n[3 * i + 2]));
  }

  void add_texcoords(const tinygltf::Primitive& prim, std::size_t base, std::size_t count) {
    const auto it = prim.attributes.find("TEXCOORD_0");
    if (it == prim.attributes.end() || !all_texcoords_) {
      all_texcoords_ = false;
      return;
    }
    const std::vector<double> t = read_accessor(model_, it->second, 2, path_, "TEXCOORD_0");
    if (t.size() / 2 != count) fail(path_, "TEXCOORD_0 and POSITION counts differ");
    auto& uv = out_.geometry.texcoords;
    uv.resize(base);
    for (std::size_t i = 0; i < count; ++i) uv.emplace_back(t[2 * i], t[2 * i + 1]);
  }

  void add_triangles(const tinygltf::Primitive& prim, std::size_t base, std::size_t count, bool flip) {
    std::vector<std::uint32_t> idx;
    if (prim.indices >= 0) {
      for (const double v : read_accessor(model_, prim.indices, 1, path_, "indices")) {
        if (v >= double(count)) fail(path_, "an index points past the end of its primitive's vertices");
        idx.push_back(std::uint32_t(v));
      }
    } else {
      for (std::size_t i = 0; i < count; ++i) idx.push_back(std::uint32_t(i));
    }
    if (idx.size() % 3) fail(path_, "a triangle primitive's index count is not a multiple of 3");
    mesh& out = out_.geometry;
    for (std::size_t i = 0; i < idx.size(); i += 3) {
      out.face_sizes.push_back(3);
      out.face_indices.push_back(std::uint32_t(base) + idx[i]);
      out.face_indices.push_back(std::uint32_t(base) + idx[flip ? i + 2 : i + 1]);
      out.face_indices.push_back(std::uint32_t(base) + idx[flip ? i + 1 : i + 2]);
    }
  }

  const std::string& path_;
  const tinygltf::Model& model_;
  scene out_;
  std::vector<int> visiting_;
  bool all_normals_ = true, all_texcoords_ = true;
  std::size_t skipped_ = 0;
};

}  // namespace

scene read_gltf(const std::string& path) {
  const tinygltf::Model model = load_model(path);
  const int scene_index =
      model.defaultScene >= 0 && std::size_t(model.defaultScene) < model.scenes.size() ? model.defaultScene : 0;
  scene_builder b(path, model);
  for (const int root : model.scenes[std::size_t(scene_index)].nodes) b.visit(root, -1, glm::dmat4(1.0));
  return b.finish();
}

}  // namespace tween::readers
