// The two-impulse return under the kepler / j2 dynamics; see model_return.hpp.
#include "cavoid/avoidance/model_return.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <nlopt.hpp>
#include <sstream>
#include <vector>

#include "cavoid/astro/deviation_propagation.hpp"
#include "cavoid/astro/symplectic_inverse.hpp"
#include "cavoid/conjunction/encounter_geometry.hpp"
#include "cavoid/core/constants.hpp"
#include "cavoid/core/errors.hpp"
#include "nlopt_from_origin.hpp"

namespace cavoid {

void ModelReturnOptions::validate() const {
  search.validate();
  detail::require_positive("node_step_s", node_step_s);
  detail::require_positive("position_tolerance_m", position_tolerance_m);
  detail::require_positive("deviation_relative_tolerance", deviation_relative_tolerance);
  detail::require_positive("deviation_absolute_tolerance_m", deviation_absolute_tolerance_m);
  if (max_newton_iterations < 1) detail::throw_invalid("max_newton_iterations", max_newton_iterations, "must be >= 1");
}

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

/// The osculating period [s] of `s` under the point mass mu; throws for an unbound orbit.
double osculating_period_s(const KeplerState& s, double mu) {
  const double inv_a = 2.0 / s.r_m.norm() - s.v_mps.squaredNorm() / mu;
  if (!(inv_a > 0.0))
    throw invalid_argument("the manoeuvring object's orbit at TCA is not bound (1/a = " + detail::format_value(inv_a) +
                           " 1/m): no return is planned");
  return 2.0 * constants::pi * std::sqrt(1.0 / (inv_a * inv_a * inv_a) / mu);
}

/// The linear return between t_1 and t_2 from Phi(t_1, 0), Phi(t_2, 0) and d at TCA (inertial).
struct LinearReturn {
  Vector3d dv_1 = Vector3d::Zero(), dv_2 = Vector3d::Zero();
  Matrix3d phi_rv = Matrix3d::Zero();  ///< Phi_rv(t_2, t_1), the Newton step's Jacobian
  double cost = infinity;              ///< |dv_1| + |dv_2|; +inf for a singular transfer
};

LinearReturn linear_return(const Matrix6d& phi_1, const Matrix6d& phi_2, const Vector6d& d) {
  LinearReturn out;
  const Matrix6d phi_21 = phi_2 * symplectic_inverse(phi_1);
  out.phi_rv = phi_21.topRightCorner<3, 3>();
  const Eigen::FullPivLU<Matrix3d> lu(out.phi_rv);
  if (!lu.isInvertible()) return out;
  const Vector6d y = phi_2 * d;
  out.dv_1 = -lu.solve(Vector3d(y.head<3>()));
  out.dv_2 = -(Vector3d(y.tail<3>()) + phi_21.bottomRightCorner<3, 3>() * out.dv_1);
  const double c = out.dv_1.norm() + out.dv_2.norm();
  if (std::isfinite(c)) out.cost = c;
  return out;
}

struct TimeRefinement {
  const ReferenceTrajectory* reference;
  Vector6d d;
  double t_1, t_2, h;
  double total(const double* z) const {
    const double a = t_1 + z[0] * h, b = t_2 + z[1] * h;
    if (!(b > a)) return 1e30;
    Matrix6d phi_1, phi_2;
    reference->interpolated_state(a, &phi_1);
    reference->interpolated_state(b, &phi_2);
    const double c = linear_return(phi_1, phi_2, d).cost;
    return std::isfinite(c) ? c : 1e30;
  }
};

double time_objective(unsigned, const double* z, double*, void* data) {
  return static_cast<const TimeRefinement*>(data)->total(z);
}

/// The deviation d = x - x_nominal advanced from tau_0 to tau_1 (seconds after TCA) under the
/// full nonlinear difference, by CVODE on d itself as BurnVerifier does before TCA
/// (integrate_deviation, deviation_propagation.hpp).
Vector6d advance_deviation(const ReferenceTrajectory& ref, const ModelReturnOptions& o, const Vector6d& d0,
                           double tau_0, double tau_1) {
  return integrate_deviation(ref, ref.gravity(), d0, tau_0, tau_1, o.deviation_relative_tolerance,
                             o.deviation_absolute_tolerance_m);
}

/// The object's state at tau from the nominal's and the deviation.
KeplerState with_deviation(const ReferenceTrajectory& ref, double tau, const Vector6d& d) {
  const KeplerState n = ref.state(tau);
  return {n.r_m + d.head<3>(), n.v_mps + d.tail<3>()};
}

/// BOBYQA in (t_1, t_2) within one grid step of the grid's best (clipped to the window).
std::pair<double, double> refine_times(const TimeRefinement& ctx, const ReturnWindow& w) {
  const double lo_1 = std::max(-1.0, (w.start_after_tca_s - ctx.t_1) / ctx.h);
  const double hi_1 = std::min(1.0, (w.end_after_tca_s - ctx.t_1) / ctx.h);
  const double lo_2 = std::max(-1.0, (w.start_after_tca_s - ctx.t_2) / ctx.h);
  const double hi_2 = std::min(1.0, (w.end_after_tca_s - ctx.t_2) / ctx.h);
  nlopt::opt opt(nlopt::LN_BOBYQA, 2);
  opt.set_lower_bounds({lo_1, lo_2});
  opt.set_upper_bounds({hi_1, hi_2});
  opt.set_min_objective(time_objective, const_cast<TimeRefinement*>(&ctx));
  opt.set_initial_step(0.25);
  opt.set_xtol_abs(1e-9);
  opt.set_maxeval(400);
  const std::vector<double> z = detail::minimise_from_origin(opt, [&](const double* x) { return ctx.total(x); });
  return {ctx.t_1 + z[0] * ctx.h, ctx.t_2 + z[1] * ctx.h};
}

}  // namespace

ModelReturnPlanner::ModelReturnPlanner(const GravityModel& g, const KeplerState& nominal_at_tca,
                                       const ReturnWindow& window, const ModelReturnOptions& options)
    : gravity_(g),
      nominal_(nominal_at_tca),
      window_(window),
      options_(options),
      reference_((window.validate(), options.validate(), g), nominal_at_tca, 0.0, window.end_after_tca_s,
                 options.node_step_s, options.propagation) {
  const double period = osculating_period_s(nominal_at_tca, g.mu_m3ps2);
  const auto& s = options_.search;
  intervals_ = std::max(s.min_grid_intervals,
                        static_cast<int>(std::ceil(window_.length_s() / period * s.grid_points_per_period)));
  if (intervals_ > s.max_grid_intervals)
    throw invalid_argument("the return window (" + detail::format_value(window_.length_s() / period) +
                           " orbits) needs " + std::to_string(intervals_) + " grid intervals, more than " +
                           std::to_string(s.max_grid_intervals));
  const double h = window_.length_s() / intervals_;
  phi_.resize(static_cast<std::size_t>(intervals_) + 1);
  for (int k = 0; k <= intervals_; ++k) reference_.interpolated_state(window_.start_after_tca_s + k * h, &phi_[k]);
}

namespace {

/// Step 1: the grid pair (i < j) of least linear cost, {-1, -1} when every transfer is singular.
std::pair<int, int> best_on_grid(const std::vector<Matrix6d>& phi, int intervals, const Vector6d& d) {
  double best = infinity;
  int best_i = -1, best_j = -1;
  for (int i = 0; i < intervals; ++i)
    for (int j = i + 1; j <= intervals; ++j) {
      const double c = linear_return(phi[i], phi[j], d).cost;
      if (c < best) best = c, best_i = i, best_j = j;
    }
  return {best_i, best_j};
}

/// Step 3: Newton on the nonlinear position error at t_2 (Jacobian Phi_rv(t_2, t_1)) from the
/// linear return `lin`; fills out's manoeuvre (dv in each burn's own RTN frame), iterations and
/// arrival error. Throws where the propagation fails.
void newton_on_arrival(const ReferenceTrajectory& reference, const ModelReturnOptions& options, const Vector6d& d,
                       double t_1, double t_2, const LinearReturn& lin, ModelReturn& out) {
  const Vector6d d_1 = advance_deviation(reference, options, d, 0.0, t_1);
  const Eigen::FullPivLU<Matrix3d> lu(lin.phi_rv);
  Vector3d dv_1 = lin.dv_1;
  Vector6d d_2;
  for (;;) {
    Vector6d after_1 = d_1;
    after_1.tail<3>() += dv_1;
    d_2 = advance_deviation(reference, options, after_1, t_1, t_2);
    out.arrival_position_error_m = d_2.head<3>().norm();
    if (out.arrival_position_error_m <= options.position_tolerance_m ||
        out.newton_iterations >= options.max_newton_iterations)
      break;
    dv_1 -= lu.solve(Vector3d(d_2.head<3>()));
    ++out.newton_iterations;
  }
  const Vector3d dv_2 = -d_2.tail<3>();
  const KeplerState before_1 = with_deviation(reference, t_1, d_1);
  const KeplerState before_2 = with_deviation(reference, t_2, d_2);
  CwReturn& m = out.manoeuvre;
  m.t_1_after_tca_s = t_1;
  m.t_2_after_tca_s = t_2;
  m.dv_1_mps = rtn_to_inertial(before_1.r_m, before_1.v_mps).transpose() * dv_1;
  m.dv_2_mps = rtn_to_inertial(before_2.r_m, before_2.v_mps).transpose() * dv_2;
  m.dv_total_mps = dv_1.norm() + dv_2.norm();
}

}  // namespace

ModelReturn ModelReturnPlanner::plan(const KeplerState& manoeuvred) const {
  ModelReturn out;
  Vector6d d;
  d << manoeuvred.r_m - nominal_.r_m, manoeuvred.v_mps - nominal_.v_mps;
  if (d.squaredNorm() == 0.0) {
    out.manoeuvre = {window_.start_after_tca_s, window_.end_after_tca_s, Vector3d::Zero(), Vector3d::Zero(), 0.0};
    out.status = SolveStatus::ok;
    out.message = "no deviation from the nominal trajectory: no return burns";
    return out;
  }
  // 1. The linear cost on the (t_1, t_2) grid.
  const double h = window_.length_s() / intervals_;
  const auto [best_i, best_j] = best_on_grid(phi_, intervals_, d);
  if (best_i < 0) {
    out.message = "no usable transfer on the return-time grid (every Phi_rv(t_2, t_1) singular)";
    return out;
  }
  // 2. BOBYQA around the grid's best.
  const TimeRefinement ctx{&reference_, d, window_.start_after_tca_s + best_i * h,
                           window_.start_after_tca_s + best_j * h, h};
  const auto [t_1, t_2] = refine_times(ctx, window_);
  Matrix6d phi_1, phi_2;
  reference_.interpolated_state(t_1, &phi_1);
  reference_.interpolated_state(t_2, &phi_2);
  const LinearReturn lin = linear_return(phi_1, phi_2, d);
  out.linear_total_mps = lin.cost;
  // 3. Newton on the nonlinear arrival.
  try {
    newton_on_arrival(reference_, options_, d, t_1, t_2, lin, out);
  } catch (const std::exception& e) {
    out.message = std::string("the nonlinear propagation of the return failed: ") + e.what();
    return out;
  }
  std::ostringstream why;
  why << "linear return with the model's transition matrix (grid " << intervals_ << " x " << intervals_ << " of " << h
      << " s, then BOBYQA), Newton on the nonlinear arrival: " << out.newton_iterations << " steps, arrival error "
      << out.arrival_position_error_m << " m";
  const bool met = out.arrival_position_error_m <= options_.position_tolerance_m;
  out.status = met ? SolveStatus::ok : SolveStatus::uncertified;
  if (!met) why << " > " << options_.position_tolerance_m << " m (not converged)";
  out.message = why.str();
  return out;
}

}  // namespace cavoid
