#include "write/encode_gltf_scene.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <initializer_list>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include <glm/gtc/matrix_inverse.hpp>
#include <nlohmann/json.hpp>

#include <posetween/quat.hpp>

#include "common/files.hpp"
#include "write/for_each_index.hpp"
#include "write/gltf_file.hpp"

namespace posetween::scene {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

[[noreturn]] void fail(const std::string& path, const std::string& why) { throw io_error(path + ": " + why); }

std::string slurp(const std::string& path) {
  std::ifstream in(files::path_of(path), std::ios::binary);
  if (!in) fail(path, "cannot read it again to write the animation");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::uint32_t u32(const std::string& b, std::size_t at) {
  std::uint32_t v = 0;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}

/// START's JSON and, for a GLB, its BIN chunk.
struct document {
  json doc;
  std::string bin;
  bool has_bin = false;
};

document load(const std::string& path) {
  const std::string bytes = slurp(path);
  document d;
  try {
    if (bytes.size() >= 20 && u32(bytes, 0) == 0x46546C67u) {  // "glTF"
      const std::uint32_t jlen = u32(bytes, 12);
      if (20ull + jlen > bytes.size()) fail(path, "truncated GLB");
      d.doc = json::parse(bytes.begin() + 20, bytes.begin() + 20 + jlen);
      const std::size_t b = 20 + jlen;
      if (b + 8 <= bytes.size() && u32(bytes, b + 4) == 0x004E4942u) {
        const std::uint32_t blen = u32(bytes, b);
        if (b + 8ull + blen > bytes.size()) fail(path, "truncated GLB");
        d.bin = bytes.substr(b + 8, blen);
        d.has_bin = true;
      }
    } else {
      d.doc = json::parse(bytes);
    }
  } catch (const json::exception& e) {
    fail(path, std::string("not valid glTF JSON: ") + e.what());
  }
  return d;
}

/// A relative URI of START, made to resolve from the output's directory.
std::string relocate(const std::string& uri, const fs::path& from_dir, const fs::path& to_dir) {
  if (uri.rfind("data:", 0) == 0 || uri.find("://") != std::string::npos || uri.empty() || uri[0] == '/') return uri;
  std::error_code ec;
  const fs::path target = fs::weakly_canonical(from_dir / uri, ec);
  const fs::path rel = fs::relative(target, fs::weakly_canonical(to_dir, ec), ec);
  return ec || rel.empty() ? uri : rel.generic_string();
}

void relocate_uris(json& doc, const fs::path& from_dir, const fs::path& to_dir) {
  for (const char* key : {"buffers", "images"})
    if (doc.contains(key) && doc[key].is_array())
      for (auto& item : doc[key])
        if (item.is_object() && item.contains("uri") && item["uri"].is_string())
          item["uri"] = relocate(item["uri"].get<std::string>(), from_dir, to_dir);
}

/// Translation, rotation and scale of an affine matrix; false if it shears
/// (no TRS form). Files store rotation matrices in float, orthonormal to
/// about 1e-7 only: a shear below 1e-5 is rounding, not a shear.
bool decompose(const glm::dmat4& m, vec3d& t, posetween::quatd& r, vec3d& s) {
  t = vec3d(m[3]);
  glm::dmat3 a(m);
  for (int c = 0; c < 3; ++c) s[c] = posetween::detail::norm(vec3d(a[c]));
  if (glm::determinant(a) < 0) s.x = -s.x;
  if (!(std::abs(s.x) > 0 && std::abs(s.y) > 0 && std::abs(s.z) > 0)) return false;
  glm::dmat3 rot(a[0] / s.x, a[1] / s.y, a[2] / s.z);
  r = posetween::quatd::from_matrix(rot);
  const glm::dmat3 back = r.matrix();
  double err = 0;
  for (int c = 0; c < 3; ++c) err = std::max(err, posetween::detail::norm(vec3d(back[c] - rot[c])));
  return err <= 1e-5;
}

/// Appends bytes to the animation's buffer (4-aligned) and returns a view.
struct appender {
  json& doc;
  std::string& data;
  int buffer;
  int view(const void* bytes, std::size_t n) {
    while (data.size() % 4) data.push_back('\0');
    const std::size_t offset = data.size();
    data.append(static_cast<const char*>(bytes), n);
    json& views = doc["bufferViews"];
    views.push_back({{"buffer", buffer}, {"byteOffset", offset}, {"byteLength", n}});
    return int(views.size()) - 1;
  }
  int accessor(const std::vector<float>& v, const char* type, std::size_t width, bool bounds) {
    json a = {{"bufferView", view(v.data(), v.size() * sizeof(float))},
              {"componentType", 5126},
              {"count", v.size() / width},
              {"type", type}};
    if (bounds) {
      json lo = json::array(), hi = json::array();
      for (std::size_t c = 0; c < width; ++c) {
        float mn = v[c], mx = v[c];
        for (std::size_t i = c; i < v.size(); i += width) mn = std::min(mn, v[i]), mx = std::max(mx, v[i]);
        lo.push_back(mn);
        hi.push_back(mx);
      }
      a["min"] = lo;
      a["max"] = hi;
    }
    json& accessors = doc["accessors"];
    accessors.push_back(std::move(a));
    return int(accessors.size()) - 1;
  }
};

/// Arrays of many small objects (per moving node: two accessors, two
/// samplers, two channels; 24,576 for 4,096 nodes) kept as JSON text and
/// spliced into the document's dump in place of placeholder strings: as
/// nlohmann objects they cost a quarter of the write.
class spliced_arrays {
 public:
  spliced_arrays() {
    std::random_device r;
    tag_ = "\x1fposetween-" + std::to_string(r()) + std::to_string(r()) + "-";
  }
  /// The string that stands for array k's objects in the document.
  json placeholder(int k) const { return json(tag_ + std::to_string(k)); }
  /// One piece of an object: text, or a number (written as it is).
  struct piece {
    piece(const char* t) : text(t) {}
    piece(std::size_t v) : number(v), is_number(true) {}
    piece(int v) : number(std::size_t(v)), is_number(true) {}  // indices: never negative here
    const char* text = nullptr;
    std::size_t number = 0;
    bool is_number = false;
  };
  /// Appends to array k the object made of `pieces`, one after the other.
  void add(int k, std::initializer_list<piece> pieces) {
    std::string& t = text_[k];
    if (count_[k]++) t += ',';
    for (const piece& p : pieces) {
      if (!p.is_number) {
        t += p.text;
        continue;
      }
      char digits[24];
      const auto end = std::to_chars(digits, digits + sizeof digits, p.number).ptr;
      t.append(digits, end);
    }
  }
  std::size_t count(int k) const { return count_[k]; }
  /// `dumped` with each placeholder (a JSON string) replaced by its objects.
  std::string spliced(const std::string& dumped) const {
    std::string out;
    out.reserve(dumped.size() + text_[0].size() + text_[1].size() + text_[2].size());
    std::vector<std::pair<std::size_t, int>> where;  // in the dump's order (its keys sorted)
    for (int k = 0; k < 3; ++k)
      if (count_[k]) {
        const std::size_t at = dumped.find(placeholder(k).dump());
        if (at == std::string::npos) throw std::logic_error("spliced_arrays: a placeholder is missing");
        where.emplace_back(at, k);
      }
    std::sort(where.begin(), where.end());
    std::size_t from = 0;
    for (const auto& [at, k] : where) {
      out.append(dumped, from, at - from).append(text_[k]);
      from = at + placeholder(k).dump().size();
    }
    return out.append(dumped, from, std::string::npos);
  }

 private:
  std::string tag_, text_[3];
  std::size_t count_[3] = {0, 0, 0};
};

std::string unbase64(const std::string& in) {
  std::string out;
  std::uint32_t acc = 0;
  int bits = 0;
  for (const char c : in) {
    int v = -1;
    if (c >= 'A' && c <= 'Z') v = c - 'A';
    else if (c >= 'a' && c <= 'z') v = c - 'a' + 26;
    else if (c >= '0' && c <= '9') v = c - '0' + 52;
    else if (c == '+') v = 62;
    else if (c == '/') v = 63;
    if (v < 0) continue;
    acc = (acc << 6) | std::uint32_t(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(char((acc >> bits) & 0xFF));
    }
  }
  return out;
}

/// A URI of START that names a file beside it (relative, not data:, no
/// scheme).
bool names_a_file(const std::string& uri) {
  return !uri.empty() && uri.rfind("data:", 0) != 0 && uri.find("://") == std::string::npos && uri[0] != '/';
}

/// The bytes of the file that START's relative URI names (percent escapes
/// decoded), for a self-contained output.
std::string file_of(const std::string& uri, const fs::path& start_dir, const std::string& start_path) {
  std::string name;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
      name += char(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      name += uri[i];
    }
  }
  std::ifstream in(start_dir / fs::u8path(name), std::ios::binary);
  std::stringstream bytes;
  if (in) bytes << in.rdbuf();
  if (!in || in.bad()) fail(start_path, "cannot read '" + uri + "', which it names, to put it in a self-contained file");
  return bytes.str();
}

/// For a GLB: START's BIN chunk and its data-URI buffers (with `embed_from`,
/// the files its buffers name too), one after the other, as the new BIN
/// chunk (buffer 0); other buffers keep their URIs. The buffer views are
/// renumbered and shifted to match.
std::string pack_into_bin(json& doc, const document& d, const std::string& path, const fs::path* embed_from) {
  std::string bin;
  json buffers = json::array({json::object()});
  std::vector<std::pair<int, std::size_t>> where;  // old buffer -> (new buffer, offset)
  for (const auto& b : doc["buffers"]) {
    const std::string uri = b.is_object() && b.contains("uri") && b["uri"].is_string() ? b["uri"].get<std::string>() : "";
    const bool data_uri = uri.rfind("data:", 0) == 0;
    const bool file = embed_from && names_a_file(uri);
    if (uri.empty() || data_uri || file) {
      while (bin.size() % 4) bin.push_back('\0');
      where.emplace_back(0, bin.size());
      if (data_uri) {
        const auto comma = uri.find(',');
        if (comma == std::string::npos) fail(path, "a buffer's data URI has no data");
        bin += unbase64(uri.substr(comma + 1));
      } else if (file) {
        std::string bytes = file_of(uri, *embed_from, path);
        if (b.contains("byteLength") && b["byteLength"].is_number_unsigned() && bytes.size() > b["byteLength"].get<std::size_t>())
          bytes.resize(b["byteLength"].get<std::size_t>());
        bin += bytes;
      } else {
        bin += d.bin;
      }
    } else {
      where.emplace_back(int(buffers.size()), 0);
      buffers.push_back(b);
    }
  }
  for (auto& v : doc["bufferViews"]) {
    const int old = v.value("buffer", 0);
    if (old < 0 || std::size_t(old) >= where.size()) fail(path, "a buffer view refers to a missing buffer");
    v["buffer"] = where[std::size_t(old)].first;
    if (where[std::size_t(old)].first == 0) v["byteOffset"] = v.value("byteOffset", std::size_t(0)) + where[std::size_t(old)].second;
  }
  doc["buffers"] = buffers;
  return bin;
}

/// The local transform at each frame, W_parent(t)^-1 W(t), of each node
/// that moves and has a parent (empty for the others), with W(t) =
/// motion(t) W(0) for moving parts and W_parent(t) L(0) otherwise (world
/// transforms kept only for nodes with children); `reached` says which
/// nodes the hierarchy reaches.
std::vector<std::vector<glm::dmat4>> local_transforms(const std::vector<scene_node>& nodes, const scene_motion& m,
                                                      std::vector<bool>& reached) {
  const std::size_t frames = m.times.size();
  std::vector<std::vector<glm::dmat4>> world(nodes.size()), local(nodes.size());
  std::vector<bool> parent(nodes.size(), false);
  for (const auto& x : nodes)
    if (x.parent >= 0 && std::size_t(x.parent) < nodes.size()) parent[std::size_t(x.parent)] = true;
  // Parents come before children in a depth-first visit; nodes are indexed
  // as in the file, so walk until every reachable node is done.
  reached.assign(nodes.size(), false);
  for (bool progress = true; progress;) {
    progress = false;
    for (std::size_t n = 0; n < nodes.size(); ++n) {
      if (reached[n]) continue;
      const int p = nodes[n].parent;
      if (p >= 0 && !reached[std::size_t(p)]) continue;
      const bool moving = !m.motions[n].empty(), keep_world = parent[n], keep_local = moving && p >= 0;
      if (keep_world) world[n].resize(frames);
      if (keep_local) local[n].resize(frames);
      for (std::size_t k = 0; k < frames && (keep_world || keep_local); ++k) {
        const glm::dmat4 up = p >= 0 ? world[std::size_t(p)][k] : glm::dmat4(1.0);
        const glm::dmat4 w = moving ? m.motions[n][k].matrix() * nodes[n].world : up * nodes[n].local;
        if (keep_world) world[n][k] = w;
        if (keep_local) local[n][k] = glm::inverse(up) * w;
      }
      reached[n] = progress = true;
    }
  }
  return local;
}

bool differs(const glm::dmat4& m, const glm::dmat4& start) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (std::abs(m[c][r] - start[c][r]) > 1e-12 * (1 + std::abs(start[c][r]))) return true;
  return false;
}

/// A node's local translations and rotations, one per frame (its scale
/// stays START's), as the file will hold them.
struct trs_track {
  bool written = false;  // the animation holds it
  bool trs = true;       // every frame has a translation-rotation form
  std::vector<float> translations, rotations;
};

/// The animation's tracks: every reached node that moves; when none does,
/// every reached mesh node, still (so that the animation lasts its frames:
/// a render of a still scene, a camera path). A still node's track is its
/// START TRS; a moving root's its START TRS moved by the rigid motion,
/// without matrices (M T0 R0 S0 = (M T0 R0) S0: translation M(t0),
/// rotation M.q q0); a moving child's from the matrices W_parent^-1 W.
std::vector<trs_track> trs_tracks(const std::vector<scene_node>& nodes, const scene_motion& m,
                                  const std::vector<std::vector<glm::dmat4>>& local,
                                  const std::vector<bool>& reached) {
  std::vector<trs_track> out(nodes.size());
  const std::size_t frames = m.times.size();
  auto make = [&](std::size_t n) {
    const bool still = m.motions[n].empty(), root = nodes[n].parent < 0;
    trs_track& track = out[n];
    track.translations.reserve(3 * frames);
    track.rotations.reserve(4 * frames);
    vec3d t0, s0;
    posetween::quatd q0;
    const bool start_trs = decompose(nodes[n].local, t0, q0, s0);
    bool moves = false;
    posetween::quatd previous{0, 0, 0, 1};
    for (std::size_t k = 0; k < frames; ++k) {
      vec3d t, s;
      posetween::quatd q;
      bool ok = start_trs;
      if (still) {
        t = t0, q = q0;
      } else if (root) {
        t = m.motions[n][k].apply(t0);
        q = (m.motions[n][k].rotation * q0).normalized();
        moves = moves || posetween::detail::norm(t - t0) > 1e-12 * (1 + posetween::detail::norm(t0)) ||
                std::min(posetween::detail::norm(q.vec() - q0.vec()) + std::abs(q.w - q0.w),
                         posetween::detail::norm(q.vec() + q0.vec()) + std::abs(q.w + q0.w)) > 1e-12;
      } else {
        ok = decompose(local[n][k], t, q, s);
        moves = moves || differs(local[n][k], nodes[n].local);
      }
      track.trs = track.trs && ok;
      if (k > 0 && dot(q, previous) < 0) q = -q;  // one hemisphere, for engines that interpolate components
      previous = q;
      track.translations.insert(track.translations.end(), {float(t.x), float(t.y), float(t.z)});
      track.rotations.insert(track.rotations.end(), {float(q.x), float(q.y), float(q.z), float(q.w)});
    }
    return moves;
  };
  for_each_index(nodes.size(), m.workers, [&](std::size_t n) {
    if (!reached[n] || m.motions[n].empty()) return;
    out[n].written = make(n);
    if (!out[n].written) out[n] = trs_track{};  // a motion that keeps START's pose: no channel
  });
  bool any = false;
  for (const trs_track& t : out) any = any || t.written;
  if (!any)
    for (std::size_t n = 0; n < nodes.size(); ++n)
      if (reached[n] && nodes[n].mesh >= 0) {
        make(n);
        out[n].written = true;
      }
  return out;
}

/// The MIME type glTF needs for an image in a buffer view, from its first
/// bytes (PNG, JPEG, WebP, KTX2).
const char* image_type(const std::string& b) {
  if (b.rfind("\x89PNG", 0) == 0) return "image/png";
  if (b.rfind("\xFF\xD8\xFF", 0) == 0) return "image/jpeg";
  if (b.size() >= 12 && b.rfind("RIFF", 0) == 0 && b.compare(8, 4, "WEBP") == 0) return "image/webp";
  if (b.rfind("\xABKTX 20\xBB", 0) == 0) return "image/ktx2";
  return nullptr;
}

/// The images START names as files, moved into buffer views.
void embed_images(json& doc, appender& add, const fs::path& start_dir, const std::string& start_path) {
  if (!doc.contains("images") || !doc["images"].is_array()) return;
  for (auto& image : doc["images"]) {
    if (!image.is_object() || !image.contains("uri") || !image["uri"].is_string()) continue;
    const std::string uri = image["uri"].get<std::string>();
    if (!names_a_file(uri)) continue;
    const std::string bytes = file_of(uri, start_dir, start_path);
    const char* type = image_type(bytes);
    if (!type) fail(start_path, "image '" + uri + "' is not PNG, JPEG, WebP or KTX2, so a self-contained file cannot hold it");
    image.erase("uri");
    image["bufferView"] = add.view(bytes.data(), bytes.size());
    image["mimeType"] = type;
  }
}

/// Where the animation's bytes go: START's GLB BIN chunk (buffer 0, its
/// bytes into `data`), or a buffer of its own (a data URI in .gltf, the BIN
/// chunk in a GLB written from a .gltf). Returns the buffer's index.
int animation_buffer(document& d, bool binary, const std::string& start_path, const fs::path* self_contained,
                     std::string& data) {
  json& doc = d.doc;
  if (binary) {
    data = pack_into_bin(doc, d, start_path, self_contained);
    return 0;
  }
  if (d.has_bin)  // a GLB's chunk goes into the .gltf as a data URI
    doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64(d.bin);
  doc["buffers"].push_back(json::object());
  return int(doc["buffers"].size()) - 1;
}

/// Every written track's floats one after the other in one buffer view (a
/// view each would be 8,192 more JSON objects for 4,096 nodes): at[n] is
/// node n's offset in it. Returns the view's index, or -1 if none.
int append_tracks(json& doc, std::string& data, int buffer, const std::vector<trs_track>& tracks,
                  std::vector<std::size_t>& at) {
  at.assign(tracks.size(), 0);
  while (data.size() % 4) data.push_back('\0');
  const std::size_t first = data.size();
  for (std::size_t n = 0; n < tracks.size(); ++n)
    if (tracks[n].written) {
      at[n] = data.size() - first;
      for (const auto* v : {&tracks[n].translations, &tracks[n].rotations})
        data.append(reinterpret_cast<const char*>(v->data()), v->size() * sizeof(float));
    }
  if (data.size() == first) return -1;
  doc["bufferViews"].push_back({{"buffer", buffer}, {"byteOffset", first}, {"byteLength", data.size() - first}});
  return int(doc["bufferViews"].size()) - 1;
}

/// Node n's "matrix" as translation, rotation and scale (animated nodes
/// must use TRS).
void use_trs(json& node, const glm::dmat4& local) {
  if (!node.contains("matrix")) return;
  vec3d t, s;
  posetween::quatd q;
  decompose(local, t, q, s);
  node.erase("matrix");
  node["translation"] = {t.x, t.y, t.z};
  node["rotation"] = {q.x, q.y, q.z, q.w};
  node["scale"] = {s.x, s.y, s.z};
}

/// The animation's accessors, samplers and channels for every written
/// track, as text for `text` (times: the input accessor, block: the tracks'
/// buffer view, at: each node's offset in it); fails naming the output if a
/// track has no translation-rotation form.
void describe_tracks(json& doc, spliced_arrays& text, const std::vector<scene_node>& nodes,
                     const std::vector<trs_track>& tracks, const std::vector<std::size_t>& at, int times, int block,
                     const std::string& start_path, const std::string& output_path) {
  const std::size_t outputs = doc["accessors"].size();
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    if (!tracks[n].written) continue;
    if (!tracks[n].trs)
      fail(output_path, "node '" + nodes[n].name + "' of " + start_path +
                            ": its motion has no translation-rotation form in its parent's frame (a parent scaled unevenly)");
    use_trs(doc["nodes"][n], nodes[n].local);
    std::size_t offset = at[n];
    for (const auto& [values, path, width] : {std::tuple{&tracks[n].translations, "translation", 3},
                                              std::tuple{&tracks[n].rotations, "rotation", 4}}) {
      const std::size_t k = text.count(1);  // this sampler's index, and its output accessor's - outputs
      text.add(0, {"{\"bufferView\":", block, ",\"byteOffset\":", offset, ",\"componentType\":5126,\"count\":",
                   values->size() / std::size_t(width), width == 3 ? ",\"type\":\"VEC3\"}" : ",\"type\":\"VEC4\"}"});
      text.add(1, {"{\"input\":", times, ",\"output\":", outputs + k, ",\"interpolation\":\"LINEAR\"}"});
      text.add(2, {"{\"sampler\":", k, ",\"target\":{\"node\":", n, ",\"path\":\"", path, "\"}}"});
      offset += values->size() * sizeof(float);
    }
  }
}

}  // namespace

void encode_gltf_scene(const byte_sink& put, bool binary, const std::string& start_path, const std::vector<scene_node>& nodes,
                       const scene_motion& motion, const std::string& output_path, bool self_contained) {
  if (self_contained && !binary) throw std::logic_error("encode_gltf_scene: a self-contained glTF is a GLB");
  document d = load(start_path);
  json& doc = d.doc;
  const fs::path start_dir = files::path_of(start_path).parent_path();
  if (!self_contained) relocate_uris(doc, start_dir, fs::absolute(output_path).parent_path());
  for (const char* key : {"accessors", "bufferViews", "buffers", "animations"})
    if (!doc.contains(key)) doc[key] = json::array();
  std::string data;
  const int buffer = animation_buffer(d, binary, start_path, self_contained ? &start_dir : nullptr, data);
  appender add{doc, data, buffer};
  if (self_contained) embed_images(doc, add, start_dir, start_path);

  std::vector<bool> reached;
  const auto local = local_transforms(nodes, motion, reached);
  const auto tracks = trs_tracks(nodes, motion, local, reached);
  // The buffer at its final size at once (each view padded to 4 bytes): no
  // copies and fresh pages as it grows (tens of MB for thousands of nodes).
  std::size_t bytes = data.size() + 4 * motion.times.size() + 4;
  for (const auto& t : tracks)
    if (t.written) bytes += 4 * (t.translations.size() + t.rotations.size()) + 8;
  data.reserve(bytes);
  std::vector<float> times;
  for (const double t : motion.times) times.push_back(float(t));
  const int input = add.accessor(times, "SCALAR", 1, true);
  std::vector<std::size_t> at;
  const int block = append_tracks(doc, data, buffer, tracks, at);
  spliced_arrays text;  // [0] accessors, [1] samplers, [2] channels
  describe_tracks(doc, text, nodes, tracks, at, input, block, start_path, output_path);
  json anim = {{"name", "posetween"}, {"samplers", json::array()}, {"channels", json::array()}};
  if (text.count(1) > 0) {
    doc["accessors"].push_back(text.placeholder(0));
    anim["samplers"].push_back(text.placeholder(1));
    anim["channels"].push_back(text.placeholder(2));
  }
  // First: Blender plays only the first animation of a file.
  doc["animations"].insert(doc["animations"].begin(), std::move(anim));
  while (data.size() % 4) data.push_back('\0');
  doc["buffers"][std::size_t(buffer)]["byteLength"] = data.size();
  if (!binary) doc["buffers"][std::size_t(buffer)]["uri"] = "data:application/octet-stream;base64," + base64(data);

  if (!binary) {
    put(text.spliced(doc.dump()));
    return;
  }
  const around_buffer a = glb_around(output_path, text.spliced(doc.dump()), data.size());
  put(a.before);
  put(data);
  put(a.after);
}

}  // namespace posetween::scene
