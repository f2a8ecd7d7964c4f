// path: one body through three key poses, as the assignment's second demo
// moves its boxes: onto a point, turning 180 degrees, then on to x + 300,
// turning a further 90 degrees. Linear against smooth, and eased segments.
#include <posetween/path.hpp>

#include <cmath>
#include <cstdio>

int main() {
  using namespace posetween;
  const double pi = 3.141592653589793;
  const std::vector<rigidd> keys{
      rigidd::identity(),
      {quatd::from_axis_angle({0, 0, 1}, pi), {40, 30, 20}},
      {quatd::from_axis_angle({0, 0, 1}, pi) * quatd::from_axis_angle({1, 0, 0}, pi / 2), {300, 0, 0}}};
  const std::vector<double> frames{0, 40, 89};  // the frame of each key

  path_options<double> linear, smooth, eased;
  smooth.kind = path_kind::smooth;
  eased.ease = easingd::ease_in_out();  // each segment starts and stops at its key
  const pose_path<double> a = make_path(keys, frames, linear), b = make_path(keys, frames, smooth),
                          c = make_path(keys, frames, eased);
  if (!a || !b || !c) return 1;

  std::printf("frame   linear speed  smooth speed  eased speed   (rad per frame)\n");
  for (const double f : {0.0, 20.0, 39.0, 40.0, 41.0, 60.0, 89.0})
    std::printf("%5.0f   %12.5f  %12.5f  %11.5f\n", f, detail::norm(a.angular_velocity(f)),
                detail::norm(b.angular_velocity(f)), detail::norm(c.angular_velocity(f)));

  // Every path passes through every key; the smooth one does not change its
  // angular velocity abruptly at the middle key, the linear one does.
  double miss = 0;
  for (std::size_t i = 0; i < keys.size(); ++i)
    for (const auto* p : {&a, &b, &c}) miss = std::max(miss, angle_between(p->at(frames[i]).rotation, keys[i].rotation));
  const double before = std::nextafter(40.0, 0.0);
  const double jump_linear = detail::norm(a.angular_velocity(40) - a.angular_velocity(before));
  const double jump_smooth = detail::norm(b.angular_velocity(40) - b.angular_velocity(before));
  std::printf("largest miss at a key %.1e rad; jump of the angular velocity at frame 40: linear %.3g, smooth %.1e\n",
              miss, jump_linear, jump_smooth);
  return miss < 1e-12 && jump_smooth < 1e-12 && jump_linear > 1e-3 ? 0 : 1;
}
