#pragma once
// The motion plan of meshes already in memory, for front ends that hold
// meshes rather than files (Python, Blender, Grasshopper, the C ABI).
//
// Takes START's mesh (vertices, faces, normals if any) and parts, and every
// key pose's vertices in START's vertex order. Fits every part at every key
// (Horn's least squares), gathers parts that move together into rigid
// bodies, and builds one path per body, exactly as a job does: the same
// frames, the same residual carried from key to key (a key's frame is that
// key's own vertices), the same errors.
//
//   posetween::scene::motion_settings how;
//   how.frames = 48;
//   posetween::scene::plan p(start_mesh, {}, {start_vertices, end_vertices}, how);
//   p.positions(12.5, out_xyz);          // any frame time, whole or not
//   posetween::rigidd x = p.body_pose(0, 12.5);

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <posetween/fit.hpp>
#include <posetween/scene/errors.hpp>
#include <posetween/scene/matching.hpp>
#include <posetween/scene/motion.hpp>
#include <posetween/scene/report.hpp>
#include <posetween/scene/types.hpp>

namespace posetween::scene {

class plan {
 public:
  /// `parts`: START's parts (each a set of vertices and faces); empty: the
  /// whole mesh as one part. `keys`: every key's vertex positions in
  /// START's order, key 0 first (usually START's own); at least two.
  /// `names`: what messages call each key (default "pose 0", "pose 1", ...).
  /// Throws usage_error for settings that cannot work, io_error for keys
  /// whose vertex counts differ, run_error for a key that is not a rigid
  /// motion of START within the tolerance (naming the part) or a path
  /// that cannot be built. Warnings (barely determined rotations) go to
  /// warnings().
  plan(mesh start, std::vector<part> parts, std::vector<std::vector<vec3d>> keys, const motion_settings& settings,
       std::vector<std::string> names = {});
  /// The plan of scenes already in memory (START first), their parts and
  /// vertices paired as a job pairs files' (--parts, --match-parts,
  /// --match, --symmetry, with auto's fallbacks; `names` stand for the
  /// file names in messages). What the matching says (the rule auto
  /// chose, welds) goes to `notes`, if given; warnings to warnings().
  /// Throws as the constructor does, and io_error for scenes whose parts
  /// or vertices cannot be paired.
  static plan from_scenes(std::vector<scene_data> scenes, const std::vector<std::string>& names,
                          const motion_settings& settings, const matching_settings& matching,
                          std::vector<std::string>* notes = nullptr);
  ~plan();
  plan(plan&&) noexcept;
  plan& operator=(plan&&) noexcept;

  std::size_t vertex_count() const;
  std::size_t key_count() const;
  long frames() const;
  /// The frame of key j.
  long key_frame(std::size_t j) const;

  /// Every vertex at frame time t (0 to frames() - 1, whole or not) into
  /// `xyz` (3 vertex_count() doubles); `normals`, if not null, gets the
  /// normals (3 vertex_count() doubles; START must have normals).
  void positions(double t, double* xyz, double* normals = nullptr) const;

  std::size_t body_count() const;
  /// Body b's motion at frame time t: START's coordinates to the world.
  posetween::rigidd body_pose(std::size_t b, double t) const;
  /// Body b's pivot (in START's coordinates) and its START vertices.
  vec3d body_pivot(std::size_t b) const;
  const std::vector<std::uint32_t>& body_vertices(std::size_t b) const;
  /// The body that part p moves with, and part p's own fit at key j.
  std::size_t body_of(std::size_t p) const;
  std::size_t part_count() const;
  const posetween::fit_result<double>& part_fit(std::size_t p, std::size_t j) const;

  /// The figures a job reports (worst rms, tolerance, diagonal, ...), and
  /// each part's and key's records.
  fit_figures figures() const;
  std::vector<part_record> parts() const;
  std::vector<key_record> keys() const;
  const std::vector<std::string>& warnings() const;
  /// What --schedule did (motion_settings::schedule); nothing for together.
  const std::optional<schedule_record>& schedule() const;

 private:
  struct impl;
  std::unique_ptr<impl> impl_;
};

}  // namespace posetween::scene
