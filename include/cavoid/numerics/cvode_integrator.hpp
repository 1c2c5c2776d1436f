#pragma once
/// @file cvode_integrator.hpp
/// RAII wrapper of SUNDIALS CVODE (6.x) for small non-stiff systems: Adams-Moulton with
/// fixed-point iteration, state held in an Eigen vector that CVODE uses in place (no copies).
/// SUNDIALS headers stay private to the library.

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <stdexcept>

#include "cavoid/core/errors.hpp"

namespace cavoid {

struct CvodeOptions {
  /// Local error control: |e_i| <= relative_tolerance |y_i| + absolute_tolerance.
  double relative_tolerance = 1e-12;
  double absolute_tolerance = 1e-12;
  /// Internal steps allowed per advance_to() call.
  long max_steps = 1000000;
  /// Fixed-point (Anderson) acceleration vectors; 0 = plain fixed point.
  int fixed_point_acceleration = 0;
};

class CvodeIntegrator {
 public:
  /// dy/dt = rhs(t, y) written into ydot.
  using Rhs =
      std::function<void(double t, const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> ydot)>;

  /// Starts at (t0, y0). Throws cavoid::invalid_argument for empty/non-finite input or bad tolerances.
  CvodeIntegrator(Rhs rhs, const Eigen::VectorXd& y0, double t0, const CvodeOptions& options = {});
  ~CvodeIntegrator();
  CvodeIntegrator(CvodeIntegrator&&) noexcept;
  CvodeIntegrator& operator=(CvodeIntegrator&&) noexcept;
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  /// g(t, y) whose sign changes CVODE locates (root finding), e.g. r . v for closest approach.
  using RootFunction =
      std::function<void(double t, const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> g)>;

  /// Integrates to exactly t_out, in the direction of integration (forwards or backwards
  /// from the initial time; to reverse, reinitialise() first). Throws
  /// cavoid::integration_error. Roots, if set, are ignored during this call.
  void advance_to(double t_out);
  /// Sets `count` root functions (0 removes them).
  void set_root_functions(int count, RootFunction g);
  /// Integrates towards t_out but stops at the first root of the root functions; returns
  /// true if it stopped at a root (time() is then the root), false on reaching t_out.
  bool advance_to_root_or(double t_out);
  /// Restarts from a new state without reallocating.
  void reinitialise(double t0, const Eigen::VectorXd& y0);

  double time() const;
  /// Current state (a view of CVODE's own vector).
  Eigen::Map<const Eigen::VectorXd> state() const;
  /// Internal steps and right-hand-side evaluations since construction or reinitialise().
  long steps() const;
  long rhs_evaluations() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cavoid
