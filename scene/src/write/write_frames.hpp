#pragma once
// Writing, the last stage: the plan's frames as files.
//
// Takes: the motion plan, START's mesh (the topology and attributes every
// frame keeps) and what -o asked for. Gives: a sequence of mesh files (one
// per frame, written in parallel, each worker with its own buffers) or one
// animated glTF (the mesh once about the pivot, one node keyed per frame,
// morph targets for the residuals), all through an output_set, so that the
// files appear together on commit or not at all. Refuses -o values that
// cannot work (usage_error) and reports write failures as io_error naming
// the file; an interrupt stops it with a run_error and nothing written.

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "write/encode_mesh.hpp"
#include "common/formats.hpp"
#include "plan/motion_plan.hpp"
#include "write/output_files.hpp"

namespace posetween::scene {

/// What -o and its companions ask for.
struct output_spec {
  std::string path;                      ///< -o as given
  mesh_format format = mesh_format::obj;
  std::optional<frame_pattern> pattern;  ///< nothing: one animated glTF
  /// -o anim.html: the animated GLB (format glb) inside the viewer's page
  /// (posetween/scene/viewer.hpp), byte for byte what -o anim.glb writes.
  bool page = false;
  long frames = 0;                       ///< N of the job, for the page's t
  long first = 0, last = 0;              ///< the frame range, both included
  long start_number = 0;
  double fps = 24;
  number_format numbers;
  unsigned threads = 0;  ///< 0: one per core
  /// OBJ frames of an OBJ START keep START's own lines (materials,
  /// objects, groups) when it has any; off: plain frames, as one body.
  bool keep_obj_lines = true;
};

/// What the writers ask of their caller while they write: whether to stop
/// (polled between frames, possibly from the writer threads), and where
/// progress goes (from the calling thread, every 20 ms); both optional.
struct write_events {
  std::function<bool()> stop;
  std::function<void(long done, long total)> progress;
};

/// The spec of `-o path`; throws usage_error for an unsupported extension,
/// a malformed pattern, a mesh format without a pattern, or a page (.html)
/// with one.
output_spec make_output_spec(const std::string& path);

/// The final paths, in frame order (one path for an animated glTF).
std::vector<std::string> output_paths(const output_spec& spec);

/// Whether the animated glTF of `spec` is START's own document plus the
/// animation: for a glTF START of several parts, each a node.
bool writes_start_document(const std::vector<part>& parts, const scene_data& start, const output_spec& spec);

/// Writes every output of `spec` into `outputs` (not yet committed).
/// An animated glTF of a glTF scene of several parts is START's own
/// document plus the animation (encode_gltf_scene.hpp); any other is built
/// afresh, one node per rigid body (encode_gltf.hpp). A page holds that
/// glTF's GLB as base64, streamed into it as it is made.
void write_frames(const motion_plan& plan, const scene_data& start, const std::string& start_path, const output_spec& spec,
                  output_set& outputs, const write_events& events);
/// The same, stopped by a flag.
inline void write_frames(const motion_plan& plan, const scene_data& start, const std::string& start_path,
                         const output_spec& spec, output_set& outputs, const std::atomic<bool>& interrupted) {
  write_frames(plan, start, start_path, spec, outputs, write_events{[&interrupted] { return interrupted.load(); }, {}});
}

}  // namespace posetween::scene
