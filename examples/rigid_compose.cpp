// rigid: apply, compose and invert rigid motions; 4x4 matrices for GLM/OpenGL.
#include <posetween/rigid.hpp>

#include <cstdio>

int main() {
  using namespace posetween;
  // world_T_body: the body's pose in the world; body_T_tool: a tool on it.
  const rigidd world_T_body{quatd::from_axis_angle({0, 0, 1}, 0.5), {10, 0, 0}};
  const rigidd body_T_tool = rigidd::from_translation({0, 2, 0});
  const rigidd world_T_tool = world_T_body * body_T_tool;  // apply right first

  const vec3<double> tip = world_T_tool.apply({0, 0, 0});
  std::printf("tool tip in the world: (%.4f, %.4f, %.4f)\n", tip.x, tip.y, tip.z);

  // The inverse maps world points back into the tool frame.
  const vec3<double> back = world_T_tool.inverse().apply(tip);
  std::printf("back in the tool frame: (%.2g, %.2g, %.2g)\n", back.x, back.y, back.z);

  // A GLM 4x4 matrix (column-major, translation in column 3), and back.
  const mat4<double> m = world_T_tool.matrix();
  std::printf("matrix translation column: (%.4f, %.4f, %.4f)\n", m[3][0], m[3][1], m[3][2]);
  const rigidd again = rigidd::from_matrix(m);
  const double d = std::abs(again.translation.x - world_T_tool.translation.x);
  return std::abs(back.x) + std::abs(back.y) + std::abs(back.z) < 1e-14 && d < 1e-15 ? 0 : 1;
}
