#pragma once
// numpy in and out for the posetween module: points, matrices and
// quaternions checked once (shape, dtype, finiteness), each error a
// ValueError that names the argument and says why.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <posetween/rigid.hpp>

namespace ptpy {

namespace py = pybind11;
using vec3d = posetween::vec3<double>;

/// ValueError("name: why").
[[noreturn]] inline void bad(const std::string& name, const std::string& why) {
  throw py::value_error(name + ": " + why);
}

/// The shape of an array, "(8, 3)".
std::string shape_of(const py::array& a);

/// An (N, 3) array of points seen in place when it is float32 or float64
/// with rows of 3 contiguous coordinates (any row stride), else copied to
/// float64. Holds the array alive.
struct points {
  py::array array;
  bool is_float = false;  ///< float32 data, else float64
  const void* data = nullptr;
  std::size_t count = 0, stride = 3;  ///< stride in elements between rows
  const float* f() const { return static_cast<const float*>(data); }
  const double* d() const { return static_cast<const double*>(data); }
  vec3d at(std::size_t i) const {
    if (is_float) return {double(f()[i * stride]), double(f()[i * stride + 1]), double(f()[i * stride + 2])};
    return {d()[i * stride], d()[i * stride + 1], d()[i * stride + 2]};
  }
  std::vector<vec3d> to_vector() const;
  /// The first row with a NaN or an infinity, or -1.
  long first_non_finite() const;
};
points points_arg(py::handle obj, const char* name);
/// The same, refusing a NaN or an infinity ("NAME: point I holds a NaN or an infinity").
points finite_points_arg(py::handle obj, const std::string& name);

/// A float64 array of the given shape (a copy if it must be one);
/// ValueError naming `name` when the shape differs (-1: any size).
py::array_t<double> doubles_arg(py::handle obj, const char* name, std::vector<py::ssize_t> shape);

/// A 4x4 rigid transform (rotation orthonormal with determinant 1 to 1e-6,
/// bottom row 0 0 0 1); ValueError otherwise.
posetween::rigidd rigid_arg(py::handle obj, const char* name);
/// A quaternion x, y, z, w, normalised; ValueError for zero or non-finite.
posetween::quatd quat_arg(py::handle obj, const char* name);
/// Three finite numbers.
vec3d vec3_arg(py::handle obj, const char* name);

/// t as a number, or as a 1-D array of numbers.
struct times {
  std::vector<double> values;
  bool scalar = true;
};
times times_arg(py::handle obj, const char* name);

/// The row-major 4x4 matrix of x (numpy's convention: m[:3, 3] is the
/// translation), into 16 doubles.
void write_matrix(const posetween::rigidd& x, double* out);
py::array_t<double> matrix_of(const posetween::rigidd& x);
/// Poses at several times: (4, 4) for a scalar t, (n, 4, 4) for n times.
py::array_t<double> matrices_of(const std::vector<posetween::rigidd>& xs, bool scalar);
py::array_t<double> vec3s_of(const std::vector<vec3d>& v, bool scalar);

}  // namespace ptpy
