// Instantiates the public templates over float, double and long double under
// strict warnings (-Wconversion, -Wsign-conversion, -Wshadow, ...), so that
// users who build with them get no warnings from posetween's headers.
#include <posetween/posetween.hpp>

namespace {
template <class T> T exercise() {
  using namespace posetween;
  const std::vector<vec3<T>> a{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}};
  std::vector<vec3<T>> b;
  const rigid<T> x{quat<T>::from_axis_angle(vec3<T>(1, 2, 3), T(0.5)), vec3<T>(1, 2, 3)};
  for (const auto& p : a) b.push_back(x.apply(p));
  fit_options<T> o;
  o.with_scale = true;
  const fit_result<T> f = fit_rigid(a, b, o);
  const rigid<T> s = interpolate(rigid<T>::identity(), f.transform, T(0.5), motion::screw);
  const rigid<T> d = interpolate(rigid<T>::identity(), f.transform, T(0.5), motion::decoupled, a[1]);
  const quat<T> q = slerp(s.rotation, d.rotation, T(0.25)) * nlerp(s.rotation, d.rotation, T(0.5));
  const quat<T> m = quat<T>::from_matrix(q.matrix()) * quat<T>::from_to(a[1], a[2]);
  const rigid<T> r = rigid<T>::from_matrix((s * d.inverse()).matrix());
  path_options<T> po;
  po.kind = path_kind::smooth;
  po.ease = easing<T>::ease_in_out();
  po.turns = {1, 0};
  const pose_path<T> path = make_path<T>({rigid<T>::identity(), r, s}, {T(0), T(1), T(3)}, po);
  const T along = path ? path.at(T(0.5)).translation.x + path.angular_velocity(T(2)).y +
                             path.pivot_acceleration(T(2)).z + easing<T>::ease()(T(0.3))
                       : T(0);
  return along + angle_between(m, pow(q, T(2))) + q.angle() + r.translation.x + f.rms + log(m).x +
         pow(r, T(0.5)).rotation.w + exp(log(r)).translation.y;
}
}  // namespace

int main() {
  const long double sum = static_cast<long double>(exercise<float>()) +
                          static_cast<long double>(exercise<double>()) + exercise<long double>();
  return sum > 0 ? 0 : 1;
}
