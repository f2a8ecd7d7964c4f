// slerp: frames of a constant-speed turn between two orientations.
#include <posetween/slerp.hpp>

#include <cstdio>

int main() {
  using namespace posetween;
  const quatd start = quatd::identity();
  const quatd end = quatd::from_axis_angle({1, 1, 0}, 2.0);
  const int frames = 5;
  double worst = 0;
  for (int k = 0; k < frames; ++k) {
    const double t = double(k) / (frames - 1);  // frame k of N: t = k / (N - 1)
    const quatd q = slerp(start, end, t);
    // The angle turned so far grows linearly with t.
    const double turned = angle_between(start, q);
    worst = std::max(worst, std::abs(turned - 2.0 * t));
    std::printf("t = %.2f  q = (%.5f, %.5f, %.5f, %.5f)  turned %.6f rad\n", t, q.x, q.y, q.z, q.w,
                turned);
  }
  // q and -q are the same rotation; slerp always takes the short way.
  const quatd same = slerp(start, -end, 0.5);
  std::printf("midpoint via -end is %.3g rad from the midpoint via end\n",
              angle_between(same, slerp(start, end, 0.5)));
  return worst < 1e-14 ? 0 : 1;
}
