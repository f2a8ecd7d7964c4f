/* The C ABI's whole engine from C (C99): the fit and the batched fit,
 * slerp, interpolate, paths, matching, scenes, the plan, the job and the
 * viewer page, each against known answers and every refusal it has (a
 * status, a message naming the argument, nothing written). Run under ASan
 * and LeakSanitizer by scripts/test.sh: every handle is freed.
 *   c_abi_engine_test DATA_DIR WORK_DIR
 * Prints "N passed, N failed"; exits non-zero on a failure. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <posetween_c.h>

static int passed = 0, failed = 0;
#define CHECK(cond)                                                                                   \
  do {                                                                                                \
    if (cond) {                                                                                       \
      ++passed;                                                                                       \
    } else {                                                                                          \
      ++failed;                                                                                       \
      fprintf(stderr, "%s:%d: failed: %s (last error: %s)\n", __FILE__, __LINE__, #cond, pt_last_error()); \
    }                                                                                                 \
  } while (0)
#define SAYS(text) (strstr(pt_last_error(), text) != NULL)

static void make_pose(double angle, double ax, double ay, double az, const double t[3], double m[16]) {
  const double c = cos(angle), s = sin(angle), k = 1 - c;
  const double r[9] = {c + ax * ax * k,      ax * ay * k - az * s, ax * az * k + ay * s,
                       ay * ax * k + az * s, c + ay * ay * k,      ay * az * k - ax * s,
                       az * ax * k - ay * s, az * ay * k + ax * s, c + az * az * k};
  int i;
  for (i = 0; i < 3; ++i) m[4 * i] = r[3 * i], m[4 * i + 1] = r[3 * i + 1], m[4 * i + 2] = r[3 * i + 2], m[4 * i + 3] = t[i];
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

static int exists(const char* path) {
  struct stat s;
  return stat(path, &s) == 0;
}

/* Five points with no symmetry, and the pose x that moves them. */
static const double five[15] = {0, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0, 3, 0.3, 0.7, 0.1};

static void test_fit(const double x[16]) {
  double b[15], strided[20], sentinel[16];
  float af[15], bf[15];
  double w[5] = {1, 2, 1, 1, 3};
  pt_fit_result r, rf, rw, s;
  int i;
  apply(x, five, b, 5);
  CHECK(pt_fit(five, b, 5, 0, 0, PT_FLOAT64, NULL, 0, &r) == PT_OK);
  CHECK(max_diff(r.matrix, x, 16) < 1e-12 && r.rms < 1e-12 && r.rank == 3 && r.status == PT_OK && r.scale == 1);
  CHECK(r.quaternion[3] >= 0 && fabs(r.quaternion[0] * r.quaternion[0] + r.quaternion[1] * r.quaternion[1] +
                                     r.quaternion[2] * r.quaternion[2] + r.quaternion[3] * r.quaternion[3] - 1) < 1e-15);
  for (i = 0; i < 5; ++i) /* rows of 4 numbers: stride 4 */
    strided[4 * i] = five[3 * i], strided[4 * i + 1] = five[3 * i + 1], strided[4 * i + 2] = five[3 * i + 2], strided[4 * i + 3] = 99;
  CHECK(pt_fit(strided, b, 5, 4, 3, PT_FLOAT64, NULL, 0, &s) == PT_OK && max_diff(s.matrix, r.matrix, 16) < 1e-15);
  for (i = 0; i < 15; ++i) af[i] = (float)five[i], bf[i] = (float)b[i];
  CHECK(pt_fit(af, bf, 5, 0, 0, PT_FLOAT32, NULL, 0, &rf) == PT_OK && max_diff(rf.matrix, x, 16) < 1e-5);
  CHECK(pt_fit(five, b, 5, 0, 0, PT_FLOAT64, w, 0, &rw) == PT_OK && max_diff(rw.matrix, x, 16) < 1e-12);
  for (i = 0; i < 15; ++i) b[i] = 2 * five[i] + 1; /* scaled by 2 */
  CHECK(pt_fit(five, b, 5, 0, 0, PT_FLOAT64, NULL, 1, &s) == PT_OK && fabs(s.scale - 2) < 1e-12 && s.rms < 1e-12);
  /* refusals: nothing written */
  memset(&s, 0x5a, sizeof s);
  memcpy(sentinel, s.matrix, sizeof sentinel);
  b[4] = NAN;
  CHECK(pt_fit(five, b, 5, 0, 0, PT_FLOAT64, NULL, 0, &s) == PT_NON_FINITE && SAYS("target: point 1 holds a NaN"));
  CHECK(memcmp(sentinel, s.matrix, sizeof sentinel) == 0);
  CHECK(pt_fit(five, b, 0, 0, 0, PT_FLOAT64, NULL, 0, &s) == PT_TOO_FEW_POINTS);
  CHECK(pt_fit(NULL, b, 5, 0, 0, PT_FLOAT64, NULL, 0, &s) == PT_NULL_POINTER && SAYS("source"));
  CHECK(pt_fit(five, five, 5, 0, 0, 7, NULL, 0, &s) == PT_BAD_ARGUMENT && SAYS("dtype"));
  CHECK(pt_fit(five, five, 5, 2, 0, PT_FLOAT64, NULL, 0, &s) == PT_BAD_ARGUMENT && SAYS("stride"));
  w[2] = -1;
  CHECK(pt_fit(five, five, 5, 0, 0, PT_FLOAT64, w, 0, &s) == PT_BAD_ARGUMENT && SAYS("weights: must not be negative"));
  {
    const double none[5] = {0, 0, 0, 0, 0};
    CHECK(pt_fit(five, five, 5, 0, 0, PT_FLOAT64, none, 0, &s) == PT_TOO_FEW_POINTS && SAYS("weights: all are 0"));
  }
  CHECK(memcmp(sentinel, s.matrix, sizeof sentinel) == 0);
  /* a line: degenerate, written, rank 1 */
  {
    const double line[9] = {0, 0, 0, 1, 1, 1, 2, 2, 2}, moved[9] = {1, 0, 0, 2, 1, 1, 3, 2, 2};
    CHECK(pt_fit(line, moved, 3, 0, 0, PT_FLOAT64, NULL, 0, &s) == PT_DEGENERATE && s.rank == 1 && s.status == PT_DEGENERATE);
  }
}

static void test_fit_batch(const double x[16]) {
  double a[45], b[45];
  pt_fit_result out[3], one;
  int i;
  for (i = 0; i < 3; ++i) memcpy(a + 15 * i, five, sizeof five), apply(x, five, b + 15 * i, 5);
  b[15 + 7] = NAN; /* set 1 holds a NaN */
  CHECK(pt_fit_batch(a, b, 3, 5, PT_FLOAT64, NULL, 0, out) == PT_OK);
  CHECK(out[0].status == PT_OK && out[1].status == PT_NON_FINITE && out[2].status == PT_OK);
  CHECK(pt_fit(a, b, 5, 0, 0, PT_FLOAT64, NULL, 0, &one) == PT_OK && memcmp(&one, &out[0], sizeof one) == 0);
  CHECK(memcmp(&out[0], &out[2], sizeof one) == 0);
  CHECK(pt_fit_batch(a, b, 0, 5, PT_FLOAT64, NULL, 0, NULL) == PT_OK); /* nothing to do */
  CHECK(pt_fit_batch(a, b, 3, 0, PT_FLOAT64, NULL, 0, out) == PT_TOO_FEW_POINTS);
  CHECK(pt_fit_batch(a, NULL, 3, 5, PT_FLOAT64, NULL, 0, out) == PT_NULL_POINTER && SAYS("target"));
}

static void test_slerp_and_interpolate(const double x[16]) {
  const double q0[4] = {0, 0, 0, 1}, q1[4] = {0, 0, 1, 0}, zero[4] = {0, 0, 0, 0};
  const double t[3] = {0, 0.5, 1}, bad_t[1] = {NAN}, c[3] = {0.5, 0.5, 0.5};
  double q[12], m[48], legacy[16], id[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  int motion, i;
  CHECK(pt_slerp(q0, q1, t, 3, q) == PT_OK);
  CHECK(max_diff(q, q0, 4) == 0 && max_diff(q + 8, q1, 4) == 0 && fabs(q[6] - sqrt(0.5)) < 1e-15 && fabs(q[7] - sqrt(0.5)) < 1e-15);
  CHECK(pt_slerp(q0, zero, t, 3, q) == PT_BAD_ARGUMENT && SAYS("q1: a zero quaternion"));
  CHECK(pt_slerp(q0, q1, bad_t, 1, q) == PT_NON_FINITE && SAYS("t: holds a NaN"));
  CHECK(pt_slerp(q0, q1, t, 0, NULL) == PT_OK);
  for (motion = 0; motion < 2; ++motion) {
    CHECK(pt_interpolate_at(id, x, t, 3, motion ? "screw" : "decoupled", c, m) == PT_OK);
    for (i = 0; i < 3; ++i) {
      CHECK(pt_interpolate(id, x, t[i], motion, c, legacy) == PT_OK);
      CHECK(memcmp(legacy, m + 16 * i, sizeof legacy) == 0);
    }
  }
  CHECK(pt_interpolate_at(id, x, t, 3, "spiral", c, m) == PT_USAGE && SAYS("--motion: 'spiral' is not decoupled or screw"));
  id[0] = 2;
  CHECK(pt_interpolate_at(id, x, t, 3, NULL, NULL, m) == PT_NOT_A_RIGID_MATRIX && SAYS("a: not a rigid transform"));
}

static void test_path(void) {
  double keys[48], at[48], v[9];
  const double times[3] = {0, 1, 3}, bad_times[3] = {0, 1, 1}, t[3] = {0, 1, 3}, tv[3] = {0.25, 0.5, 0.75};
  const double zero[3] = {0, 0, 0}, t1[3] = {1, 0, 0}, t2[3] = {2, 0, 0};
  const int64_t turns[2] = {0, 1};
  pt_path* p = NULL;
  make_pose(0, 0, 0, 1, zero, keys), make_pose(0.5, 0, 0, 1, t1, keys + 16), make_pose(1.5, 0, 0, 1, t2, keys + 32);
  CHECK(pt_path_new(keys, 3, times, "linear", NULL, NULL, 0, NULL, NULL, NULL, &p) == PT_OK && p != NULL);
  CHECK(pt_path_eval(p, PT_PATH_POSE, t, 3, at) == PT_OK && max_diff(at, keys, 48) < 1e-12);
  CHECK(pt_path_eval(p, PT_PATH_ANGULAR_VELOCITY, tv, 3, v) == PT_OK);
  CHECK(fabs(v[2] - 0.5) < 1e-9 && fabs(v[0]) < 1e-12 && fabs(v[1]) < 1e-12); /* 0.5 rad per unit on segment 0 */
  CHECK(pt_path_eval(p, PT_PATH_PIVOT_VELOCITY, tv, 3, v) == PT_OK && fabs(v[0] - 1) < 1e-9);
  CHECK(pt_path_eval(p, 9, tv, 3, v) == PT_BAD_ARGUMENT && SAYS("quantity"));
  pt_path_free(p);
  p = NULL;
  CHECK(pt_path_new(keys, 3, times, "smooth", "in-out", turns, 2, zero, "natural", "decoupled", &p) == PT_OK);
  CHECK(pt_path_eval(p, PT_PATH_POSE, t, 3, at) == PT_OK && max_diff(at, keys, 32) < 1e-9);
  pt_path_free(p);
  p = NULL;
  CHECK(pt_path_new(keys, 3, bad_times, NULL, NULL, NULL, 0, NULL, NULL, NULL, &p) == PT_BAD_ARGUMENT &&
        SAYS("times_not_increasing") && p == NULL);
  CHECK(pt_path_new(keys, 3, times, "smooth", NULL, NULL, 0, NULL, NULL, "screw", &p) == PT_USAGE && p == NULL);
  CHECK(pt_path_new(keys, 3, times, NULL, "wobbly", NULL, 0, NULL, NULL, NULL, &p) == PT_USAGE && SAYS("--ease"));
  pt_path_free(NULL);
}

static void test_match(const double x[16]) {
  const int64_t perm[5] = {3, 0, 4, 1, 2};
  double moved[15], target[15], positions[15];
  const double square[12] = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  int64_t order[5];
  pt_match_info info;
  pt_match* m = NULL;
  int i;
  apply(x, five, moved, 5);
  for (i = 0; i < 5; ++i) memcpy(target + 3 * perm[i], moved + 3 * i, 3 * sizeof(double)); /* vertex i at perm[i] */
  CHECK(pt_match_new(five, 5, target, 5, -1, NULL, &m) == PT_OK && m != NULL);
  CHECK(pt_match_get(m, &info) == PT_OK && info.has_order == 1 && info.symmetries == 1 && info.rms < 1e-9);
  CHECK(max_diff(info.transform, x, 16) < 1e-9);
  CHECK(pt_match_order(m, order) == PT_OK && memcmp(order, perm, sizeof order) == 0);
  CHECK(pt_match_positions(m, positions) == PT_OK && max_diff(positions, moved, 15) == 0);
  CHECK(strncmp(pt_match_json(m), "{\"warnings\": [", 14) == 0);
  pt_match_free(m);
  m = NULL;
  CHECK(pt_match_new(square, 4, square, 4, -1, "error", &m) == PT_INPUT && SAYS("symmetr") && m == NULL);
  CHECK(pt_match_new(square, 4, square, 4, -1, "sideways", &m) == PT_USAGE && SAYS("--symmetry"));
  CHECK(pt_match_new(five, 5, NULL, 5, -1, NULL, &m) == PT_NULL_POINTER && SAYS("target"));
  pt_match_free(NULL);
}

static void test_scenes(const char* data, const char* work) {
  char start[1024], end[1024], missing[1024];
  pt_scene *s = NULL, *e = NULL, *made = NULL;
  pt_scene_sizes sizes;
  const char* name = NULL;
  uint64_t nv = 0, nf = 0;
  int64_t parent = 7;
  double* v;
  const double tri[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0}, nan_tri[9] = {0, 0, 0, NAN, 0, 0, 0, 1, 0};
  const uint32_t sizes3[1] = {3}, corners[3] = {0, 1, 2}, bad_corners[3] = {0, 1, 3}, part_v[3] = {0, 1, 2};
  snprintf(start, sizeof start, "%s/cube_start.obj", data);
  snprintf(end, sizeof end, "%s/cube_end.obj", data);
  snprintf(missing, sizeof missing, "%s/missing.obj", work);
  CHECK(pt_scene_read(start, &s) == PT_OK && pt_scene_read(end, &e) == PT_OK);
  CHECK(pt_scene_get_sizes(s, &sizes) == PT_OK && sizes.vertices == 24 && sizes.faces == 6 && sizes.corners == 24);
  CHECK(sizes.normals == 24 && sizes.texcoords == 24 && sizes.parts == 1);
  CHECK(pt_scene_get_part(s, 0, &name, &nv, &nf, &parent) == PT_OK && strcmp(name, "cube_start") == 0 && nv == 24 &&
        nf == 6 && parent == -1);
  CHECK(pt_scene_get_part(s, 1, &name, &nv, &nf, &parent) == PT_BAD_ARGUMENT && SAYS("1 is past the 1 parts"));
  v = malloc(3 * 24 * sizeof(double));
  CHECK(pt_scene_get_arrays(s, v, NULL, NULL, NULL, NULL) == PT_OK && v[0] == -0.5 && v[5] == 0.5);
  free(v);
  CHECK(strcmp(pt_scene_json(s), "{\"warnings\": []}") == 0);
  CHECK(pt_scene_read(missing, &made) == PT_INPUT && SAYS(missing) && made == NULL);
  CHECK(pt_scene_read(__FILE__, &made) == PT_INPUT && SAYS(__FILE__) && made == NULL);
  /* the plan of the two read scenes */
  {
    const pt_scene* both[2] = {s, e};
    const char* options[2] = {"--frames", "5"};
    const char* bad[1] = {"--bogus"};
    const char* cubic[1] = {"--interp=cubic"};
    pt_plan* plan = NULL;
    pt_plan_info info;
    double at_end[72], end_v[72], pose[16];
    int64_t keys[2], bodies[1];
    CHECK(pt_plan_new(both, 2, NULL, options, 2, &plan) == PT_OK);
    CHECK(pt_plan_get_info(plan, &info) == PT_OK && info.frames == 5 && info.vertices == 24 && info.bodies == 1 && info.keys == 2);
    CHECK(pt_plan_positions(plan, 4, at_end) == PT_OK && pt_scene_get_arrays(e, end_v, NULL, NULL, NULL, NULL) == PT_OK);
    CHECK(memcmp(at_end, end_v, sizeof end_v) == 0); /* a key's frame is its own vertices */
    CHECK(pt_plan_key_frames(plan, keys) == PT_OK && keys[0] == 0 && keys[1] == 4);
    CHECK(pt_plan_part_bodies(plan, bodies) == PT_OK && bodies[0] == 0);
    CHECK(pt_plan_body_pose(plan, 0, 0, pose) == PT_OK && fabs(pose[0] - 1) < 1e-12 && fabs(pose[15] - 1) == 0);
    CHECK(pt_plan_body_pose(plan, 1, 0, pose) == PT_BAD_ARGUMENT && SAYS("body: 1 is past the 1 bodies"));
    CHECK(pt_plan_positions(plan, NAN, at_end) == PT_NON_FINITE);
    CHECK(strstr(pt_plan_json(plan), "\"part_names\":[\"cube_start\"]") != NULL);
    pt_plan_free(plan);
    plan = NULL;
    CHECK(pt_plan_new(both, 2, NULL, bad, 1, &plan) == PT_USAGE && SAYS("--bogus") && plan == NULL);
    CHECK(pt_plan_new(both, 2, NULL, cubic, 1, &plan) == PT_USAGE && SAYS("--interp: 'cubic'") && plan == NULL);
  }
  pt_scene_free(s), pt_scene_free(e);
  /* a scene from arrays */
  CHECK(pt_scene_new(tri, 3, sizes3, 1, corners, 3, "tri", &made) == PT_OK);
  CHECK(pt_scene_add_part(made, "one", part_v, 3, NULL, 0, -1) == PT_OK);
  CHECK(pt_scene_add_part(made, "two", part_v, 3, NULL, 0, 0) == PT_OK);
  CHECK(pt_scene_get_part(made, 1, &name, &nv, &nf, &parent) == PT_OK && parent == 0 && strcmp(name, "two") == 0);
  CHECK(pt_scene_add_part(made, "three", part_v, 3, NULL, 0, 5) == PT_BAD_ARGUMENT && SAYS("parent 5"));
  pt_scene_free(made);
  made = NULL;
  CHECK(pt_scene_new(tri, 3, sizes3, 1, bad_corners, 3, "tri", &made) == PT_BAD_ARGUMENT &&
        SAYS("tri.face_indices: index 3 is outside 0..2") && made == NULL);
  CHECK(pt_scene_new(nan_tri, 3, NULL, 0, NULL, 0, "tri", &made) == PT_NON_FINITE && SAYS("tri.vertices: point 1") && made == NULL);
  CHECK(pt_scene_new(tri, 3, sizes3, 1, corners, 2, "tri", &made) == PT_BAD_ARGUMENT && SAYS("face_sizes adds up to 3"));
  pt_scene_free(NULL);
}

static void test_plan_from_poses(const double x[16]) {
  double b[15], bent[15], out[30];
  const double* poses[2] = {five, b};
  const double* bent_poses[2] = {five, bent};
  const size_t counts[2] = {5, 5}, short_counts[2] = {5, 4};
  const int64_t labels[5] = {7, 7, 7, 7, 7};
  const char* options[3] = {"--frames=3", "--interp=smooth", "--ease=in-out"};
  const char* names[2] = {"START", "END"};
  const double ts[2] = {0, 2};
  pt_plan* plan = NULL;
  pt_cancel* cancel = NULL;
  apply(x, five, b, 5);
  memcpy(bent, b, sizeof b);
  bent[0] += 0.5;
  CHECK(pt_plan_from_poses(poses, counts, 2, labels, names, options, 3, &plan) == PT_OK);
  CHECK(pt_plan_positions_at(plan, ts, 2, NULL, out) == PT_OK && memcmp(out, five, sizeof five) == 0 &&
        memcmp(out + 15, b, sizeof b) == 0);
  CHECK(strstr(pt_plan_json(plan), "part 7") != NULL);
  CHECK(pt_cancel_new(&cancel) == PT_OK);
  pt_cancel_set(cancel);
  CHECK(pt_plan_positions_at(plan, ts, 2, cancel, out) == PT_INTERRUPTED);
  pt_cancel_free(cancel);
  pt_plan_free(plan);
  plan = NULL;
  CHECK(pt_plan_from_poses(bent_poses, counts, 2, NULL, names, NULL, 0, &plan) == PT_NOT_RIGID &&
        SAYS("not a rigid motion") && SAYS("--tolerance") && plan == NULL);
  CHECK(pt_plan_from_poses(poses, counts, 1, NULL, NULL, NULL, 0, &plan) == PT_USAGE && SAYS("need at least 2 poses"));
  CHECK(pt_plan_from_poses(poses, short_counts, 2, NULL, NULL, NULL, 0, &plan) == PT_INPUT && plan == NULL);
  CHECK(pt_plan_from_poses(poses, counts, 2, NULL, NULL, NULL, 0, NULL) == PT_NULL_POINTER);
}

typedef struct {
  int infos, warnings;
  int64_t done, total;
} heard;
static void on_info(void* user, const char* text) { ((heard*)user)->infos += text[0] != 0; }
static void on_warning(void* user, const char* text) { ((heard*)user)->warnings += text[0] != 0; }
static void on_progress(void* user, int64_t done, int64_t total) { ((heard*)user)->done = done, ((heard*)user)->total = total; }

static void test_job(const char* data, const char* work) {
  char start[1024], end[1024], pattern[1024], frame2[1024], glb[1024], no_out[1024];
  heard h = {0, 0, -1, -1};
  pt_events ev = {on_info, on_warning, on_progress, NULL};
  pt_text* report = NULL;
  pt_cancel* cancel = NULL;
  ev.user = &h;
  snprintf(start, sizeof start, "%s/cube_start.obj", data);
  snprintf(end, sizeof end, "%s/cube_end.obj", data);
  snprintf(pattern, sizeof pattern, "%s/frames/f%%d.obj", work);
  snprintf(frame2, sizeof frame2, "%s/frames/f2.obj", work);
  snprintf(glb, sizeof glb, "%s/anim.glb", work);
  snprintf(no_out, sizeof no_out, "%s/never/f%%d.obj", work);
  {
    const char* args[6] = {start, end, "-n", "3", "-o", pattern};
    CHECK(pt_job_run(args, 6, &ev, NULL, &report) == PT_OK && report != NULL);
    CHECK(strstr(pt_text_data(report), "\"frames\":3") != NULL && pt_text_size(report) == strlen(pt_text_data(report)));
    CHECK(exists(frame2) && h.infos >= 1 && h.done == 3 && h.total == 3);
    pt_text_free(report);
  }
  {
    const char* args[8] = {start, end, "-n", "3", "-o", no_out, "--motion", "spiral"};
    CHECK(pt_job_run(args, 8, NULL, NULL, &report) == PT_USAGE && SAYS("--motion: 'spiral'"));
    CHECK(report != NULL && strstr(pt_text_data(report), "\"status\":\"error\"") != NULL);
    pt_text_free(report);
    args[7] = "screw";
    args[1] = "/nonexistent/end.obj";
    CHECK(pt_job_run(args, 8, NULL, NULL, NULL) == PT_INPUT && SAYS("/nonexistent/end.obj"));
    args[1] = end;
    CHECK(pt_cancel_new(&cancel) == PT_OK);
    pt_cancel_set(cancel);
    CHECK(pt_job_run(args, 8, NULL, cancel, NULL) == PT_INTERRUPTED);
    pt_cancel_free(cancel);
    CHECK(!exists(no_out) && passed > 0);
    snprintf(no_out, sizeof no_out, "%s/never", work);
    CHECK(!exists(no_out));
    CHECK(pt_job_run(args, 0, NULL, NULL, NULL) == PT_USAGE);
  }
  {
    const char* args[6] = {start, end, "-n", "4", "-o", glb};
    pt_text* page = NULL;
    const int64_t keys[2] = {0, 3};
    FILE* f;
    long size;
    unsigned char* bytes;
    CHECK(pt_job_run(args, 6, NULL, NULL, NULL) == PT_OK);
    f = fopen(glb, "rb");
    CHECK(f != NULL);
    if (!f) return;
    fseek(f, 0, SEEK_END);
    size = ftell(f);
    fseek(f, 0, SEEK_SET);
    bytes = malloc((size_t)size);
    CHECK(fread(bytes, 1, (size_t)size, f) == (size_t)size);
    fclose(f);
    CHECK(pt_viewer_page(bytes, (size_t)size, "cube", 4, 0, 3, 24, keys, 2, &page) == PT_OK);
    CHECK(strncmp(pt_text_data(page), "<!DOCTYPE html>", 15) == 0 && pt_text_size(page) > (size_t)size);
    pt_text_free(page);
    page = NULL;
    CHECK(pt_viewer_page(bytes + 4, (size_t)size - 4, "cube", 4, 0, 3, 24, keys, 2, &page) == PT_BAD_ARGUMENT &&
          SAYS("glb: not a GLB") && page == NULL);
    free(bytes);
  }
  pt_text_free(NULL);
}

int main(int argc, char** argv) {
  double x[16];
  const double t[3] = {4, -5, 6};
  if (argc != 3) {
    fprintf(stderr, "usage: c_abi_engine_test DATA_DIR WORK_DIR\n");
    return 2;
  }
  make_pose(2.0, 0.6, 0.0, 0.8, t, x);
  CHECK(pt_abi_version() == PT_ABI_VERSION);
  test_fit(x);
  test_fit_batch(x);
  test_slerp_and_interpolate(x);
  test_path();
  test_match(x);
  test_scenes(argv[1], argv[2]);
  test_plan_from_poses(x);
  test_job(argv[1], argv[2]);
  printf("%d passed, %d failed\n", passed, failed);
  return failed == 0 ? 0 : 1;
}
