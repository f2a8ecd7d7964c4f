#include "write/write_frames.hpp"

#include <algorithm>
#include <chrono>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>

#include "common/files.hpp"
#include "write/encode_gltf.hpp"
#include "write/encode_gltf_scene.hpp"
#include "write/for_each_index.hpp"
#include "write/gltf_file.hpp"
#include "write/obj_template.hpp"
#include <posetween/scene/viewer.hpp>
#include "match/parts.hpp"

namespace posetween::scene {
namespace {

/// One animated node per rigid body: its own vertices about its pivot,
/// computed from the plan as the encoder writes them.
animated_node body_node(const motion_plan& plan, const mesh& start, std::size_t b, const output_spec& spec) {
  const body& bd = plan.bodies()[b];
  animated_node a;
  const bool whole = plan.bodies().size() == 1;
  if (whole) {
    a.topology = &start;
  } else {
    a.name = bd.name;
    std::vector<std::uint32_t> faces;
    for (const std::size_t p : bd.parts) faces.insert(faces.end(), plan.parts()[p].faces.begin(), plan.parts()[p].faces.end());
    std::sort(faces.begin(), faces.end());
    a.own = std::make_shared<const mesh>(submesh(start, bd.vertices, faces));
    a.topology = a.own.get();
  }
  a.layout = make_gltf_layout(*a.topology);
  a.local_position = [&plan, b](std::size_t i) { return plan.local_position(b, i); };
  a.morph_targets = plan.morph_target_count(b);
  a.displacement = [&plan, b](std::size_t t, std::size_t i) { return plan.morph_target(b, t, i); };
  std::vector<double> weights;
  for (long k = spec.first; k <= spec.last; ++k) {
    const rigidd p = plan.pose(b, k);
    a.keys.times.push_back(double(k) / spec.fps);
    a.keys.translations.push_back(p.apply(bd.pivot));
    a.keys.rotations.push_back(p.rotation);
    if (a.morph_targets > 0) {
      plan.morph_weights(b, k, weights);
      a.keys.weights.insert(a.keys.weights.end(), weights.begin(), weights.end());
    }
  }
  return a;
}

/// What the page shows beside the animation: the pose files' names, N,
/// the frame range and rate, the keys' frames.
page_facts facts_of(const motion_plan& plan, const output_spec& spec) {
  page_facts f;
  const auto& keys = plan.keys();
  const auto name = [&keys](std::size_t j) { return std::filesystem::u8path(keys[j].path).filename().u8string(); };
  const char* arrow = " \xe2\x86\x92 ";
  for (std::size_t j = 0; j < keys.size() && keys.size() <= 4; ++j) f.title += (j ? arrow : "") + name(j);
  if (keys.size() > 4)  // "a.obj -> b.obj -> ... -> z.obj (12 poses)"
    f.title = name(0) + arrow + name(1) + arrow + "..." + arrow + name(keys.size() - 1) + " (" +
              std::to_string(keys.size()) + " poses)";
  for (const plan_key& k : keys) f.keys.push_back(k.frame);
  f.frames = spec.frames;
  f.first = spec.first;
  f.last = spec.last;
  f.fps = spec.fps;
  return f;
}

/// Output 0 made by `encode` (an animated glTF): as it is or, for a page,
/// its GLB streamed as base64 into the page (its header and JSON, the
/// first 20 + JSON-length bytes, kept on the way to see whether the page
/// needs the Draco decoder, which follows the GLB).
void write_glb_or_page(const motion_plan& plan, const output_spec& spec, output_set& outputs,
                       const std::function<void(const byte_sink&)>& encode) {
  outputs.write_with(0, [&](const byte_sink& put) {
    if (!spec.page) return encode(put);
    const page_facts facts = facts_of(plan, spec);
    put(viewer_page_around(facts, false).before);
    base64_stream text(put);
    std::string head;  // the GLB's header and JSON chunk, 20 + its length bytes
    const auto wanted = [&head] {
      if (head.size() < 20) return std::size_t(20);
      std::size_t json = 0;
      for (std::size_t i = 0; i < 4; ++i) json |= std::size_t(std::uint8_t(head[12 + i])) << (8 * i);
      return 20 + json;
    };
    encode([&](std::string_view bytes) {
      while (!bytes.empty() && head.size() < wanted()) {
        const std::size_t take = std::min(bytes.size(), wanted() - head.size());
        head.append(bytes.substr(0, take));
        text.write(bytes.substr(0, take));
        bytes.remove_prefix(take);
      }
      text.write(bytes);
    });
    text.finish();
    put(viewer_page_around(facts, glb_uses_draco(head)).after);
  });
}

/// START's glTF document, its mesh nodes moved with their bodies (the
/// tracks made on every core: 740,000 poses for 4,096 parts in 180 frames).
void write_scene_animation(const motion_plan& plan, const scene_data& start, const std::string& start_path,
                           const output_spec& spec, output_set& outputs, const write_events& events) {
  scene_motion motion;
  motion.motions.resize(start.nodes.size());
  for (long k = spec.first; k <= spec.last; ++k) motion.times.push_back(double(k) / spec.fps);
  const unsigned workers = spec.threads ? spec.threads : std::max(1u, std::thread::hardware_concurrency());
  motion.workers = workers;
  const auto track = [&](std::vector<posetween::rigidd>& m, auto&& pose) {
    m.reserve(motion.times.size());
    for (long k = spec.first; k <= spec.last; ++k) m.push_back(pose(k));
  };
  if (plan.by_hierarchy()) {  // every node follows its own track
    for_each_index(start.nodes.size(), workers,
                   [&](std::size_t n) { track(motion.motions[n], [&](long k) { return plan.node_pose(n, k); }); });
  } else {  // mesh nodes move with their bodies; the rest keep their local transforms
    for_each_index(plan.parts().size(), workers, [&](std::size_t p) {
      const std::size_t b = plan.body_of(p);
      track(motion.motions[std::size_t(plan.parts()[p].node)], [&](long k) { return plan.pose(b, k); });
    });
  }
  write_glb_or_page(plan, spec, outputs, [&](const byte_sink& put) {
    encode_gltf_scene(put, spec.format == mesh_format::glb, start_path, start.nodes, motion, spec.path, spec.page);
  });
  if (events.stop && events.stop()) throw interrupted_error("interrupted");
}

void write_animation(const motion_plan& plan, const mesh& start, const output_spec& spec, output_set& outputs,
                     const write_events& events) {
  std::vector<animated_node> nodes;
  for (std::size_t b = 0; b < plan.bodies().size(); ++b) nodes.push_back(body_node(plan, start, b, spec));
  write_glb_or_page(plan, spec, outputs, [&](const byte_sink& put) {
    encode_gltf_animation(put, spec.format == mesh_format::glb, spec.path, nodes);
  });
  if (events.stop && events.stop()) throw interrupted_error("interrupted");
}

/// Frames in parallel: each worker owns its buffers, so memory does not
/// grow with the number of frames.
class sequence_writer {
 public:
  sequence_writer(const motion_plan& plan, const mesh& start, const std::string& start_path, const output_spec& spec,
                  output_set& outputs, const write_events& events)
      : plan_(plan), start_(start), spec_(spec), outputs_(outputs), events_(events),
        layout_(is_gltf(spec.format) ? make_gltf_layout(start) : gltf_layout{}),
        count_(spec.last - spec.first + 1) {
    if (spec.format == mesh_format::obj && spec.keep_obj_lines && format_of(start_path) == mesh_format::obj) {
      obj_template t(start_path, start.positions.size(), spec.path);
      if (t.worth_keeping()) template_.emplace(std::move(t));
    }
  }

  void run() {
    // A writer holds one frame's vertices (24 bytes a vertex, 48 with
    // normals; its bytes go to the file in pieces): past 4 million
    // vertices, one writer unless --threads says otherwise (such frames are
    // bound by the disk anyway), so that the peak stays near the mesh's
    // own size.
    const bool large = start_.positions.size() > 4000000;
    const unsigned hw = large ? 1u : std::max(1u, std::thread::hardware_concurrency());
    const unsigned workers = unsigned(std::min<long>(spec_.threads ? spec_.threads : hw, count_));
    std::vector<std::thread> pool;
    for (unsigned w = 0; w < workers; ++w) pool.emplace_back([this] { work(); });
    while (done_ < count_ && !failed_ && !stopped_) {
      try {  // a caller's callback that throws stops the writers first
        if (events_.progress) events_.progress(done_, count_);
        if (events_.stop && events_.stop()) stopped_ = true;
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex_);
        if (!failed_) error_ = std::current_exception();
        failed_ = true;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      if (next_ >= count_ + long(workers)) break;  // every worker has taken its last, empty turn
    }
    for (auto& t : pool) t.join();
    if (failed_) std::rethrow_exception(error_);
    if (events_.progress) events_.progress(done_, count_);
    if (stopped_) throw interrupted_error("interrupted");
  }

 private:
  void work() {
    std::vector<vec3d> pos, nrm;
    std::vector<posetween::mat3<double>> rotations;
    std::string bytes;
    for (;;) {
      const long i = next_++;
      if (i >= count_ || failed_ || stopped_) return;
      if (events_.stop && events_.stop()) {
        stopped_ = true;
        return;
      }
      try {
        plan_.frame(spec_.first + i, pos, nrm);
        if (template_) {
          rotations.clear();
          for (std::size_t b = 0; b < plan_.bodies().size(); ++b)
            rotations.push_back(plan_.pose(b, spec_.first + i).rotation.matrix());
          const auto& owner = plan_.vertex_bodies();
          outputs_.write_with(std::size_t(i), [&](const byte_sink& put) {
            byte_stream out(bytes, &put);
            template_->encode(out, pos, [&](std::uint32_t v) { return rotations[owner[v]]; }, spec_.numbers);
          });
        } else if (is_gltf(spec_.format)) {
          outputs_.write_with(std::size_t(i), [&](const byte_sink& put) {
            encode_gltf_frame(put, spec_.format == mesh_format::glb, outputs_.final_path(std::size_t(i)), start_,
                              layout_, pos, nrm);
          });
        } else {
          outputs_.write_with(std::size_t(i), [&](const byte_sink& put) {
            byte_stream out(bytes, &put);
            encode_mesh(out, spec_.format, start_, pos, nrm, spec_.numbers);
          });
        }
        ++done_;
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex_);
        if (!failed_) error_ = std::current_exception();
        failed_ = true;
        return;
      }
    }
  }

  const motion_plan& plan_;
  const mesh& start_;
  const output_spec& spec_;
  output_set& outputs_;
  const write_events& events_;
  const gltf_layout layout_;
  std::optional<obj_template> template_;
  const long count_;
  std::atomic<long> next_{0}, done_{0};
  std::atomic<bool> failed_{false}, stopped_{false};
  std::mutex error_mutex_;
  std::exception_ptr error_;
};

}  // namespace

output_spec make_output_spec(const std::string& path) {
  output_spec spec;
  spec.path = path;
  auto format = format_of(path);
  try {
    spec.pattern = parse_pattern(path);
  } catch (const std::invalid_argument& e) {
    throw usage_error(std::string("-o ") + e.what());
  }
  if (!format && is_page(path)) {
    if (spec.pattern)
      throw usage_error("-o '" + path + "': an HTML page holds the whole animation, so it takes no frame pattern " +
                        "(write anim.html)");
    spec.page = true;
    format = mesh_format::glb;
  }
  if (!format)
    throw usage_error("-o '" + path + "': unsupported output extension (use .obj .ply .off .stl .glb with a " +
                      "frame pattern such as frames/frame_%04d.obj, or anim.glb / anim.gltf / anim.html)");
  spec.format = *format;
  if (!spec.pattern && !is_gltf(*format))
    throw usage_error("-o '" + path + "': a " + name_of(*format) + " output needs a frame pattern such as frames/frame_%04d" +
                      files::text_of(files::path_of(path).extension()) +
                      " (one file per frame); only .glb/.gltf hold a whole animation");
  return spec;
}

std::vector<std::string> output_paths(const output_spec& spec) {
  if (!spec.pattern) return {spec.path};
  std::vector<std::string> paths;
  for (long k = spec.first; k <= spec.last; ++k) paths.push_back(spec.pattern->path(k + spec.start_number));
  return paths;
}

bool writes_start_document(const std::vector<part>& parts, const scene_data& start, const output_spec& spec) {
  bool document = !spec.pattern && parts.size() > 1 && !start.nodes.empty();
  for (const part& p : parts) document = document && p.node >= 0;
  return document;
}

void write_frames(const motion_plan& plan, const scene_data& start, const std::string& start_path, const output_spec& spec,
                  output_set& outputs, const write_events& events) {
  if (writes_start_document(plan.parts(), start, spec))
    write_scene_animation(plan, start, start_path, spec, outputs, events);
  else if (!spec.pattern)
    write_animation(plan, start.geometry, spec, outputs, events);
  else
    sequence_writer(plan, start.geometry, start_path, spec, outputs, events).run();
}

}  // namespace posetween::scene
