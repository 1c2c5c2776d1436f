#include "cavoid/electrostatic/debye_compensation.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace cavoid {

double peak_charge_product_c2(const ChargeSchedule& s) {
  return std::max({std::abs(s.Q_I_c2), std::abs(s.Q_II_c2), std::abs(s.Q_III_c2)});
}

double mean_charge_product_c2(const ChargeSchedule& s) {
  return (s.t_B_s * std::abs(s.Q_I_c2) + s.t_II_s * std::abs(s.Q_II_c2) + s.t_III_s * std::abs(s.Q_III_c2)) /
         (s.t_B_s + s.t_II_s + s.t_III_s);
}

namespace {
using Vec5 = Eigen::Matrix<double, 5, 1>;
using Vec3 = Eigen::Vector3d;

struct Shooting {
  const ChargeSchedule& ideal;
  const ChargedPair& pair;
  double r_o, rho, debye;
  const CompensationOptions& options;
  Vec5 scale;  // t_B, mu_II, t_II, mu_III, t_III of the ideal plan

  ChargeSchedule schedule_for(const Vec5& x) const {
    ChargeSchedule s = ideal;
    s.t_B_s = x(0) * scale(0);
    s.mu_II_m3ps2 = x(1) * scale(1);
    s.t_II_s = x(2) * scale(2);
    s.mu_III_m3ps2 = x(3) * scale(3);
    s.t_III_s = x(4) * scale(4);
    s.Q_II_c2 = pair.charge_product_from_mu(s.mu_II_m3ps2);
    s.Q_III_c2 = pair.charge_product_from_mu(s.mu_III_m3ps2);
    return s;
  }

  Vec3 residual(const Vec5& x, SimulationResult* keep = nullptr) const {
    const ChargeSchedule s = schedule_for(x);
    if (!(s.t_B_s > 0 && s.t_II_s > 0 && s.t_III_s > 0))
      detail::throw_invalid("compensated duration [s]", std::min({s.t_B_s, s.t_II_s, s.t_III_s}), "must stay > 0");
    SimulationResult r = simulate_schedule(s, debye, options.simulation);
    const Vector3d h = ideal.at_A.r_m.cross(ideal.at_A.v_mps).normalized();
    const Vector3d v0 = ideal.at_A.v_mps, v1 = r.at_E.v_mps;
    const double signed_angle = std::atan2(v0.cross(v1).dot(h), v0.dot(v1));
    Vec3 f((r.r_min_m - rho) / rho, signed_angle, (r.at_E.r_m.norm() - r_o) / r_o);
    if (keep) *keep = std::move(r);
    return f;
  }
};
}  // namespace

CompensatedSchedule compensate_debye(const ChargeSchedule& ideal, const ChargedPair& pair, double r_o_m, double rho_m,
                                     double debye_length_m, const CompensationOptions& options) {
  pair.validate();
  detail::require_positive("r_o_m", r_o_m);
  detail::require_positive("gamma r_s [m]", rho_m);
  if (std::isnan(debye_length_m) || !(debye_length_m > 0.0))
    detail::throw_invalid("debye_length_m", debye_length_m, "must be > 0 (inf for no shielding)");
  Shooting shoot{ideal, pair, r_o_m, rho_m, debye_length_m, options, Vec5::Zero()};
  shoot.scale << ideal.t_B_s, ideal.mu_II_m3ps2, ideal.t_II_s, ideal.mu_III_m3ps2, ideal.t_III_s;
  Vec5 x = Vec5::Ones();
  CompensatedSchedule out{};
  Vec3 f = shoot.residual(x);
  int it = 0;
  for (; it < options.max_iterations && f.cwiseAbs().maxCoeff() > options.tolerance; ++it) {
    Eigen::Matrix<double, 3, 5> jacobian;
    for (int j = 0; j < 5; ++j) {
      Vec5 xp = x;
      xp(j) += options.jacobian_step;
      jacobian.col(j) = (shoot.residual(xp) - f) / options.jacobian_step;
    }
    // Minimum-norm Gauss-Newton step: dx = -J^T (J J^T)^-1 f.
    const Vec5 step = -jacobian.transpose() * (jacobian * jacobian.transpose()).ldlt().solve(f);
    // Backtrack if the full step does not reduce the residual (keeps durations positive too).
    double lambda = 1.0;
    bool improved = false;
    for (int k = 0; k < 20 && !improved; ++k, lambda *= 0.5) {
      try {
        const Vec3 trial = shoot.residual(x + lambda * step);
        if (trial.norm() < f.norm()) {
          x += lambda * step;
          f = trial;
          improved = true;
        }
      } catch (const invalid_argument&) {
      }
    }
    if (!improved) break;  // no step along the Gauss-Newton direction helps: report non-convergence
  }
  out.iterations = it;
  out.residual = f.cwiseAbs().maxCoeff();
  out.converged = out.residual <= options.tolerance;
  out.schedule = shoot.schedule_for(x);
  shoot.residual(x, &out.check);
  out.extra_J1_c2 = peak_charge_product_c2(out.schedule) - peak_charge_product_c2(ideal);
  out.extra_J2_c2 = mean_charge_product_c2(out.schedule) - mean_charge_product_c2(ideal);
  return out;
}

}  // namespace cavoid
