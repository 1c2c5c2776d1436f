#pragma once
/// @file bindings.hpp
/// Shared helpers of the cavoid Python extension (python/src/*.cpp): the per-area binding
/// functions the module calls, __repr__ formatting, and the array mapping used by the
/// vectorised entry points.

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <cstddef>
#include <sstream>
#include <string>
#include <vector>

#include "cavoid/conjunction/pc_method.hpp"

namespace cavoid::python {

namespace py = pybind11;

void bind_errors(py::module_& m);
void bind_core(py::module_& m);
void bind_impulsive(py::module_& m);
void bind_electrostatic(py::module_& m);
void bind_cdm(py::module_& m);
void bind_shielded(py::module_& m);
void bind_pc(py::module_& m);
void bind_pc_methods(py::module_& m);
void bind_nc(py::module_& m);
void bind_restitution(py::module_& m);
void bind_multi(py::module_& m);
void bind_dynamics(py::module_& m);
void bind_batch(py::module_& m);
void bind_operations(py::module_& m);
void bind_execution_error(py::module_& m);
void bind_pc_method_plans(py::module_& m);

/// "2d", "nc2d" or "nc3d" (the CLI's spelling) as a PcMethod; InvalidArgument naming the text otherwise.
PcMethod pc_method_from_name(const std::string& name);

/// A C-contiguous double array, converting (lists, ints, other dtypes) on the way in.
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// Text of a double for __repr__: 12 significant digits (enough to tell values apart, short
/// enough to read).
inline std::string repr_number(double value) {
  std::ostringstream out;
  out.precision(12);
  out << value;
  return out.str();
}

/// "[x, y, z]" of a fixed-size Eigen vector.
template <class Vector>
std::string repr_vector(const Vector& v) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? ", " : "") + repr_number(v(i));
  return s + "]";
}

/// Builds "Name(a=1, b=2)" field by field.
class ReprBuilder {
 public:
  explicit ReprBuilder(const std::string& name) : text_(name + "(") {}
  ReprBuilder& field(const std::string& name, double value) { return raw(name, repr_number(value)); }
  ReprBuilder& field(const std::string& name, const std::string& value) { return raw(name, "'" + value + "'"); }
  ReprBuilder& raw(const std::string& name, const std::string& text) {
    text_ += (first_ ? "" : ", ") + name + "=" + text;
    first_ = false;
    return *this;
  }
  std::string str() const { return text_ + ")"; }

 private:
  std::string text_;
  bool first_ = true;
};

/// Output shape of a map over `t`: t.shape followed by `tail` (the shape of one result).
inline std::vector<py::ssize_t> mapped_shape(const DoubleArray& t, std::vector<py::ssize_t> tail) {
  std::vector<py::ssize_t> shape(t.shape(), t.shape() + t.ndim());
  shape.insert(shape.end(), tail.begin(), tail.end());
  return shape;
}

/// A cancellation point for C++ loops that run without the GIL (without them Ctrl-C waited for a
/// long call to return). Every `period`-th call takes the GIL and runs the Python signal
/// handlers (PyErr_CheckSignals); a pending KeyboardInterrupt (or any exception a handler
/// raises) is thrown as py::error_already_set, which unwinds the C++ loop and reaches Python.
/// Loops call it once per element or row; a single long library call without a callback
/// (one NLopt solve, optimize_mu_I) is not interruptible inside (documented in docs/python.md
/// or the binding's docstring).
class SignalCheck {
 public:
  explicit SignalCheck(long period = 1) : period_(period < 1 ? 1 : period) {}
  void operator()() {
    if (++count_ % period_ != 0) return;
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  }

 private:
  long period_;
  long count_ = 0;
};

/// Applies f (double -> Rows x Cols Eigen matrix) to every element of t without the GIL:
/// result shape t.shape + (Rows, Cols), or t.shape + (Rows,) for a vector.
template <int Rows, int Cols, class F>
py::array_t<double> map_fixed(const DoubleArray& t, F f) {
  std::vector<py::ssize_t> tail{Rows};
  if (Cols > 1) tail.push_back(Cols);
  py::array_t<double> out(mapped_shape(t, tail));
  double* o = out.mutable_data();
  const double* in = t.data();
  const py::ssize_t n = t.size();
  using Block = Eigen::Matrix<double, Rows, Cols, Cols == 1 ? Eigen::ColMajor : Eigen::RowMajor>;
  {
    py::gil_scoped_release release;
    SignalCheck check_signals(4096);  // elements are cheap (a CW matrix: ~100 ns)
    for (py::ssize_t i = 0; i < n; ++i) {
      check_signals();
      Eigen::Map<Block>(o + i * Rows * Cols) = f(in[i]);
    }
  }
  return out;
}

}  // namespace cavoid::python
