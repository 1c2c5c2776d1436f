#pragma once
/// @file trampolines.hpp
/// Trampolines that let Python subclasses of TcaCriterion and LinearTransitionModel be
/// called by the C++ planner (as kep3's pykep does for user-defined planets).
///
/// An exception raised by the Python override cannot be allowed to vanish inside NLopt
/// (its C++ wrapper turns every exception into a forced stop): the trampoline records the
/// first one, refuses every later call at once, and the binding of solve_nlopt re-raises
/// the recorded exception when the solve returns.

#include <pybind11/eigen.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstddef>
#include <optional>
#include <string>
#include <utility>

#include "cavoid/avoidance/tca_criterion.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/relative/linear_transition_model.hpp"

namespace cavoid::python {

namespace py = pybind11;

/// The first Python exception raised by an override during a solve.
class PendingError {
 public:
  virtual ~PendingError() = default;

  void clear() const { pending_.reset(); }
  bool has_error() const { return pending_.has_value(); }
  /// Re-raises the recorded exception (the GIL must be held).
  void rethrow_if_pending() const {
    if (pending_) {
      py::error_already_set e = std::move(*pending_);
      pending_.reset();
      throw e;
    }
  }

 protected:
  /// Calls the Python override `name` of `self`, converting its result to R. `fallback`
  /// is used when Python does not override the method; nullptr means it must.
  template <class R, class Base, class Fallback, class... Args>
  R call(const Base* self, const char* name, const char* expected, Fallback fallback, Args&&... args) const {
    if (pending_) throw convergence_error(std::string("a Python override raised; ") + name + " not called again");
    py::gil_scoped_acquire gil;
    py::function override = py::get_override(self, name);
    if (!override) {
      if constexpr (std::is_same_v<Fallback, std::nullptr_t>) {
        PyErr_SetString(PyExc_TypeError, (std::string("a Python subclass must override ") + name).c_str());
        record_current();
      } else {
        return fallback();
      }
    }
    try {
      return override(std::forward<Args>(args)...).template cast<R>();
    } catch (py::error_already_set& e) {
      pending_ = e;
      throw;
    } catch (const py::cast_error& e) {
      PyErr_SetString(PyExc_TypeError, (std::string(name) + " must return " + expected + ": " + e.what()).c_str());
      record_current();
    }
  }

 private:
  [[noreturn]] void record_current() const {
    py::error_already_set e;
    pending_ = e;
    throw e;
  }
  mutable std::optional<py::error_already_set> pending_;
};

class PyTcaCriterion : public TcaCriterion, public PendingError {
 public:
  using TcaCriterion::TcaCriterion;

  std::string name() const override {
    return call<std::string>(static_cast<const TcaCriterion*>(this), "name", "a str", nullptr);
  }
  std::size_t branch_count() const override {
    return call<std::size_t>(static_cast<const TcaCriterion*>(this), "branch_count", "an int", nullptr);
  }
  std::string branch_label(std::size_t branch) const override {
    return call<std::string>(static_cast<const TcaCriterion*>(this), "branch_label", "a str", nullptr, branch);
  }
  double branch_constraint(std::size_t branch, const Vector3d& r_tca_m, Vector3d* grad) const override {
    const auto [g, dg] =
        call<std::pair<double, Vector3d>>(static_cast<const TcaCriterion*>(this), "branch_constraint",
                                          "a tuple (g: float, grad: 3 floats)", nullptr, branch, r_tca_m);
    if (grad) *grad = dg;
    return g;
  }
  bool branch_is_affine(std::size_t branch) const override {
    return call<bool>(
        static_cast<const TcaCriterion*>(this), "branch_is_affine", "a bool",
        [&] { return TcaCriterion::branch_is_affine(branch); }, branch);
  }
  std::optional<std::size_t> mirror_of(std::size_t branch) const override {
    return call<std::optional<std::size_t>>(
        static_cast<const TcaCriterion*>(this), "mirror_of", "an int or None",
        [&] { return TcaCriterion::mirror_of(branch); }, branch);
  }
};

class PyLinearTransitionModel : public LinearTransitionModel, public PendingError {
 public:
  using LinearTransitionModel::LinearTransitionModel;

  std::string name() const override {
    return call<std::string>(static_cast<const LinearTransitionModel*>(this), "name", "a str", nullptr);
  }
  Matrix3d position_from_impulse(double t) const override {
    return call<Matrix3d>(static_cast<const LinearTransitionModel*>(this), "position_from_impulse", "a 3x3 float array",
                          nullptr, t);
  }
  Matrix3d position_from_impulse_rate(double t) const override {
    return call<Matrix3d>(static_cast<const LinearTransitionModel*>(this), "position_from_impulse_rate",
                          "a 3x3 float array", nullptr, t);
  }
  Matrix3d velocity_from_impulse(double t) const override {
    return call<Matrix3d>(static_cast<const LinearTransitionModel*>(this), "velocity_from_impulse", "a 3x3 float array",
                          nullptr, t);
  }
  double time_scale_s() const override {
    return call<double>(static_cast<const LinearTransitionModel*>(this), "time_scale_s", "a float", nullptr);
  }
};

}  // namespace cavoid::python
