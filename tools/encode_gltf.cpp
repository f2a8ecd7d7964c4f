// glTF 2.0 output through tinygltf: static frames and one animated node.
// tinygltf leaves to the caller what the spec requires: Primitive::mode,
// accessor min/max on POSITION and animation inputs, 4-byte alignment.

#include "encode_gltf.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <ostream>
#include <sstream>
#include <streambuf>
#include <tuple>

#include <tiny_gltf.h>

#include <posetween/version.hpp>

namespace tween {
namespace {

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

  /// A stream that appends to a string: tinygltf writes the file straight
  /// into `out`, not into an ostringstream copied out afterwards (for a GLB
  /// of ten million vertices, 480 MB less at the peak).
  struct append_to : std::streambuf {
    explicit append_to(std::string& s) : s_(s) {}
    std::streamsize xsputn(const char* p, std::streamsize n) override {
      s_.append(p, std::size_t(n));
      return n;
    }
    int_type overflow(int_type c) override {
      if (c != traits_type::eof()) s_.push_back(traits_type::to_char_type(c));
      return traits_type::not_eof(c);
    }
    std::string& s_;
  };

  void encode(std::string& out, bool binary) {
    tinygltf::TinyGLTF writer;
    out.clear();
    out.reserve(bytes().size() + (binary ? 1 << 16 : bytes().size() / 3 + (1 << 16)));
    append_to buffer(out);
    std::ostream s(&buffer);
    if (!writer.WriteGltfSceneToStream(&model, s, !binary, binary))
      throw io_error("tinygltf could not encode the glTF");
  }
};

}  // namespace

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

namespace {

/// Node i's mesh (meshes[i]) and its morph targets.
void add_animated_mesh(builder& b, const animated_node& a) {
  std::vector<vec3d> pos_buffer, nrm_buffer, disp_buffer;
  b.add_mesh(a.layout, a.layout.take(a.local_positions, pos_buffer), a.layout.take(a.local_normals, nrm_buffer));
  tinygltf::Mesh& mesh = b.model.meshes.back();
  if (!a.name.empty()) mesh.name = a.name;
  for (const auto& d : a.displacements) {
    const std::vector<vec3d>& displacement = a.layout.take(d, disp_buffer);
    const int target = b.add(floats(displacement), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3,
                             displacement.size(), TINYGLTF_TARGET_ARRAY_BUFFER, true, 3);  // min/max required here too
    mesh.primitives[0].targets.push_back({{"POSITION", target}});
    mesh.weights.push_back(0.0);
  }
}

tinygltf::Node first_pose(const animated_node& a, int mesh) {
  tinygltf::Node node;
  node.name = a.name.empty() ? "posetween" : a.name;
  node.mesh = mesh;
  node.translation = {a.keys.translations[0].x, a.keys.translations[0].y, a.keys.translations[0].z};
  const auto& q0 = a.keys.rotations[0];
  node.rotation = {q0.x, q0.y, q0.z, q0.w};
  return node;
}

/// The node's channels, keyed at the shared `input` times.
void add_channels(builder& b, const animated_node& a, int node, int input, tinygltf::Animation& anim) {
  std::vector<float> rotations, weights;
  posetween::quat<double> previous = a.keys.rotations[0];
  for (const auto& key : a.keys.rotations) {
    // Neighbouring keys in one hemisphere: engines that interpolate
    // components (Blender does) would otherwise swing through a long way.
    posetween::quat<double> q = key;
    if (dot(q, previous) < 0) q = -q;
    previous = q;
    rotations.insert(rotations.end(), {float(q.x), float(q.y), float(q.z), float(q.w)});
  }
  for (const double w : a.keys.weights) weights.push_back(float(w));
  const std::size_t n = a.keys.rotations.size();
  const int tr = b.add(floats(a.keys.translations), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, n, 0, false, 3);
  const int ro = b.add(rotations, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, n, 0, false, 4);
  std::vector<std::pair<int, const char*>> channels{{tr, "translation"}, {ro, "rotation"}};
  if (!a.keys.weights.empty())  // the node has morph targets (its displacements, already in the buffer)
    channels.emplace_back(b.add(weights, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, weights.size(), 0, false, 1),
                          "weights");
  for (const auto& [output, target] : channels) {
    tinygltf::AnimationSampler s;
    s.input = input;
    s.output = output;
    s.interpolation = "LINEAR";
    anim.samplers.push_back(s);
    tinygltf::AnimationChannel c;
    c.sampler = int(anim.samplers.size() - 1);
    c.target_node = node;
    c.target_path = target;
    anim.channels.push_back(c);
  }
}

}  // namespace

void encode_gltf_animation(std::string& out, bool binary, std::vector<animated_node>&& nodes) {
  builder b;
  // The buffer's size, about (a few alignment bytes short): grown by
  // appending, it would pass through twice that at its last reallocation.
  std::size_t size = 0;
  for (const auto& a : nodes) {
    const std::size_t v = a.layout.source.empty() ? a.local_positions.size() : a.layout.source.size();
    size += v * (12 * (1 + a.displacements.size()) + (a.local_normals.empty() ? 0 : 12)) + a.layout.texcoords.size() * 8 +
            a.layout.triangles.size() * 4 + a.keys.times.size() * (4 + 12 + 16 + 4 * a.displacements.size()) + 64;
  }
  b.bytes().reserve(size + 4 * nodes.front().keys.times.size() + 64);
  for (auto& a : nodes) {
    add_animated_mesh(b, a);
    // In the buffer now: the node's own arrays go (a large mesh would
    // otherwise be held three times over while the file is encoded).
    a.local_positions = {};
    a.local_normals = {};
    a.displacements = {};
    a.layout = {};
  }
  tinygltf::Scene scene;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    b.model.nodes.push_back(first_pose(nodes[i], int(i)));
    scene.nodes.push_back(int(i));
  }
  b.model.scenes.push_back(scene);
  b.model.defaultScene = 0;
  std::vector<float> times;
  for (const double t : nodes.front().keys.times) times.push_back(float(t));
  const int input = b.add(times, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR, times.size(), 0, true, 1);
  tinygltf::Animation anim;
  anim.name = "posetween";
  for (std::size_t i = 0; i < nodes.size(); ++i) add_channels(b, nodes[i], int(i), input, anim);
  b.model.animations.push_back(anim);
  b.encode(out, binary);
}

}  // namespace tween
