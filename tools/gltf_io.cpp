#include "gltf_io.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <map>
#include <tuple>
#include <sstream>

#include <glm/mat4x4.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <tiny_gltf.h>

#include <posetween/version.hpp>

namespace tween {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& why) { throw io_error(path + ": " + why); }

/// Reads accessor `index` as `width` doubles per element, with the bounds of
/// its buffer view checked (a file must not make us read past its buffer).
std::vector<double> read_accessor(const tinygltf::Model& m, int index, int width, const std::string& path,
                                  const char* what) {
  if (index < 0 || std::size_t(index) >= m.accessors.size()) fail(path, std::string(what) + ": no such accessor");
  const auto& a = m.accessors[std::size_t(index)];
  if (a.sparse.isSparse) fail(path, std::string(what) + ": sparse accessors are not supported");
  if (tinygltf::GetNumComponentsInType(std::uint32_t(a.type)) != width)
    fail(path, std::string(what) + ": unexpected accessor type");
  if (a.bufferView < 0 || std::size_t(a.bufferView) >= m.bufferViews.size())
    fail(path, std::string(what) + ": accessor without buffer data");
  const auto& view = m.bufferViews[std::size_t(a.bufferView)];
  if (view.buffer < 0 || std::size_t(view.buffer) >= m.buffers.size()) fail(path, std::string(what) + ": bad buffer");
  const auto& buffer = m.buffers[std::size_t(view.buffer)].data;
  const int csize = tinygltf::GetComponentSizeInBytes(std::uint32_t(a.componentType));
  if (csize <= 0) fail(path, std::string(what) + ": bad component type");
  const std::size_t elem = std::size_t(csize) * std::size_t(width);
  const std::size_t stride = view.byteStride ? view.byteStride : elem;
  if (a.count > 0) {
    const std::size_t last = view.byteOffset + a.byteOffset + stride * (a.count - 1) + elem;
    if (view.byteOffset + view.byteLength > buffer.size() || a.byteOffset + stride * (a.count - 1) + elem > view.byteLength ||
        last > buffer.size())
      fail(path, std::string(what) + ": accessor reaches past the end of its buffer");
  }
  std::vector<double> out(a.count * std::size_t(width));
  const unsigned char* base = buffer.data() + view.byteOffset + a.byteOffset;
  for (std::size_t i = 0; i < a.count; ++i) {
    const unsigned char* e = base + i * stride;
    for (int c = 0; c < width; ++c) {
      const unsigned char* p = e + std::size_t(c * csize);
      double v = 0;
      switch (a.componentType) {
        case TINYGLTF_COMPONENT_TYPE_FLOAT: { float f; std::memcpy(&f, p, 4); v = f; break; }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: v = *p; if (a.normalized) v /= 255.0; break;
        case TINYGLTF_COMPONENT_TYPE_BYTE: { std::int8_t s; std::memcpy(&s, p, 1); v = a.normalized ? std::max(s / 127.0, -1.0) : s; break; }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: { std::uint16_t u; std::memcpy(&u, p, 2); v = a.normalized ? u / 65535.0 : u; break; }
        case TINYGLTF_COMPONENT_TYPE_SHORT: { std::int16_t s; std::memcpy(&s, p, 2); v = a.normalized ? std::max(s / 32767.0, -1.0) : s; break; }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: { std::uint32_t u; std::memcpy(&u, p, 4); v = u; break; }
        default: fail(path, std::string(what) + ": unsupported component type");
      }
      out[i * std::size_t(width) + std::size_t(c)] = v;
    }
  }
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

// --- writing -------------------------------------------------------------------

/// x y z of each vector as float, as glTF stores them.
std::vector<float> floats(const std::vector<vec3d>& v) {
  std::vector<float> out;
  out.reserve(v.size() * 3);
  for (const auto& p : v) out.insert(out.end(), {float(p.x), float(p.y), float(p.z)});
  return out;
}

struct builder {
  tinygltf::Model model;
  std::vector<unsigned char>& bytes() { return model.buffers[0].data; }

  builder() {
    model.asset.version = "2.0";
    model.asset.generator = std::string("posetween tween_cli ") + posetween::version_string();
    model.buffers.emplace_back();
  }

  /// Appends data as a new buffer view (4-byte aligned) and an accessor.
  template <class C>
  int add(const std::vector<C>& data, int component, int type, std::size_t count, int target,
          bool with_bounds, int width) {
    auto& b = bytes();
    while (b.size() % 4) b.push_back(0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = b.size();
    view.byteLength = data.size() * sizeof(C);
    view.target = target;
    const auto* raw = reinterpret_cast<const unsigned char*>(data.data());
    b.insert(b.end(), raw, raw + view.byteLength);
    model.bufferViews.push_back(view);
    tinygltf::Accessor a;
    a.bufferView = int(model.bufferViews.size() - 1);
    a.byteOffset = 0;
    a.componentType = component;
    a.type = type;
    a.count = count;
    if (with_bounds) {
      a.minValues.assign(std::size_t(width), std::numeric_limits<double>::infinity());
      a.maxValues.assign(std::size_t(width), -std::numeric_limits<double>::infinity());
      for (std::size_t i = 0; i < count; ++i)
        for (int c = 0; c < width; ++c) {
          const double v = double(data[i * std::size_t(width) + std::size_t(c)]);
          a.minValues[std::size_t(c)] = std::min(a.minValues[std::size_t(c)], v);
          a.maxValues[std::size_t(c)] = std::max(a.maxValues[std::size_t(c)], v);
        }
    }
    model.accessors.push_back(a);
    return int(model.accessors.size() - 1);
  }

  /// The mesh as one triangle primitive, laid out by `layout`.
  void add_mesh(const gltf_layout& layout, const std::vector<vec3d>& positions, const std::vector<vec3d>& normals) {
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    prim.attributes["POSITION"] = add(floats(positions), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3,
                                      positions.size(), TINYGLTF_TARGET_ARRAY_BUFFER, true, 3);
    // glTF requires unit normals: write them only if all can be normalised.
    bool unit = !normals.empty();
    std::vector<float> n;
    for (const auto& v : normals) {
      const double len = posetween::detail::norm(v);
      if (!(len > 0) || !std::isfinite(len)) { unit = false; break; }
      n.push_back(float(v.x / len)); n.push_back(float(v.y / len)); n.push_back(float(v.z / len));
    }
    if (unit)
      prim.attributes["NORMAL"] = add(n, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, normals.size(),
                                      TINYGLTF_TARGET_ARRAY_BUFFER, false, 3);
    if (!layout.texcoords.empty()) {
      std::vector<float> t;
      for (const auto& v : layout.texcoords) { t.push_back(float(v.x)); t.push_back(float(v.y)); }
      prim.attributes["TEXCOORD_0"] = add(t, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2,
                                          layout.texcoords.size(), TINYGLTF_TARGET_ARRAY_BUFFER, false, 2);
    }
    if (!layout.triangles.empty())
      prim.indices = add(layout.triangles, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR,
                         layout.triangles.size(), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER, false, 1);
    else
      prim.mode = TINYGLTF_MODE_POINTS;  // a point cloud stays a point cloud
    tinygltf::Mesh m;
    m.name = "posetween";
    m.primitives.push_back(prim);
    model.meshes.push_back(m);
  }

  void add_scene(const tinygltf::Node& node) {
    model.nodes.push_back(node);
    tinygltf::Scene scene;
    scene.nodes.push_back(0);
    model.scenes.push_back(scene);
    model.defaultScene = 0;
  }

  void encode(std::string& out, bool binary) {
    tinygltf::TinyGLTF writer;
    std::ostringstream s;
    if (!writer.WriteGltfSceneToStream(&model, s, !binary, binary))
      throw io_error("tinygltf could not encode the glTF");
    out = s.str();
  }
};

}  // namespace

mesh read_gltf(const std::string& path) {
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
  const int scene = model.defaultScene >= 0 && std::size_t(model.defaultScene) < model.scenes.size() ? model.defaultScene : 0;

  mesh out;
  bool all_normals = true, all_texcoords = true;
  std::size_t skipped = 0;
  std::vector<int> visiting;
  std::function<void(int, const glm::dmat4&)> visit = [&](int index, const glm::dmat4& parent) {
    if (index < 0 || std::size_t(index) >= model.nodes.size()) fail(path, "a scene refers to a missing node");
    if (std::find(visiting.begin(), visiting.end(), index) != visiting.end()) fail(path, "its node hierarchy has a cycle");
    visiting.push_back(index);
    const auto& node = model.nodes[std::size_t(index)];
    const glm::dmat4 world = parent * local_matrix(node);
    if (node.mesh >= 0) {
      if (std::size_t(node.mesh) >= model.meshes.size()) fail(path, "a node refers to a missing mesh");
      const glm::dmat3 nmat = glm::inverseTranspose(glm::dmat3(world));
      const bool flip = glm::determinant(glm::dmat3(world)) < 0;
      for (const auto& prim : model.meshes[std::size_t(node.mesh)].primitives) {
        if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1) { ++skipped; continue; }
        const auto pos_it = prim.attributes.find("POSITION");
        if (pos_it == prim.attributes.end()) { ++skipped; continue; }
        const std::vector<double> p = read_accessor(model, pos_it->second, 3, path, "POSITION");
        const std::size_t base = out.positions.size(), count = p.size() / 3;
        for (std::size_t i = 0; i < count; ++i) {
          const glm::dvec4 w = world * glm::dvec4(p[3 * i], p[3 * i + 1], p[3 * i + 2], 1.0);
          out.positions.emplace_back(w.x, w.y, w.z);
        }
        const auto n_it = prim.attributes.find("NORMAL");
        if (n_it != prim.attributes.end() && all_normals) {
          const std::vector<double> n = read_accessor(model, n_it->second, 3, path, "NORMAL");
          if (n.size() != p.size()) fail(path, "NORMAL and POSITION counts differ");
          out.normals.resize(base);
          for (std::size_t i = 0; i < count; ++i) out.normals.push_back(nmat * vec3d(n[3 * i], n[3 * i + 1], n[3 * i + 2]));
        } else {
          all_normals = false;
        }
        const auto t_it = prim.attributes.find("TEXCOORD_0");
        if (t_it != prim.attributes.end() && all_texcoords) {
          const std::vector<double> t = read_accessor(model, t_it->second, 2, path, "TEXCOORD_0");
          if (t.size() / 2 != count) fail(path, "TEXCOORD_0 and POSITION counts differ");
          out.texcoords.resize(base);
          for (std::size_t i = 0; i < count; ++i) out.texcoords.emplace_back(t[2 * i], t[2 * i + 1]);
        } else {
          all_texcoords = false;
        }
        std::vector<std::uint32_t> idx;
        if (prim.indices >= 0) {
          for (const double v : read_accessor(model, prim.indices, 1, path, "indices")) {
            if (v >= double(count)) fail(path, "an index points past the end of its primitive's vertices");
            idx.push_back(std::uint32_t(v));
          }
        } else {
          for (std::size_t i = 0; i < count; ++i) idx.push_back(std::uint32_t(i));
        }
        if (idx.size() % 3) fail(path, "a triangle primitive's index count is not a multiple of 3");
        for (std::size_t i = 0; i < idx.size(); i += 3) {
          out.face_sizes.push_back(3);
          out.face_indices.push_back(std::uint32_t(base) + idx[i]);
          out.face_indices.push_back(std::uint32_t(base) + idx[flip ? i + 2 : i + 1]);
          out.face_indices.push_back(std::uint32_t(base) + idx[flip ? i + 1 : i + 2]);
        }
      }
    }
    for (const int child : node.children) visit(child, world);
    visiting.pop_back();
  };
  for (const int root : model.scenes[std::size_t(scene)].nodes) visit(root, glm::dmat4(1.0));
  if (!all_normals) out.normals.clear();
  if (!all_texcoords) out.texcoords.clear();
  if (skipped) out.warnings.push_back(std::to_string(skipped) + " primitives that are not triangles were skipped");
  if (out.positions.empty()) fail(path, "no triangle primitive in its default scene");
  return out;
}

gltf_layout make_gltf_layout(const mesh& m) {
  gltf_layout layout;
  std::vector<std::uint32_t> vertex_of_corner;  // with seams: the glTF vertex of each face corner
  if (!m.corner_texcoords.empty()) {
    std::map<std::tuple<std::uint32_t, double, double>, std::uint32_t> index;
    for (std::size_t k = 0; k < m.face_indices.size(); ++k) {
      const std::uint32_t v = m.face_indices[k];
      const glm::dvec2 uv = m.corner_texcoords[k];
      const auto [it, added] = index.emplace(std::make_tuple(v, uv.x, uv.y), std::uint32_t(layout.source.size()));
      if (added) {
        layout.source.push_back(v);
        layout.texcoords.push_back(uv);
      }
      vertex_of_corner.push_back(it->second);
    }
  } else {
    layout.texcoords = m.texcoords;
  }
  mesh corners;  // the faces over glTF vertices
  corners.face_sizes = m.face_sizes;
  corners.face_indices = vertex_of_corner.empty() ? m.face_indices : vertex_of_corner;
  for_each_triangle(corners, [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    layout.triangles.insert(layout.triangles.end(), {a, b, c});
  });
  return layout;
}

void encode_gltf_frame(std::string& out, bool binary, const gltf_layout& layout,
                       const std::vector<vec3d>& positions, const std::vector<vec3d>& normals) {
  builder b;
  std::vector<vec3d> pos_buffer, nrm_buffer;
  b.add_mesh(layout, layout.take(positions, pos_buffer), layout.take(normals, nrm_buffer));
  tinygltf::Node node;
  node.name = "posetween";
  node.mesh = 0;
  b.add_scene(node);
  b.encode(out, binary);
}

void encode_gltf_animation(std::string& out, bool binary, const gltf_layout& layout,
                           const std::vector<vec3d>& local_positions, const std::vector<vec3d>& local_normals,
                           const std::vector<vec3d>& displacement_in, const node_keys& keys) {
  builder b;
  std::vector<vec3d> pos_buffer, nrm_buffer, disp_buffer;
  b.add_mesh(layout, layout.take(local_positions, pos_buffer), layout.take(local_normals, nrm_buffer));
  const std::vector<vec3d>& displacement = layout.take(displacement_in, disp_buffer);
  const bool morph = !displacement.empty();
  if (morph) {
    const int target = b.add(floats(displacement), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3,
                             displacement.size(), TINYGLTF_TARGET_ARRAY_BUFFER, true, 3);  // min/max required here too
    b.model.meshes[0].primitives[0].targets.push_back({{"POSITION", target}});
    b.model.meshes[0].weights = {0.0};
  }
  tinygltf::Node node;
  node.name = "posetween";
  node.mesh = 0;
  node.translation = {keys.translations[0].x, keys.translations[0].y, keys.translations[0].z};
  const auto& q0 = keys.rotations[0];
  node.rotation = {q0.x, q0.y, q0.z, q0.w};
  b.add_scene(node);

  std::vector<float> times, rotations, weights;
  posetween::quat<double> previous = keys.rotations[0];
  for (std::size_t k = 0; k < keys.times.size(); ++k) {
    times.push_back(float(keys.times[k]));
    // Neighbouring keys in one hemisphere: engines that interpolate
    // components (Blender does) would otherwise swing through a long way.
    posetween::quat<double> q = keys.rotations[k];
    if (dot(q, previous) < 0) q = -q;
    previous = q;
    rotations.insert(rotations.end(), {float(q.x), float(q.y), float(q.z), float(q.w)});
    if (morph) weights.push_back(float(keys.weights[k]));
  }
  const std::size_t n = keys.times.size();
  const int input = b.add(times, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, n, 0, true, 1);
  const int tr = b.add(floats(keys.translations), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, n, 0, false, 3);
  const int ro = b.add(rotations, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, n, 0, false, 4);
  std::vector<std::pair<int, const char*>> channels{{tr, "translation"}, {ro, "rotation"}};
  if (morph)
    channels.emplace_back(b.add(weights, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, n, 0, false, 1), "weights");
  tinygltf::Animation anim;
  anim.name = "posetween";
  for (const auto& [output, target] : channels) {
    tinygltf::AnimationSampler s;
    s.input = input;
    s.output = output;
    s.interpolation = "LINEAR";
    anim.samplers.push_back(s);
    tinygltf::AnimationChannel c;
    c.sampler = int(anim.samplers.size() - 1);
    c.target_node = 0;
    c.target_path = target;
    anim.channels.push_back(c);
  }
  b.model.animations.push_back(anim);
  b.encode(out, binary);
}

}  // namespace tween
