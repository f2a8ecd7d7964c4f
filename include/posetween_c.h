/* posetween's C ABI: the whole engine for any language with a C FFI, and
 * the one binary boundary of the project: the Python package (ctypes), the
 * Blender add-on and the Grasshopper component on it, C#/Unity (P/Invoke,
 * bindings/csharp/Posetween.cs), Rust, Julia.
 *
 *   the maths      pt_fit, pt_fit_batch, pt_slerp, pt_interpolate_at, pt_path_*
 *   matching       pt_match_* (vertices of one shape listed in another order)
 *   scenes         pt_scene_read (a file into arrays), pt_scene_new (arrays in)
 *   the plan       pt_plan_new, pt_plan_from_poses, pt_plan_* (positions and
 *                  poses at any frame time, the report)
 *   the job        pt_job_run: tween_cli's whole job, its options as text
 *   the viewer     pt_viewer_page (the page of -o anim.html around any GLB)
 *   since ABI 1    pt_fit_rigid_d/_f, pt_interpolate, pt_tween_vertices_d/_f
 *
 * Integers are fixed-width or size_t (Windows is LLP64). Strings are UTF-8
 * both ways, file paths included. The library allocates and frees its own
 * objects: opaque handles, each with its pt_*_free (null is accepted); a
 * const char* it returns stays valid until its handle is freed. Options
 * that name a choice ("decoupled", "smooth") are text, parsed by the same
 * code as tween_cli's, so every front end gets tween_cli's messages.
 * Check pt_abi_version() == PT_ABI_VERSION when loading the library.
 *
 * Conventions: 4x4 matrices are 16 doubles, row-major (RhinoCommon's
 * M00..M33, Unity's Matrix4x4 rows): m[4 * row + column], acting on column
 * vectors, m[3], m[7], m[11] the translation, bottom row 0 0 0 1. Points
 * are xyz triples, `count` points in 3 * count numbers. Quaternions never
 * cross the boundary.
 *
 * Every function returns a status: 0 (PT_OK) or a code whose message
 * pt_status_string gives; pt_last_error gives the detailed message of the
 * last failure in the calling thread (the figures, e.g. the rms and the
 * tolerance). Null pointers, counts of 0 and non-finite values return a
 * status; no C++ exception crosses the boundary; outputs are written only
 * on success (and for PT_DEGENERATE, whose result is usable).
 * Thread-safe: no shared state but the per-thread last error; a handle may
 * be queried from several threads at once (queries do not change it).
 */
#ifndef POSETWEEN_C_H
#define POSETWEEN_C_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#if defined(_WIN32) && defined(PT_BUILDING_LIBRARY)
#  define PT_API __declspec(dllexport)
#elif defined(_WIN32)
#  define PT_API __declspec(dllimport)
#elif defined(__GNUC__)
#  define PT_API __attribute__((visibility("default")))
#else
#  define PT_API
#endif

enum pt_status {
  PT_OK = 0,
  PT_NULL_POINTER = 1,       /* a required pointer is null */
  PT_TOO_FEW_POINTS = 2,     /* count is 0 (a fit needs at least 1 point) */
  PT_NON_FINITE = 3,         /* a NaN or an infinity in the input */
  PT_DEGENERATE = 4,         /* collinear or coincident points: the rotation is undetermined; the
                                smallest rotation that fits was written */
  PT_NOT_RIGID = 5,          /* the poses are not one rigid motion within the tolerance */
  PT_T_OUT_OF_RANGE = 6,     /* t is outside [0, 1] */
  PT_BAD_MOTION = 7,         /* motion is neither 0 (decoupled) nor 1 (screw) */
  PT_NOT_A_RIGID_MATRIX = 8, /* a matrix is not a rotation and a translation (bottom row 0 0 0 1) */
  PT_BAD_TOLERANCE = 9,      /* the tolerance is negative or not a number */
  PT_INTERNAL = 10,          /* an unexpected failure (out of memory, ...); see pt_last_error */
  PT_USAGE = 11,             /* options that cannot work (tween_cli exits 2): an unknown option, a bad value */
  PT_INPUT = 12,             /* a file missing, unreadable or corrupt; poses that cannot be paired; a symmetric shape */
  PT_OUTPUT = 13,            /* an output that cannot be written (nothing is left behind) */
  PT_INTERRUPTED = 14,       /* the cancel flag was raised: the work stopped, nothing written */
  PT_BAD_ARGUMENT = 15       /* an argument out of range (an index past the end, a zero quaternion, ...); the
                                message names it */
};

/* The version of this header's ABI; pt_abi_version() gives the library's. */
#define PT_ABI_VERSION 2
PT_API uint32_t pt_abi_version(void);

/* The least-squares rigid transform from `from` to `to` (Horn's method over
 * all points; sums in double). out_rms and out_max_error may be null. */
PT_API int pt_fit_rigid_d(const double* from_xyz, const double* to_xyz, size_t count, double out_matrix[16],
                          double* out_rms, double* out_max_error);
PT_API int pt_fit_rigid_f(const float* from_xyz, const float* to_xyz, size_t count, double out_matrix[16],
                          double* out_rms, double* out_max_error);

/* The pose between a (t = 0) and b (t = 1): motion 0 decoupled (the
 * rotation slerped about `pivot`, which moves on a straight line; pivot may
 * be null for the origin), 1 screw (the SE(3) geodesic). t may lie outside
 * [0, 1] (extrapolation). */
PT_API int pt_interpolate(const double a[16], const double b[16], double t, int motion, const double pivot[3],
                          double out_matrix[16]);

/* The assignment's component in one call: START's vertices moved to t in
 * [0, 1] (decoupled about START's centroid), as tween_cli moves them (the
 * fit's residual blended in, so that t = 1 gives END's vertices exactly).
 * tolerance: the largest rms of the fit, relative to START's bounding-box
 * diagonal (tween_cli's --tolerance; 1e-4 is its default). out_xyz may be
 * start_xyz. */
PT_API int pt_tween_vertices_d(const double* start_xyz, const double* end_xyz, size_t count, double t,
                               double tolerance, double* out_xyz);
PT_API int pt_tween_vertices_f(const float* start_xyz, const float* end_xyz, size_t count, double t,
                               double tolerance, float* out_xyz);

/* ---- The maths --------------------------------------------------------- */

enum pt_dtype { PT_FLOAT64 = 0, PT_FLOAT32 = 1 };

/* A fit and its diagnostics (fit.hpp's fit_result). 224 bytes, no padding. */
typedef struct pt_fit_result {
  double matrix[16];     /* row-major; the upper 3x3 is scale * rotation */
  double quaternion[4];  /* the rotation, x y z w, w >= 0 */
  double translation[3];
  double scale;          /* 1 unless with_scale */
  double rms;            /* of the moved source against the target, in their units */
  double max_error;
  double uniqueness;     /* 0 when the rotation is not unique; small when barely determined */
  int32_t rank;          /* 0 (points coincide), 1 (collinear), 2 (flat) or 3 */
  int32_t status;        /* PT_OK, PT_DEGENERATE (rank < 2: the smallest rotation that fits), PT_NON_FINITE or
                            PT_TOO_FEW_POINTS (pt_fit_batch's failed sets; their other fields are 0) */
} pt_fit_result;

/* The least-squares rigid (with_scale: similarity) transform from source to
 * target, Horn's closed form, sums in double. dtype: PT_FLOAT64 or
 * PT_FLOAT32, for both arrays. Strides: numbers from one point to the next
 * (0 means 3). weights: count non-negative numbers (in double) or null.
 * Returns PT_OK or PT_DEGENERATE (out written), else a failure (out not
 * written): PT_NON_FINITE names the array and the point. */
PT_API int pt_fit(const void* source, const void* target, size_t count, size_t source_stride, size_t target_stride,
                  int32_t dtype, const double* weights, int32_t with_scale, pt_fit_result* out);
/* batch fits of count points each, set b at source + 3 * count * b (packed).
 * weights: batch * count numbers, or null. Each out[b].status says how set
 * b went; returns PT_OK when the arguments are good (every set written). */
PT_API int pt_fit_batch(const void* source, const void* target, size_t batch, size_t count, int32_t dtype,
                        const double* weights, int32_t with_scale, pt_fit_result* out);

/* Slerp of unit quaternions (x y z w, normalised here) the short way round,
 * at n times: 4 n numbers into out. */
PT_API int pt_slerp(const double q0[4], const double q1[4], const double* t, size_t n, double* out);
/* pt_interpolate at n times (16 n numbers into out), the motion as text:
 * "decoupled" or "screw". pivot may be null (the origin). */
PT_API int pt_interpolate_at(const double a[16], const double b[16], const double* t, size_t n, const char* motion,
                             const double pivot[3], double* out);

/* A path through k >= 2 key poses (16 k numbers, row-major) at strictly
 * increasing times. interp "linear" or "smooth"; ease as tween_cli's --ease;
 * turns: k - 1 integers or null; pivot (3) may be null; end_condition
 * "chord" or "natural"; motion "decoupled" or "screw" (linear only). Any
 * text may be null for its default. */
typedef struct pt_path pt_path;
PT_API int pt_path_new(const double* keys, size_t k, const double* times, const char* interp, const char* ease,
                       const int64_t* turns, size_t turn_count, const double pivot[3], const char* end_condition,
                       const char* motion, pt_path** out);
enum pt_path_quantity { PT_PATH_POSE = 0, PT_PATH_ANGULAR_VELOCITY = 1, PT_PATH_PIVOT_VELOCITY = 2 };
/* At n times (clamped to the key times): 16 n numbers for PT_PATH_POSE, 3 n
 * for the velocities (world frame, per unit of time). */
PT_API int pt_path_eval(const pt_path* path, int32_t quantity, const double* t, size_t n, double* out);
PT_API void pt_path_free(pt_path* path);

/* ---- Matching ----------------------------------------------------------- */

/* The vertex correspondence of two poses of one shape listed in different
 * orders (tween_cli's --match geometry): source n points, target m points
 * (m may differ: both are welded first). tolerance relative to source's
 * bounding-box diagonal (negative: 1e-4); symmetry "error" or "smallest"
 * (null: error). A failure to match is PT_INPUT with tween_cli's message. */
typedef struct pt_match pt_match;
typedef struct pt_match_info {
  double transform[16];  /* source -> target over every pair */
  double rms, max_error;
  uint64_t symmetries;   /* proper rigid motions that fit (1: unique) */
  int32_t has_order;     /* 0: the vertex sets differ even after welding (registered by surface) */
  int32_t reserved;
} pt_match_info;
PT_API int pt_match_new(const double* source, size_t n, const double* target, size_t m, double tolerance,
                        const char* symmetry, pt_match** out);
PT_API int pt_match_get(const pt_match* match, pt_match_info* info);
/* order: n indices (target[order[i]] is source[i]'s partner), when has_order. */
PT_API int pt_match_order(const pt_match* match, int64_t* order);
/* positions: 3 n numbers, the target in source's order. */
PT_API int pt_match_positions(const pt_match* match, double* positions);
/* {"warnings": [...], "notes": [...]} */
PT_API const char* pt_match_json(const pt_match* match);
PT_API void pt_match_free(pt_match* match);

/* ---- Scenes ------------------------------------------------------------- */

/* A scene: vertices, faces (face f's face_sizes[f] corners follow one
 * another in face_indices), normals and texture coordinates (per vertex, or
 * none), and parts (what moves on its own), each with a name, its vertices,
 * its faces and its parent part (-1: none). */
typedef struct pt_scene pt_scene;
typedef struct pt_scene_sizes {
  uint64_t vertices, faces, corners, normals, texcoords, parts;
} pt_scene_sizes;
/* One pose file as tween_cli reads it (OBJ, OFF, PLY, STL, glTF, GLB).
 * PT_INPUT names the file and the reason. */
PT_API int pt_scene_read(const char* path, pt_scene** out);
/* A scene from arrays: v vertices; f faces (face_sizes, face_indices: their
 * corners; both may be null for f = 0). Parts are added with
 * pt_scene_add_part; a scene without parts is one part, named name. */
PT_API int pt_scene_new(const double* vertices, size_t v, const uint32_t* face_sizes, size_t f,
                        const uint32_t* face_indices, size_t corners, const char* name, pt_scene** out);
PT_API int pt_scene_add_part(pt_scene* scene, const char* name, const uint32_t* vertices, size_t nv,
                             const uint32_t* faces, size_t nf, int64_t parent);
PT_API int pt_scene_get_sizes(const pt_scene* scene, pt_scene_sizes* sizes);
/* The arrays, into the caller's buffers of pt_scene_get_sizes' sizes; any may
 * be null to skip it: 3 vertices doubles, faces and corners uint32, 3 normals
 * doubles, 2 texcoords doubles. */
PT_API int pt_scene_get_arrays(const pt_scene* scene, double* vertices, uint32_t* face_sizes, uint32_t* face_indices,
                               double* normals, double* texcoords);
/* Part i: its name (valid while the scene lives), counts and parent. */
PT_API int pt_scene_get_part(const pt_scene* scene, size_t i, const char** name, uint64_t* vertex_count,
                             uint64_t* face_count, int64_t* parent);
PT_API int pt_scene_get_part_indices(const pt_scene* scene, size_t i, uint32_t* vertices, uint32_t* faces);
/* {"warnings": [...]}: what the reader fixed up. */
PT_API const char* pt_scene_json(const pt_scene* scene);
PT_API void pt_scene_free(pt_scene* scene);

/* ---- Cancelling and messages -------------------------------------------- */

typedef struct pt_cancel pt_cancel;
/* A flag that long calls poll between stages and frames: pt_cancel_set from
 * any thread stops them with PT_INTERRUPTED and nothing written. */
PT_API int pt_cancel_new(pt_cancel** out);
PT_API void pt_cancel_set(pt_cancel* cancel);
PT_API void pt_cancel_free(pt_cancel* cancel);

/* What a long call tells its caller, from the thread that runs it; every
 * member may be null. The text is valid during the call only. */
typedef struct pt_events {
  void (*info)(void* user, const char* text);     /* what was done, one line, no newline */
  void (*warning)(void* user, const char* text);  /* something the user should know */
  void (*progress)(void* user, int64_t done, int64_t total);  /* frames written (every ~20 ms) */
  void* user;
} pt_events;

/* Text the library made (a report, a page): bytes and their size; the data
 * ends with a NUL that the size does not count. */
typedef struct pt_text pt_text;
PT_API const char* pt_text_data(const pt_text* text);
PT_API size_t pt_text_size(const pt_text* text);
PT_API void pt_text_free(pt_text* text);

/* ---- The plan ----------------------------------------------------------- */

/* The motion through k key scenes of parts (START first), paired as
 * tween_cli pairs files. names: k texts for messages, or null ("scenes[0]",
 * ...). options: tween_cli's motion and matching options as text, e.g.
 * {"--frames", "48", "--interp", "smooth", "--match-parts", "nearest"}
 * (--frames defaults to 2). A plan is made in one step: it polls no cancel
 * flag (a front end that must stay responsive runs it on a thread). */
typedef struct pt_plan pt_plan;
PT_API int pt_plan_new(const pt_scene* const* scenes, size_t k, const char* const* names, const char* const* options,
                       size_t option_count, pt_plan** out);
/* The motion through k poses of one mesh (poses[j]: 3 counts[j] doubles,
 * the same vertices in the same order: the counts must agree). labels:
 * counts[0] integers, each label a rigid part, or null (one part). names,
 * options as pt_plan_new's (matching options do not apply). */
PT_API int pt_plan_from_poses(const double* const* poses, const size_t* counts, size_t k, const int64_t* labels,
                              const char* const* names, const char* const* options, size_t option_count,
                              pt_plan** out);
typedef struct pt_plan_info {
  uint64_t vertices, bodies, parts, keys;
  int64_t frames;
  double rms;        /* the worst rms of any part's fit at any key */
  double tolerance;  /* absolute: the relative tolerance times START's diagonal */
} pt_plan_info;
PT_API int pt_plan_get_info(const pt_plan* plan, pt_plan_info* info);
/* Every vertex (3 v doubles) at frame time t (0 to frames - 1, whole or
 * not; a key's frame gives its own vertices). */
PT_API int pt_plan_positions(const pt_plan* plan, double t, double* xyz);
/* n frame times into n consecutive blocks of 3 v doubles; cancel may be null. */
PT_API int pt_plan_positions_at(const pt_plan* plan, const double* t, size_t n, pt_cancel* cancel, double* xyz);
/* Body b's motion at frame time t (START's coordinates to the world). */
PT_API int pt_plan_body_pose(const pt_plan* plan, size_t body, double t, double out_matrix[16]);
/* parts integers: the body of each part; keys integers: the frame of each key. */
PT_API int pt_plan_part_bodies(const pt_plan* plan, int64_t* bodies);
PT_API int pt_plan_key_frames(const pt_plan* plan, int64_t* frames);
/* {"warnings": [...], "notes": [...], "part_names": [...], "rms": ..., ...} */
PT_API const char* pt_plan_json(const pt_plan* plan);
PT_API void pt_plan_free(pt_plan* plan);

/* ---- The job ------------------------------------------------------------ */

/* tween_cli's whole job: args are its arguments without the program's name
 * ({"start.obj", "end.obj", "-n", "30", "-o", "f_%04d.obj", ...}; --json
 * and -q change nothing here). Messages go to events (none to the console);
 * report (may be null) gets the report tween_cli --json prints, also for a
 * failed run (its "error"). Returns PT_OK, PT_USAGE, PT_INPUT, PT_OUTPUT,
 * PT_NOT_RIGID or PT_INTERRUPTED, with tween_cli's message; a failed run
 * leaves no output and never overwrites an input. */
PT_API int pt_job_run(const char* const* args, size_t arg_count, const pt_events* events, pt_cancel* cancel,
                      pt_text** report);

/* The page tween_cli -o anim.html writes, around any GLB (size bytes):
 * title, and the job's frames (0: from the GLB's animation), frame range and
 * fps (0: from the GLB), keys (key_count frames, may be null). */
PT_API int pt_viewer_page(const uint8_t* glb, size_t size, const char* title, int64_t frames, int64_t first,
                          int64_t last, double fps, const int64_t* keys, size_t key_count, pt_text** page);

/* ---- Statuses ---------------------------------------------------------- */

/* The message of a status ("ok" for 0), never null. */
PT_API const char* pt_status_string(int status);
/* The detailed message of the calling thread's last failure ("" if none). */
PT_API const char* pt_last_error(void);
/* "major.minor.patch". */
PT_API const char* pt_version(void);

#ifdef __cplusplus
}
#endif

#endif /* POSETWEEN_C_H */
