/* The C ABI from C (compiled as C99, not C++): known answers, hard cases
 * and every refusal. Prints "N passed, N failed"; exits non-zero on a
 * failure. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <posetween_c.h>

static int passed = 0, failed = 0;
#define CHECK(cond)                                                   \
  do {                                                                \
    if (cond) {                                                       \
      ++passed;                                                       \
    } else {                                                          \
      ++failed;                                                       \
      fprintf(stderr, "%s:%d: failed: %s\n", __FILE__, __LINE__, #cond); \
    }                                                                 \
  } while (0)

/* x -> R x + t with R a rotation of `angle` about the unit axis (ax, ay, az) (Rodrigues). */
static void make_pose(double angle, double ax, double ay, double az, const double t[3], double m[16]) {
  const double c = cos(angle), s = sin(angle), k = 1 - c;
  const double r[9] = {c + ax * ax * k,      ax * ay * k - az * s, ax * az * k + ay * s,
                       ay * ax * k + az * s, c + ay * ay * k,      ay * az * k - ax * s,
                       az * ax * k - ay * s, az * ay * k + ax * s, c + az * az * k};
  int i;
  for (i = 0; i < 3; ++i) {
    m[4 * i] = r[3 * i], m[4 * i + 1] = r[3 * i + 1], m[4 * i + 2] = r[3 * i + 2], m[4 * i + 3] = t[i];
  }
  m[12] = m[13] = m[14] = 0, m[15] = 1;
}

static void apply(const double m[16], const double* p, double* q, size_t n) {
  size_t i;
  for (i = 0; i < n; ++i) {
    const double x = p[3 * i], y = p[3 * i + 1], z = p[3 * i + 2];
    q[3 * i] = m[0] * x + m[1] * y + m[2] * z + m[3];
    q[3 * i + 1] = m[4] * x + m[5] * y + m[6] * z + m[7];
    q[3 * i + 2] = m[8] * x + m[9] * y + m[10] * z + m[11];
  }
}

static double max_diff(const double* a, const double* b, size_t n) {
  double d = 0;
  size_t i;
  for (i = 0; i < n; ++i) d = fmax(d, fabs(a[i] - b[i]));
  return d;
}

/* fit_rigid: a tetrahedron moved, in double and float; angle pi, 3 points
 * (flat), far from the origin; collinear (degenerate); refusals. */
static void test_fit(const double a[12], const double b[12], const double x[16]) {
  double m[16], rms = -1, mx = -1;
  float af[12], bf[12];
  int i;
  CHECK(strcmp(pt_version(), "") != 0 && strchr(pt_version(), '.') != NULL);
  CHECK(pt_fit_rigid_d(a, b, 4, m, &rms, &mx) == PT_OK);
  CHECK(max_diff(m, x, 16) < 1e-12 && rms < 1e-12 && mx >= rms);
  for (i = 0; i < 12; ++i) af[i] = (float)a[i], bf[i] = (float)b[i];
  CHECK(pt_fit_rigid_f(af, bf, 4, m, NULL, NULL) == PT_OK && max_diff(m, x, 16) < 1e-5);
  {
    double p3[9] = {1e6, 1e6, 1e6, 1e6 + 1, 1e6, 1e6, 1e6, 1e6 + 2, 1e6}, q3[9], pi_pose[16];
    const double far[3] = {1e6, 0, 0};
    make_pose(3.141592653589793, 0, 0, 1, far, pi_pose);
    apply(pi_pose, p3, q3, 3);
    CHECK(pt_fit_rigid_d(p3, q3, 3, m, &rms, NULL) == PT_OK && max_diff(m, pi_pose, 16) < 1e-7);
  }
  {
    double line[9] = {0, 0, 0, 1, 1, 1, 2, 2, 2}, moved[9];
    for (i = 0; i < 9; ++i) moved[i] = line[i] + 1;
    CHECK(pt_fit_rigid_d(line, moved, 3, m, &rms, NULL) == PT_DEGENERATE && rms < 1e-12 && fabs(m[3] - 1) < 1e-12);
  }
  CHECK(pt_fit_rigid_d(NULL, b, 4, m, NULL, NULL) == PT_NULL_POINTER);
  CHECK(pt_fit_rigid_d(a, b, 4, NULL, NULL, NULL) == PT_NULL_POINTER);
  CHECK(pt_fit_rigid_d(a, b, 0, m, NULL, NULL) == PT_TOO_FEW_POINTS);
  {
    double bad[12];
    memcpy(bad, b, sizeof bad);
    bad[4] = NAN;
    CHECK(pt_fit_rigid_d(a, bad, 4, m, NULL, NULL) == PT_NON_FINITE);
    CHECK(strlen(pt_status_string(PT_NON_FINITE)) > 10 && strlen(pt_last_error()) > 0);
  }
}

/* interpolate: the ends, the middle (decoupled about the origin), screw,
 * refusals. */
static void test_interpolate(const double a[12], const double b[12], const double pose[16]) {
  double x[16], id[16], half[16], s0[16], s1[16], out[12], twice[12], pivot[3] = {0, 0, 0};
  const double zero[3] = {0, 0, 0};
  memcpy(x, pose, sizeof x);
  make_pose(0, 1, 0, 0, zero, id);
  CHECK(pt_interpolate(id, x, 0, 0, pivot, s0) == PT_OK && max_diff(s0, id, 16) < 1e-15);
  CHECK(pt_interpolate(id, x, 1, 1, NULL, s1) == PT_OK && max_diff(s1, x, 16) < 1e-12);
  CHECK(pt_interpolate(id, x, 0.5, 0, pivot, half) == PT_OK);
  CHECK(fabs(half[3] - 2) < 1e-12 && fabs(half[7] + 2.5) < 1e-12 && fabs(half[11] - 3) < 1e-12);
  CHECK(pt_interpolate(id, x, 0.5, 1, NULL, half) == PT_OK);
  apply(half, a, out, 4);
  apply(half, out, twice, 4);
  CHECK(max_diff(twice, b, 12) < 1e-12); /* half a screw, twice, is the screw */
  x[0] *= 2;
  CHECK(pt_interpolate(id, x, 0.5, 0, NULL, half) == PT_NOT_A_RIGID_MATRIX);
  x[0] /= 2;
  CHECK(pt_interpolate(id, x, 0.5, 7, NULL, half) == PT_BAD_MOTION);
  CHECK(pt_interpolate(NULL, x, 0.5, 0, NULL, half) == PT_NULL_POINTER);
}

/* the assignment's component: t = 0 is START, t = 1 is END, exactly; the
 * centroid half way at t = 0.5; refusals. */
static void test_tween_vertices(const double a[12], const double end[12]) {
  double b[12], out[12];
  float af[12], bf[12], outf[12];
  int i;
  memcpy(b, end, sizeof b);
  for (i = 0; i < 12; ++i) af[i] = (float)a[i], bf[i] = (float)b[i];
  CHECK(pt_tween_vertices_d(a, b, 4, 0, 1e-4, out) == PT_OK && max_diff(out, a, 12) == 0);
  CHECK(pt_tween_vertices_d(a, b, 4, 1, 1e-4, out) == PT_OK && max_diff(out, b, 12) == 0);
  CHECK(pt_tween_vertices_d(a, b, 4, 0.5, 1e-4, out) == PT_OK);
  {
    /* decoupled about the centroid: the centroid moves half way */
    double c0[3] = {0, 0, 0}, c1[3] = {0, 0, 0}, cm[3] = {0, 0, 0};
    int k;
    for (i = 0; i < 4; ++i)
      for (k = 0; k < 3; ++k) c0[k] += a[3 * i + k] / 4, c1[k] += b[3 * i + k] / 4, cm[k] += out[3 * i + k] / 4;
    CHECK(fabs(cm[0] - (c0[0] + c1[0]) / 2) < 1e-12 && fabs(cm[2] - (c0[2] + c1[2]) / 2) < 1e-12);
  }
  CHECK(pt_tween_vertices_f(af, bf, 4, 1, 1e-4, outf) == PT_OK && memcmp(outf, bf, sizeof bf) == 0);
  CHECK(pt_tween_vertices_d(a, b, 4, 1.5, 1e-4, out) == PT_T_OUT_OF_RANGE);
  CHECK(pt_tween_vertices_d(a, b, 4, -0.1, 1e-4, out) == PT_T_OUT_OF_RANGE);
  CHECK(pt_tween_vertices_d(a, b, 4, NAN, 1e-4, out) == PT_T_OUT_OF_RANGE);
  CHECK(pt_tween_vertices_d(a, b, 4, 0.5, -1, out) == PT_BAD_TOLERANCE);
  CHECK(pt_tween_vertices_d(a, b, 0, 0.5, 1e-4, out) == PT_TOO_FEW_POINTS);
  CHECK(pt_tween_vertices_d(a, NULL, 4, 0.5, 1e-4, out) == PT_NULL_POINTER);
  b[0] += 0.5; /* END is no longer START moved */
  CHECK(pt_tween_vertices_d(a, b, 4, 0.5, 1e-4, out) == PT_NOT_RIGID);
  CHECK(strstr(pt_last_error(), "not a rigid motion") != NULL && strstr(pt_last_error(), "rms") != NULL);
  b[1] = INFINITY;
  CHECK(pt_tween_vertices_d(a, b, 4, 0.5, 1e-4, out) == PT_NON_FINITE);
}

int main(void) {
  /* a tetrahedron, 4 points far from symmetric, and its image under x */
  const double a[12] = {0, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0, 3}, t[3] = {4, -5, 6};
  double b[12], x[16];
  make_pose(2.0, 0.6, 0.0, 0.8, t, x);
  apply(x, a, b, 4);
  test_fit(a, b, x);
  test_interpolate(a, b, x);
  test_tween_vertices(a, b);
  printf("%d passed, %d failed\n", passed, failed);
  return failed == 0 ? 0 : 1;
}
