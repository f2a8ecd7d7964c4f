// glTF 2.0 output through tinygltf: static frames and one animated node.
// tinygltf leaves to the caller what the spec requires: Primitive::mode,
// accessor min/max on POSITION and animation inputs, 4-byte alignment.

#include "encode_gltf.hpp"

#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <ostream>
#include <sstream>
#include <streambuf>
#include <tuple>

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include <posetween/version.hpp>

namespace tween {
namespace {

struct builder {
  tinygltf::Model model;
  std::vector<unsigned char>& bytes() { return model.buffers[0].data; }

  builder() {
    model.asset.version = "2.0";
    model.asset.generator = std::string("posetween tween_cli ") + posetween::version_string();
    model.buffers.emplace_back();
  }

  /// Appends `count` elements of `width` components of type C as a new
  /// buffer view (4-byte aligned) and accessor; fill(i, out) writes element
  /// i's components straight into the buffer. With bounds: the accessor's
  /// min and max, of the values as stored.
  template <class C, class Fill>
  int add_with(std::size_t count, int width, int component, int type, int target, bool with_bounds, Fill&& fill) {
    auto& b = bytes();
    while (b.size() % 4) b.push_back(0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = b.size();
    view.byteLength = count * std::size_t(width) * sizeof(C);
    view.target = target;
    b.resize(b.size() + view.byteLength);
    C element[4];
    tinygltf::Accessor a;
    if (with_bounds) {
      a.minValues.assign(std::size_t(width), std::numeric_limits<double>::infinity());
      a.maxValues.assign(std::size_t(width), -std::numeric_limits<double>::infinity());
    }
    unsigned char* out = b.data() + view.byteOffset;
    for (std::size_t i = 0; i < count; ++i, out += std::size_t(width) * sizeof(C)) {
      fill(i, element);
      std::memcpy(out, element, std::size_t(width) * sizeof(C));
      if (with_bounds)
        for (std::size_t c = 0; c < std::size_t(width); ++c) {
          a.minValues[c] = std::min(a.minValues[c], double(element[c]));
          a.maxValues[c] = std::max(a.maxValues[c], double(element[c]));
        }
    }
    model.bufferViews.push_back(view);
    a.bufferView = int(model.bufferViews.size() - 1);
    a.byteOffset = 0;
    a.componentType = component;
    a.type = type;
    a.count = count;
    model.accessors.push_back(a);
    return int(model.accessors.size() - 1);
  }

  /// Vectors as float VEC3s: v(i) gives element i.
  template <class V> int add_vec3(std::size_t count, int target, bool with_bounds, V&& v) {
    return add_with<float>(count, 3, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, target, with_bounds,
                           [&](std::size_t i, float* out) {
                             const vec3d p = v(i);
                             out[0] = float(p.x), out[1] = float(p.y), out[2] = float(p.z);
                           });
  }
  /// Floats, `width` to an element, from `values` (an animation's keys).
  int add_floats(const std::vector<float>& values, int type, int width, bool with_bounds) {
    return add_with<float>(values.size() / std::size_t(width), width, TINYGLTF_COMPONENT_TYPE_FLOAT, type, 0, with_bounds,
                           [&](std::size_t i, float* out) {
                             for (int c = 0; c < width; ++c) out[c] = values[i * std::size_t(width) + std::size_t(c)];
                           });
  }

  /// `topology` as one triangle primitive, laid out by `layout`, with the
  /// position of mesh vertex v given by position(v), and `normals` (one per
  /// mesh vertex, or none).
  template <class P>
  void add_mesh(const mesh& topology, const gltf_layout& layout, P&& position, const std::vector<vec3d>& normals) {
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    const std::size_t n = layout.vertex_count(topology);
    prim.attributes["POSITION"] = add_vec3(n, TINYGLTF_TARGET_ARRAY_BUFFER, true,
                                           [&](std::size_t i) { return position(layout.mesh_vertex(i)); });
    // glTF requires unit normals: write them only if all can be normalised.
    bool unit = !normals.empty();
    for (std::size_t i = 0; unit && i < normals.size(); ++i) {
      const double len = posetween::detail::norm(normals[i]);
      unit = len > 0 && std::isfinite(len);
    }
    if (unit)
      prim.attributes["NORMAL"] = add_vec3(n, TINYGLTF_TARGET_ARRAY_BUFFER, false, [&](std::size_t i) {
        const vec3d& v = normals[layout.mesh_vertex(i)];
        return v / posetween::detail::norm(v);
      });
    if (!layout.texcoords.empty())
      prim.attributes["TEXCOORD_0"] =
          add_with<float>(layout.texcoords.size(), 2, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2,
                          TINYGLTF_TARGET_ARRAY_BUFFER, false, [&](std::size_t i, float* out) {
                            out[0] = float(layout.texcoords[i].x), out[1] = float(layout.texcoords[i].y);
                          });
    const std::size_t triangles = layout.triangle_count(topology);
    if (triangles > 0) {
      // The triangles in face order, as the layout makes them: fill(i)
      // is called for i = 0, 1, ... in turn.
      std::size_t f = 0, k = 0;  // the face and the face's first corner whose triangles come next
      std::uint32_t j = 1;       // the next triangle's second corner within face f
      const auto& indices = layout.corners.empty() ? topology.face_indices : layout.corners;
      prim.indices = add_with<std::uint32_t>(triangles, 3, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR,
                                             TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER, false,
                                             [&](std::size_t, std::uint32_t* out) {
                                               while (j + 1 >= topology.face_sizes[f]) k += topology.face_sizes[f++], j = 1;
                                               out[0] = indices[k], out[1] = indices[k + j], out[2] = indices[k + j + 1];
                                               ++j;
                                             });
      // One accessor element is a triangle here; glTF counts indices.
      model.accessors.back().count = 3 * triangles;
    } else {
      prim.mode = TINYGLTF_MODE_POINTS;  // a point cloud stays a point cloud
    }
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

  /// A stream that appends to a string: tinygltf writes the document
  /// straight into it, not into an ostringstream copied out afterwards.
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

  /// The file (gltf_file.hpp): the buffer is moved into out.bin, tinygltf
  /// writes the document with an empty buffer (its GLB and data URI
  /// writers would copy the buffer, then the file), and the JSON it wrote
  /// gets the buffer's length, then frames out.bin.
  void encode(gltf_bytes& out, bool binary, const std::string& path) {
    std::swap(out.bin, bytes());  // out.bin's old capacity comes back to the builder, which is done with it
    bytes().clear();
    std::string text;
    {
      append_to buffer(text);
      std::ostream s(&buffer);
      tinygltf::TinyGLTF writer;
      if (!writer.WriteGltfSceneToStream(&model, s, !binary, binary))
        throw io_error(path + ": tinygltf could not encode the glTF");
    }
    nlohmann::json doc;
    if (binary) {  // the JSON chunk: its length at byte 12 (little-endian), its text from byte 20
      std::uint32_t length = 0;
      for (int b = 0; b < 4; ++b) length |= std::uint32_t(static_cast<unsigned char>(text[std::size_t(12 + b)])) << (8 * b);
      doc = nlohmann::json::parse(text.begin() + 20, text.begin() + 20 + length);
    } else {
      doc = nlohmann::json::parse(text);
    }
    doc["buffers"][0]["byteLength"] = out.bin.size();
    // The spacing tinygltf's writer uses: none in a GLB, 2 in a .gltf.
    if (binary)
      frame_glb(path, doc.dump(), out.bin.size(), out);
    else
      frame_gltf_data_uri(path, doc.dump(2) + "\n", out);  // buffer 0's URI comes first: no user string precedes "buffers"
  }
};

}  // namespace

std::size_t gltf_layout::triangle_count(const mesh& m) const {
  std::size_t n = 0;
  for (const std::uint32_t size : m.face_sizes) n += size >= 3 ? size - 2 : 0;
  return n;
}

gltf_layout make_gltf_layout(const mesh& m) {
  gltf_layout layout;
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
      layout.corners.push_back(it->second);
    }
  } else {
    layout.texcoords = m.texcoords;
  }
  return layout;
}

void encode_gltf_frame(gltf_bytes& out, bool binary, const std::string& path, const mesh& topology,
                       const gltf_layout& layout, const std::vector<vec3d>& positions, const std::vector<vec3d>& normals) {
  builder b;
  b.bytes().reserve(layout.vertex_count(topology) * (normals.empty() ? 12 : 24) + layout.texcoords.size() * 8 +
                    layout.triangle_count(topology) * 12 + 64);
  b.add_mesh(topology, layout, [&](std::uint32_t v) { return positions[v]; }, normals);
  tinygltf::Node node;
  node.name = "posetween";
  node.mesh = 0;
  b.add_scene(node);
  b.encode(out, binary, path);
}

namespace {

/// Node i's mesh (meshes[i]) and its morph targets.
void add_animated_mesh(builder& b, const animated_node& a) {
  b.add_mesh(*a.topology, a.layout, a.local_position, a.topology->normals);
  tinygltf::Mesh& mesh = b.model.meshes.back();
  if (!a.name.empty()) mesh.name = a.name;
  const std::size_t n = a.layout.vertex_count(*a.topology);
  for (std::size_t t = 0; t < a.morph_targets; ++t) {
    const int target = b.add_vec3(n, TINYGLTF_TARGET_ARRAY_BUFFER, true,  // min/max required here too
                                  [&](std::size_t i) { return a.displacement(t, a.layout.mesh_vertex(i)); });
    b.model.meshes.back().primitives[0].targets.push_back({{"POSITION", target}});
    b.model.meshes.back().weights.push_back(0.0);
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
  const int tr = b.add_vec3(n, 0, false, [&](std::size_t i) { return a.keys.translations[i]; });
  const int ro = b.add_floats(rotations, TINYGLTF_TYPE_VEC4, 4, false);
  std::vector<std::pair<int, const char*>> channels{{tr, "translation"}, {ro, "rotation"}};
  if (!a.keys.weights.empty())  // the node has morph targets (its displacements, already in the buffer)
    channels.emplace_back(b.add_floats(weights, TINYGLTF_TYPE_SCALAR, 1, false), "weights");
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

void encode_gltf_animation(gltf_bytes& out, bool binary, const std::string& path, const std::vector<animated_node>& nodes) {
  builder b;
  // The buffer's size (a few alignment bytes short): grown by appending,
  // it would pass through twice that at its last reallocation.
  std::size_t size = 4 * nodes.front().keys.times.size() + 64;
  for (const auto& a : nodes) {
    const std::size_t v = a.layout.vertex_count(*a.topology);
    size += v * (12 * (1 + a.morph_targets) + (a.topology->normals.empty() ? 0 : 12)) + a.layout.texcoords.size() * 8 +
            a.layout.triangle_count(*a.topology) * 12 + a.keys.times.size() * (12 + 16 + 4 * a.morph_targets) + 64;
  }
  b.bytes().reserve(size);
  for (const auto& a : nodes) add_animated_mesh(b, a);
  tinygltf::Scene scene;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    b.model.nodes.push_back(first_pose(nodes[i], int(i)));
    scene.nodes.push_back(int(i));
  }
  b.model.scenes.push_back(scene);
  b.model.defaultScene = 0;
  std::vector<float> times;
  for (const double t : nodes.front().keys.times) times.push_back(float(t));
  const int input = b.add_floats(times, TINYGLTF_TYPE_SCALAR, 1, true);
  tinygltf::Animation anim;
  anim.name = "posetween";
  for (std::size_t i = 0; i < nodes.size(); ++i) add_channels(b, nodes[i], int(i), input, anim);
  b.model.animations.push_back(anim);
  b.encode(out, binary, path);
}

}  // namespace tween
