/* posetween's C ABI: the rigid fit, pose interpolation and the assignment's
 * component (START's vertices moved to t) for any language with a C FFI:
 * C#/Unity (P/Invoke, bindings/csharp/Posetween.cs), Grasshopper C#
 * components, Rust, Julia, Python's ctypes.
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
 * Thread-safe: no shared state but the per-thread last error.
 */
#ifndef POSETWEEN_C_H
#define POSETWEEN_C_H

#include <stddef.h>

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
  PT_INTERNAL = 10           /* an unexpected failure (out of memory, ...); see pt_last_error */
};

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
