#include "cavoid/electrostatic/charged_simulation.hpp"

#include <cmath>

namespace cavoid {

void charged_relative_derivative(double mu, double debye, const Eigen::Ref<const Eigen::VectorXd>& y,
                                 Eigen::Ref<Eigen::VectorXd> ydot) {
  const Vector3d r = y.head<3>();
  ydot.head<3>() = y.tail<3>();
  ydot.tail<3>() = charged_relative_acceleration<double>(r, mu, debye);
}

namespace {

/// States sampled for the minimum separation in a circular phase (see simulate_schedule).
constexpr int circular_phase_samples = 512;

/// The analytic conic of one phase, queried at a time since the phase began.
struct ReferenceConic {
  Conic conic;
  double t0_from_periapsis;
  KeplerState at(double t) const {
    return state_at_true_anomaly(conic, true_anomaly_at_time(conic, t0_from_periapsis + t));
  }
};

/// Encke perturbation: a(r_ref + delta) - a_kepler(r_ref), with both the shielding term and
/// the Kepler difference written so that they vanish exactly with delta = 0, lambda = inf.
Vector3d encke_acceleration(double mu, double debye, const Vector3d& r_ref, const Vector3d& delta) {
  const Vector3d r = r_ref + delta;
  const double rn = r.norm(), ref = r_ref.norm();
  const Vector3d kepler_difference = r / (rn * rn * rn) - r_ref / (ref * ref * ref);
  return -mu * (kepler_difference + debye_factor_minus_one(rn, debye) * r / (rn * rn * rn));
}

}  // namespace

SimulationResult simulate_schedule(const ChargeSchedule& schedule, double debye_length_m,
                                   const SimulationOptions& options) {
  if (std::isnan(debye_length_m) || !(debye_length_m > 0.0))
    detail::throw_invalid("debye_length_m", debye_length_m, "must be > 0 (inf for no shielding)");
  const struct {
    double mu, duration;
  } phases[3] = {{schedule.mu_I_m3ps2, schedule.t_B_s},
                 {schedule.mu_II_m3ps2, schedule.t_II_s},
                 {schedule.mu_III_m3ps2, schedule.t_III_s}};
  const bool encke = options.formulation == Formulation::encke;
  for (const auto& phase : phases) {
    detail::require_non_negative("phase duration [s]", phase.duration);
    detail::require_finite("phase mu [m^3/s^2]", phase.mu);
    if (phase.mu == 0.0) throw invalid_argument("phase mu = 0: a charged phase needs a non-zero charge product");
  }
  detail::require_non_negative("sample_interval_s", options.sample_interval_s);
  for (int i = 0; i < 3; ++i) {
    detail::require_finite("state at A: position [m]", schedule.at_A.r_m(i));
    detail::require_finite("state at A: velocity [m/s]", schedule.at_A.v_mps(i));
  }

  double mu = phases[0].mu;
  double t_phase = 0.0;  // phase start (from A)
  ReferenceConic reference{conic_from_state(schedule.at_A, mu), 0.0};
  // Full relative state from the integrated one (Encke: deviation; Cowell: the state).
  auto full_state = [&](double t, const Eigen::Ref<const Eigen::VectorXd>& y) {
    if (!encke) return KeplerState{y.head<3>(), y.tail<3>()};
    const KeplerState ref = reference.at(t - t_phase);
    return KeplerState{ref.r_m + y.head<3>(), ref.v_mps + y.tail<3>()};
  };

  Eigen::VectorXd y(6);
  if (encke) {
    y.setZero();
  } else {
    y << schedule.at_A.r_m, schedule.at_A.v_mps;
  }
  CvodeIntegrator integrator(
      [&](double t, const Eigen::Ref<const Eigen::VectorXd>& s, Eigen::Ref<Eigen::VectorXd> d) {
        if (!encke) return charged_relative_derivative(mu, debye_length_m, s, d);
        const Vector3d r_ref = reference.at(t - t_phase).r_m;
        d.head<3>() = s.tail<3>();
        d.tail<3>() = encke_acceleration(mu, debye_length_m, r_ref, s.head<3>());
      },
      y, 0.0, options.cvode);
  integrator.set_root_functions(
      1, [&](double t, const Eigen::Ref<const Eigen::VectorXd>& s, Eigen::Ref<Eigen::VectorXd> g) {
        const KeplerState k = full_state(t, s);
        g(0) = k.r_m.dot(k.v_mps);  // r . v = 0 at closest (and farthest) approach
      });

  SimulationResult result{};
  result.r_min_m = schedule.at_A.r_m.norm();
  auto note = [&](int phase) {
    const KeplerState k = full_state(integrator.time(), integrator.state());
    const double r = k.r_m.norm();
    if (r < result.r_min_m) result.r_min_m = r, result.t_r_min_from_A_s = integrator.time();
    if (options.sample_interval_s > 0.0 && options.on_sample) options.on_sample({integrator.time(), phase, k});
  };
  long steps = 0;
  for (int k = 0; k < 3; ++k) {
    if (k > 0) {
      // The force switches: restart CVODE (and, for Encke, re-base on the new phase's conic).
      const KeplerState start = full_state(integrator.time(), integrator.state());
      mu = phases[k].mu;
      t_phase = integrator.time();
      Eigen::VectorXd y0(6);
      if (encke) {
        const Conic conic = conic_from_state(start, mu);
        reference = {conic, time_from_periapsis_s(conic, true_anomaly(conic, start.r_m))};
        y0.setZero();
      } else {
        y0 << start.r_m, start.v_mps;
      }
      steps += integrator.steps();
      integrator.reinitialise(t_phase, y0);
    } else if (encke) {
      reference.t0_from_periapsis =
          time_from_periapsis_s(reference.conic, true_anomaly(reference.conic, schedule.at_A.r_m));
    }
    note(k + 1);
    const double t_end = t_phase + phases[k].duration;
    // A circular phase (the circular branch's Phase II) has r . v identically zero without
    // shielding, which CVODE's root finder rejects; there the minimum is taken over
    // circular_phase_samples evenly spaced states instead.
    const Conic phase_conic = conic_from_state(full_state(integrator.time(), integrator.state()), mu);
    const bool circular = phase_conic.type == ConicType::ellipse && phase_conic.e < 1e-6;
    const double dense = circular ? phases[k].duration / circular_phase_samples : 0.0;
    const double interval = options.sample_interval_s > 0.0
                                ? (dense > 0.0 ? std::min(dense, options.sample_interval_s) : options.sample_interval_s)
                                : dense;
    double next_sample = interval > 0.0 ? t_phase + interval : t_end;
    while (integrator.time() < t_end) {
      const double target = std::min(next_sample, t_end);
      const bool at_root = circular ? (integrator.advance_to(target), false) : integrator.advance_to_root_or(target);
      note(k + 1);
      // On a nearly circular orbit (the circular branch under shielding) r . v is so flat that
      // the root finder can land on an exact 0 that is still 0 a rounding step later, and
      // CVODE's next call then fails (CV_ILL_INPUT, "root found at and very near t").
      // Restarting at the root makes CVODE treat such a zero as at a start (cvRcheck1: the
      // root function rests inactive until it moves off zero) instead.
      if (at_root) {
        steps += integrator.steps();  // the restart zeroes CVODE's count
        integrator.reinitialise(integrator.time(), Eigen::VectorXd(integrator.state()));
      }
      if (!at_root && target == next_sample) next_sample += interval;
    }
  }
  steps += integrator.steps();
  result.at_E = full_state(integrator.time(), integrator.state());
  const Vector3d v0 = schedule.at_A.v_mps, v1 = result.at_E.v_mps;
  result.exit_angle_deg = std::atan2(v1.cross(v0).norm(), v1.dot(v0)) * 180.0 / constants::pi;
  result.exit_speed_change_mps = v1.norm() - v0.norm();
  result.steps = steps;
  return result;
}

}  // namespace cavoid
