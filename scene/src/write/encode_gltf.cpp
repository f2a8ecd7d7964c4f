// glTF 2.0 output through tinygltf: static frames and one animated node.
// tinygltf leaves to the caller what the spec requires: Primitive::mode,
// accessor min/max on POSITION and animation inputs, 4-byte alignment.

#include "write/encode_gltf.hpp"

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

#include "write/gltf_file.hpp"

namespace posetween::scene {
namespace {

/// A glTF document whose buffer is made as the file is written: each
/// buffer view records how to make its elements, and the bytes go to the
/// sink in pieces (gltf_file.hpp). An accessor's bounds take one pass over
/// its elements first.
class builder {
 public:
  tinygltf::Model model;

  builder() {
    model.asset.version = "2.0";
    model.asset.generator = std::string("posetween tween_cli ") + posetween::version_string();
    model.buffers.emplace_back();
  }

  /// A new buffer view (4-byte aligned) of `bytes` bytes, which
  /// write(out) appends to `out` when the file is written (calling
  /// out.step() as it goes), and an accessor of `count` elements over it.
  /// The writer is kept until then, with whatever it refers to.
  int add_view(std::size_t bytes, int component, int type, std::size_t count, int target,
               std::function<void(byte_stream&)> write, tinygltf::Accessor a = {}) {
    size_ += (4 - size_ % 4) % 4;
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = size_;
    view.byteLength = bytes;
    view.target = target;
    size_ += bytes;
    views_.push_back({view.byteOffset, bytes, std::move(write)});
    model.bufferViews.push_back(view);
    a.bufferView = int(model.bufferViews.size() - 1);
    a.byteOffset = 0;
    a.componentType = component;
    a.type = type;
    a.count = count;
    model.accessors.push_back(a);
    return int(model.accessors.size() - 1);
  }

  /// A view and accessor of `count` elements of `width` components of type
  /// C: fill(i, out) writes element i's components, for i = 0, 1, ... in
  /// turn when the file is written, and once more before for the bounds
  /// (with_bounds: the accessor's min and max, of the values as stored).
  template <class C, class Fill>
  int add_with(std::size_t count, int width, int component, int type, int target, bool with_bounds, Fill fill) {
    tinygltf::Accessor a;
    if (with_bounds) {
      a.minValues.assign(std::size_t(width), std::numeric_limits<double>::infinity());
      a.maxValues.assign(std::size_t(width), -std::numeric_limits<double>::infinity());
      C element[4];
      for (std::size_t i = 0; i < count; ++i) {
        fill(i, element);
        for (std::size_t c = 0; c < std::size_t(width); ++c) {
          a.minValues[c] = std::min(a.minValues[c], double(element[c]));
          a.maxValues[c] = std::max(a.maxValues[c], double(element[c]));
        }
      }
    }
    const std::size_t size = std::size_t(width) * sizeof(C);
    return add_view(count * size, component, type, count, target,
                    [fill = std::move(fill), count, size](byte_stream& out) {
                      C element[4];
                      for (std::size_t i = 0; i < count; ++i) {
                        fill(i, element);
                        out.s.append(reinterpret_cast<const char*>(element), size);
                        out.step();
                      }
                    },
                    std::move(a));
  }

  /// Vectors as float VEC3s: v(i) gives element i.
  template <class V> int add_vec3(std::size_t count, int target, bool with_bounds, V v) {
    return add_with<float>(count, 3, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, target, with_bounds,
                           [v = std::move(v)](std::size_t i, float* out) {
                             const vec3d p = v(i);
                             out[0] = float(p.x), out[1] = float(p.y), out[2] = float(p.z);
                           });
  }
  /// Floats, `width` to an element (an animation's keys, copied).
  int add_floats(std::vector<float> values, int type, int width, bool with_bounds) {
    const std::size_t count = values.size() / std::size_t(width);
    return add_with<float>(count, width, TINYGLTF_COMPONENT_TYPE_FLOAT, type, 0, with_bounds,
                           [values = std::move(values), width](std::size_t i, float* out) {
                             for (int c = 0; c < width; ++c) out[c] = values[i * std::size_t(width) + std::size_t(c)];
                           });
  }

  /// `topology` as one triangle primitive, laid out by `layout`, with the
  /// position of mesh vertex v given by position(v), and `normals` (one per
  /// mesh vertex, or none); topology, layout and normals are used until the
  /// file is written.
  template <class P>
  void add_mesh(const mesh& topology, const gltf_layout& layout, P position, const std::vector<vec3d>& normals) {
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    const std::size_t n = layout.vertex_count(topology);
    const gltf_layout* l = &layout;
    prim.attributes["POSITION"] =
        add_vec3(n, TINYGLTF_TARGET_ARRAY_BUFFER, true,
                 [l, position = std::move(position)](std::size_t i) { return position(l->mesh_vertex(i)); });
    // glTF requires unit normals: write them only if all can be normalised.
    bool unit = !normals.empty();
    for (std::size_t i = 0; unit && i < normals.size(); ++i) {
      const double len = posetween::detail::norm(normals[i]);
      unit = len > 0 && std::isfinite(len);
    }
    if (unit)
      prim.attributes["NORMAL"] = add_vec3(n, TINYGLTF_TARGET_ARRAY_BUFFER, false, [l, nv = &normals](std::size_t i) {
        const vec3d& v = (*nv)[l->mesh_vertex(i)];
        return v / posetween::detail::norm(v);
      });
    if (!layout.texcoords.empty())
      prim.attributes["TEXCOORD_0"] =
          add_with<float>(layout.texcoords.size(), 2, TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2,
                          TINYGLTF_TARGET_ARRAY_BUFFER, false, [l](std::size_t i, float* out) {
                            out[0] = float(l->texcoords[i].x), out[1] = float(l->texcoords[i].y);
                          });
    const std::size_t triangles = triangle_count(topology);
    if (triangles > 0) {
      // The fan triangles over glTF vertices: the layout's corners with
      // seams, else the mesh's own face indices.
      const std::vector<std::uint32_t>* sizes = &topology.face_sizes;
      const std::vector<std::uint32_t>* indices = layout.corners.empty() ? &topology.face_indices : &layout.corners;
      prim.indices = add_view(triangles * 12, TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, 3 * triangles,
                              TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER, [sizes, indices](byte_stream& out) {
                                for_each_triangle(*sizes, *indices, [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
                                  const std::uint32_t t[3] = {a, b, c};
                                  out.s.append(reinterpret_cast<const char*>(t), sizeof t);
                                  out.step();
                                });
                              });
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

  /// The file, to `put`: tinygltf writes the document (the buffer empty),
  /// the JSON gets the buffer's length, and the buffer follows in pieces,
  /// as a GLB's BIN chunk or as the base64 of a data URI.
  void write(const byte_sink& put, bool binary, const std::string& path) {
    std::string text;
    {
      append_to buffer(text);
      std::ostream s(&buffer);
      tinygltf::TinyGLTF writer;
      if (!writer.WriteGltfSceneToStream(&model, s, !binary, binary))
        throw output_error(path + ": tinygltf could not encode the glTF");
    }
    nlohmann::json doc;
    if (binary) {  // the JSON chunk: its length at byte 12 (little-endian), its text from byte 20
      std::uint32_t length = 0;
      for (int b = 0; b < 4; ++b) length |= std::uint32_t(static_cast<unsigned char>(text[std::size_t(12 + b)])) << (8 * b);
      doc = nlohmann::json::parse(text.begin() + 20, text.begin() + 20 + length);
    } else {
      doc = nlohmann::json::parse(text);
    }
    doc["buffers"][0]["byteLength"] = size_;
    // The spacing tinygltf's writer uses: none in a GLB, 2 (and a newline)
    // in a .gltf, whose buffer 0 is its first data URI (no user string
    // comes before "buffers").
    if (binary) {
      const around_buffer a = glb_around(path, doc.dump(), size_);
      put(a.before);
      write_buffer(put);
      put(a.after);
    } else {
      const around_buffer a = data_uri_around(path, doc.dump(2) + "\n");
      put(a.before);
      base64_stream b64(put);
      write_buffer([&](std::string_view bytes) { b64.write(bytes); });
      b64.finish();
      put(a.after);
    }
  }

 private:
  /// Every view's bytes in turn, in pieces of about 4 MiB.
  void write_buffer(const byte_sink& put) {
    std::string piece;
    byte_stream out(piece, &put);
    std::size_t written = 0;
    for (const view_data& v : views_) {
      out.s.append(v.offset - written, '\0');  // alignment
      v.write(out);
      written = v.offset + v.bytes;
    }
    out.finish();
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

  struct view_data {
    std::size_t offset, bytes;
    std::function<void(byte_stream&)> write;
  };
  std::vector<view_data> views_;
  std::size_t size_ = 0;
};

}  // namespace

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

void encode_gltf_frame(const byte_sink& put, bool binary, const std::string& path, const mesh& topology,
                       const gltf_layout& layout, const std::vector<vec3d>& positions, const std::vector<vec3d>& normals) {
  builder b;
  b.add_mesh(topology, layout, [p = &positions](std::uint32_t v) { return (*p)[v]; }, normals);
  tinygltf::Node node;
  node.name = "posetween";
  node.mesh = 0;
  b.add_scene(node);
  b.write(put, binary, path);
}

namespace {

/// Node i's mesh (meshes[i]) and its morph targets.
void add_animated_mesh(builder& b, const animated_node& a) {
  b.add_mesh(*a.topology, a.layout, [&a](std::uint32_t v) { return a.local_position(v); }, a.topology->normals);
  tinygltf::Mesh& mesh = b.model.meshes.back();
  if (!a.name.empty()) mesh.name = a.name;
  const std::size_t n = a.layout.vertex_count(*a.topology);
  for (std::size_t t = 0; t < a.morph_targets; ++t) {
    const int target = b.add_vec3(n, TINYGLTF_TARGET_ARRAY_BUFFER, true,  // min/max required here too
                                  [&a, t](std::size_t i) { return a.displacement(t, a.layout.mesh_vertex(i)); });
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
  const int tr = b.add_vec3(n, 0, false, [&a](std::size_t i) { return a.keys.translations[i]; });
  const int ro = b.add_floats(rotations, TINYGLTF_TYPE_VEC4, 4, false);
  std::vector<std::pair<int, const char*>> channels{{tr, "translation"}, {ro, "rotation"}};
  if (!a.keys.weights.empty())  // the node has morph targets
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

void encode_gltf_animation(const byte_sink& put, bool binary, const std::string& path,
                           const std::vector<animated_node>& nodes) {
  builder b;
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
  b.write(put, binary, path);
}

}  // namespace posetween::scene
