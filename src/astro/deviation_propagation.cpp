// Nonlinear deviation from a stored reference by variation of constants; see
// deviation_propagation.hpp.
#include "cavoid/astro/deviation_propagation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "cavoid/astro/symplectic_inverse.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/numerics/cvode_integrator.hpp"

namespace cavoid {

namespace {

void check_inputs(const ReferenceTrajectory& ref, double tau0, const Vector6d& d0, const DeviationOptions& options) {
  detail::require_finite("tau0_s", tau0);
  for (int i = 0; i < 6; ++i) detail::require_finite("deviation component", d0(i));
  if (options.max_passes < 2) detail::throw_invalid("max_passes", options.max_passes, "must be >= 2");
  detail::require_positive("tolerance_m", options.tolerance_m);
  if (tau0 > 0.0 || tau0 < -ref.t_back_s())
    detail::throw_invalid("tau0_s", tau0,
                          "must lie in [" + detail::format_value(-ref.t_back_s()) + ", 0] (the stored reference)");
}

/// The integrand Phi(0, s) [0; N(s, d(s))] at the m nodes from `first`, with d(s) = Phi(s, 0)
/// (w + e_prev(s)) (one Picard pass); acc and grad are g and its gradient on the reference.
void picard_integrand(const ReferenceTrajectory& ref, int first, const Vector6d& w, const std::vector<Vector6d>& e_prev,
                      const std::vector<Vector3d>& acc, const std::vector<Matrix3d>& grad, std::vector<Vector6d>& f) {
  const GravityModel& g = ref.gravity();
  const int m = static_cast<int>(f.size());
  for (int j = 0; j < m; ++j) {
    const Eigen::Map<const Matrix6d> phi(ref.node(first + j).data() + 6);
    const Vector3d dr = phi.topRows<3>() * (w + e_prev[j]);
    const Vector3d r = ref.node(first + j).head<3>();
    const Vector3d n = gravity_acceleration(g, r + dr) - acc[j] - grad[j] * dr;
    f[j].head<3>() = -phi.topRightCorner<3, 3>().transpose() * n;
    f[j].tail<3>() = phi.topLeftCorner<3, 3>().transpose() * n;
  }
}

/// Running integral e of f: the lead-in piece (f(tau0) = 0: d_r(tau0) = 0 after an impulse, and
/// N is second order in d_r; for a general d0 the trapezoid's error is that of one piece), then
/// the third-order cumulative rule over the nodes (step h).
void running_integral(const std::vector<Vector6d>& f, double lead_in, double h, std::vector<Vector6d>& e) {
  const int m = static_cast<int>(f.size());
  e[0] = 0.5 * lead_in * f[0];
  for (int j = 0; j + 1 < m; ++j) {
    Vector6d piece;
    if (j + 2 < m) {
      piece = h / 12.0 * (5.0 * f[j] + 8.0 * f[j + 1] - f[j + 2]);
    } else if (j >= 1) {
      piece = h / 12.0 * (-f[j - 1] + 8.0 * f[j] + 5.0 * f[j + 1]);
    } else {
      piece = 0.5 * h * (f[j] + f[j + 1]);
    }
    e[j + 1] = e[j] + piece;
  }
}

}  // namespace

DeviationResult propagate_deviation(const ReferenceTrajectory& ref, double tau0, const Vector6d& d0,
                                    const DeviationOptions& options) {
  check_inputs(ref, tau0, d0, options);
  const GravityModel& g = ref.gravity();
  const double h = ref.node_step_s();
  const int zero = ref.zero_node();
  // First node at or after tau0 (a node within 1e-9 s counts as tau0 itself).
  int first = zero + static_cast<int>(std::ceil(tau0 / h - 1e-9));
  first = std::clamp(first, 0, zero);
  const double lead_in = std::max(0.0, ref.node_time_s(first) - tau0);
  Matrix6d phi0;
  ref.interpolated_state(tau0, &phi0);
  const Vector6d w = symplectic_inverse(phi0) * d0;

  DeviationResult out;
  const int m = zero - first + 1;
  if (m == 1 && lead_in == 0.0) {  // tau0 = 0
    out.d = d0;
    out.converged = true;
    return out;
  }
  std::vector<Vector3d> acc(static_cast<std::size_t>(m));
  std::vector<Matrix3d> grad(static_cast<std::size_t>(m));
  std::vector<Vector6d> e_prev(static_cast<std::size_t>(m), Vector6d::Zero()), e(static_cast<std::size_t>(m)),
      f(static_cast<std::size_t>(m));
  for (int j = 0; j < m; ++j) {
    const Vector3d r = ref.node(first + j).head<3>();
    acc[j] = gravity_acceleration(g, r);
    grad[j] = gravity_gradient(g, r);
  }
  Vector3d dr_prev = Vector3d::Constant(std::numeric_limits<double>::infinity());
  for (int pass = 1; pass <= options.max_passes; ++pass) {
    picard_integrand(ref, first, w, e_prev, acc, grad, f);
    running_integral(f, lead_in, h, e);
    out.d = w + e[m - 1];  // Phi(0, 0) = I
    out.passes = pass;
    out.last_change_m = (out.d.head<3>() - dr_prev).norm();
    dr_prev = out.d.head<3>();
    if (pass >= 2 && out.last_change_m <= options.tolerance_m) {
      out.converged = true;
      break;
    }
    std::swap(e, e_prev);
  }
  if (!std::isfinite(out.last_change_m)) out.converged = false;
  return out;
}

Vector6d integrate_deviation(const ReferenceTrajectory& reference, const GravityModel& gravity, const Vector6d& d0,
                             double tau0_s, double tau1_s, double relative_tolerance, double absolute_tolerance_m) {
  if (tau1_s == tau0_s) return d0;
  const ReferenceTrajectory* ref = &reference;
  const GravityModel g = gravity;
  CvodeOptions co;
  co.relative_tolerance = relative_tolerance;
  co.absolute_tolerance = absolute_tolerance_m;
  const Eigen::VectorXd y0 = d0;
  CvodeIntegrator ode(
      [ref, g](double tau, const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> dy) {
        const Vector3d r = ref->smooth_position(tau);
        dy.head<3>() = y.tail<3>();
        dy.tail<3>() = gravity_acceleration(g, r + y.head<3>()) - gravity_acceleration(g, r);
      },
      y0, tau0_s, co);
  ode.advance_to(tau1_s);
  return ode.state();
}

}  // namespace cavoid
