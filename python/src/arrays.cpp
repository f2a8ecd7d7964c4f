#include "arrays.hpp"

#include <cmath>

namespace ptpy {

std::string shape_of(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

std::vector<vec3d> points::to_vector() const {
  std::vector<vec3d> v(count);
  for (std::size_t i = 0; i < count; ++i) v[i] = at(i);
  return v;
}

long points::first_non_finite() const {
  for (std::size_t i = 0; i < count; ++i) {
    const vec3d p = at(i);
    if (!(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))) return long(i);
  }
  return -1;
}

points points_arg(py::handle obj, const char* name) {
  points out;
  py::array a = py::array::ensure(obj);
  if (!a) bad(name, "expected an (N, 3) array of points");
  const bool f32 = a.dtype().is(py::dtype::of<float>());
  const bool f64 = a.dtype().is(py::dtype::of<double>());
  auto rows_in_place = [&](py::ssize_t item) {
    return a.ndim() == 2 && a.shape(1) == 3 && a.strides(1) == item && a.strides(0) % item == 0 && a.strides(0) >= 0;
  };
  if (!((f32 && rows_in_place(4)) || (f64 && rows_in_place(8)))) {
    if (a.dtype().kind() != 'f' && a.dtype().kind() != 'i' && a.dtype().kind() != 'u')
      bad(name, "expected an (N, 3) array of numbers, got dtype " + std::string(py::str(a.dtype())));
    a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
    if (!a) bad(name, "expected an (N, 3) array of points");
  }
  if (a.ndim() != 2 || a.shape(1) != 3) bad(name, "expected an (N, 3) array of points, got shape " + shape_of(a));
  out.is_float = a.dtype().is(py::dtype::of<float>());
  out.count = std::size_t(a.shape(0));
  out.stride = out.count > 1 ? std::size_t(a.strides(0) / a.itemsize()) : 3;
  out.data = a.data();
  out.array = std::move(a);
  return out;
}

points finite_points_arg(py::handle obj, const std::string& name) {
  points p = points_arg(obj, name.c_str());
  const long bad_point = p.first_non_finite();
  if (bad_point >= 0) bad(name, "point " + std::to_string(bad_point) + " holds a NaN or an infinity");
  return p;
}

py::array_t<double> doubles_arg(py::handle obj, const char* name, std::vector<py::ssize_t> shape) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(obj);
  if (!a) bad(name, "expected an array of numbers");
  bool ok = a.ndim() == py::ssize_t(shape.size());
  for (std::size_t i = 0; ok && i < shape.size(); ++i) ok = shape[i] < 0 || a.shape(py::ssize_t(i)) == shape[i];
  if (!ok) {
    std::string want = "(";
    for (std::size_t i = 0; i < shape.size(); ++i)
      want += (i ? ", " : "") + (shape[i] < 0 ? std::string("n") : std::to_string(shape[i]));
    bad(name, "expected shape " + want + (shape.size() == 1 ? ",)" : ")") + ", got " + shape_of(a));
  }
  const double* p = a.data();
  for (py::ssize_t i = 0; i < a.size(); ++i)
    if (!std::isfinite(p[i])) bad(name, "holds a NaN or an infinity");
  return a;
}

posetween::rigidd rigid_arg(py::handle obj, const char* name) {
  const auto a = doubles_arg(obj, name, {4, 4});
  const auto m = a.unchecked<2>();
  if (m(3, 0) != 0 || m(3, 1) != 0 || m(3, 2) != 0 || m(3, 3) != 1)
    bad(name, "not a rigid transform: the bottom row must be 0 0 0 1");
  posetween::mat3<double> r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r[j][i] = m(i, j);  // GLM: r[column][row]
  const posetween::mat3<double> rtr = glm::transpose(r) * r;
  double off = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) off = std::max(off, std::abs(rtr[i][j] - (i == j ? 1.0 : 0.0)));
  if (off > 1e-6 || glm::determinant(r) < 0)
    bad(name, "not a rigid transform: its upper 3x3 is not a rotation (orthonormal, determinant 1, to 1e-6)");
  return {posetween::quatd::from_matrix(r), vec3d(m(0, 3), m(1, 3), m(2, 3))};
}

posetween::quatd quat_arg(py::handle obj, const char* name) {
  const auto a = doubles_arg(obj, name, {4});
  const double* p = a.data();
  const double n = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2] + p[3] * p[3]);
  if (!(n > 0)) bad(name, "a zero quaternion is no rotation");
  return {p[0] / n, p[1] / n, p[2] / n, p[3] / n};
}

vec3d vec3_arg(py::handle obj, const char* name) {
  const auto a = doubles_arg(obj, name, {3});
  return {a.data()[0], a.data()[1], a.data()[2]};
}

times times_arg(py::handle obj, const char* name) {
  times out;
  if (py::isinstance<py::float_>(obj) || py::isinstance<py::int_>(obj)) {
    out.values.push_back(obj.cast<double>());
  } else {
    auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(obj);
    if (!a || a.ndim() > 1) bad(name, "expected a number or a 1-D array of numbers");
    out.scalar = a.ndim() == 0;
    out.values.assign(a.data(), a.data() + a.size());
  }
  for (const double t : out.values)
    if (!std::isfinite(t)) bad(name, "holds a NaN or an infinity");
  return out;
}

void write_matrix(const posetween::rigidd& x, double* out) {
  const posetween::mat3<double> r = x.rotation.matrix();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out[4 * i + j] = r[j][i];
    out[4 * i + 3] = x.translation[i];
  }
  out[12] = out[13] = out[14] = 0;
  out[15] = 1;
}

py::array_t<double> matrix_of(const posetween::rigidd& x) {
  py::array_t<double> m({4, 4});
  write_matrix(x, m.mutable_data());
  return m;
}

py::array_t<double> matrices_of(const std::vector<posetween::rigidd>& xs, bool scalar) {
  if (scalar) return matrix_of(xs.at(0));
  py::array_t<double> m({py::ssize_t(xs.size()), py::ssize_t(4), py::ssize_t(4)});
  for (std::size_t i = 0; i < xs.size(); ++i) write_matrix(xs[i], m.mutable_data() + 16 * i);
  return m;
}

py::array_t<double> vec3s_of(const std::vector<vec3d>& v, bool scalar) {
  py::array_t<double> out = scalar ? py::array_t<double>({3}) : py::array_t<double>({py::ssize_t(v.size()), py::ssize_t(3)});
  double* p = out.mutable_data();
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int k = 0; k < 3; ++k) p[3 * i + std::size_t(k)] = v[i][k];
  return out;
}

}  // namespace ptpy
