#pragma once
/// @file shielded_flight.hpp
/// Exact flight of constant-charge phases under the Debye-shielded Coulomb force, without
/// an ODE: with the charge product fixed, the relative motion (Wang & Schaub Eq. 5,
/// rddot = -mu (1 + r/lambda) e^{-r/lambda} r / r^3) is a central-force problem with the
/// Yukawa potential U(r) = -mu e^{-r/lambda} / r (dU/dr = mu (1 + r/lambda) e^{-r/lambda} / r^2),
/// so energy E = v^2/2 + U(r) and angular momentum h = |r x v| are conserved and
///     r^2 rdot^2 = F(r) = 2 E r^2 + 2 mu r e^{-r/lambda} - h^2,
///     t = int r dr / sqrt(F),     theta = int h dr / (r sqrt(F)).
/// The inverse square root at the turning points is removed by a substitution:
///  * unbound phases (one turning point r_p): r = r_p + s^2, s in R (s < 0 approaching);
///  * bound phases (r_p <= r <= r_a): r = (r_a + r_p)/2 - (r_a - r_p)/2 cos psi, psi in R;
/// and F / (r - r_p) (and F / (r - r_a)) is evaluated in a form without cancellation
/// (expm1), so the integrands are smooth, even functions of s or psi, integrated by adaptive
/// Gauss-Kronrod (numerics/quadrature.hpp) through the turning point without special cases.
/// The end of a phase is where the elapsed time equals the duration: a safeguarded Newton
/// root find (numerics/roots.hpp) on s or psi whose derivative is the integrand itself.
///
/// Where it loses accuracy: near-circular phases ((r_a - r_p)/(r_a + r_p) below
/// ShieldedFlightOptions::near_circular_eccentricity), where the energy no longer resolves
/// the radial excursion (the error grows like eps / e); those phases are flown by CVODE
/// instead (method = PhaseMethod::cvode_near_circular), or without shielding by the conic
/// (PhaseMethod::conic_near_circular). Grazing turning points (F'(r_p) ~ 0,
/// r_p near the top of the effective-potential barrier) locate r_p only to about
/// sqrt(eps) relative; see docs/wang-schaub-reproduction.md.
///
/// lambda = inf gives Kepler motion (the conic of astro/conic.hpp); a lambda much smaller
/// than the separation makes e^{-r/lambda} underflow to 0 and the motion a straight line.

#include <functional>

#include "cavoid/astro/conic.hpp"
#include "cavoid/electrostatic/charge_schedule.hpp"
#include "cavoid/electrostatic/charged_simulation.hpp"
#include "cavoid/numerics/cvode_integrator.hpp"
#include "cavoid/numerics/quadrature.hpp"

namespace cavoid {

struct ShieldedFlightOptions {
  /// Tolerance of each time/angle quadrature (relative, component-wise).
  QuadratureTolerance quadrature{1e-14 * 2.0, 0.0, 64};
  /// Phases with (r_a - r_p) / (r_a + r_p) below this go to CVODE (see the file comment):
  /// at e = 1e-3 the quadrature's energy-limited error is ~ eps / e ~ 2e-13 relative.
  double near_circular_eccentricity = 1e-3;
  /// CVODE settings for near-circular phases (Cowell form).
  CvodeOptions near_circular_cvode{1e-13, 1e-15, 1000000, 0};

  /// Throws cavoid::invalid_argument for a tolerance outside its domain.
  void validate() const;
};

enum class PhaseMethod {
  quadrature,           ///< energy / angular-momentum quadrature
  cvode_near_circular,  ///< near-circular phase: CVODE (Cowell) with near_circular_cvode
  conic_near_circular,  ///< near-circular phase without shielding: the Kepler conic (astro/conic.hpp)
};

const char* phase_method_name(PhaseMethod method);

/// One constant-charge phase flown for a duration.
struct ShieldedPhase {
  KeplerState at_end;
  /// Closest approach in the phase [m] (a periapsis inside it, or an end) and its time
  /// from the phase start [s].
  double r_min_m;
  double t_r_min_s;
  /// Conserved energy [m^2/s^2] and angular momentum [m^2/s]; turning points [m]
  /// (apoapsis +inf for an unbound phase).
  double energy_m2ps2;
  double h_m2ps;
  double periapsis_m;
  double apoapsis_m;
  PhaseMethod method;
  /// Integrand evaluations (quadrature method).
  int evaluations;
};

/// Flies the relative state `start` for duration_s [s] >= 0 under mu [m^3/s^2] (either sign,
/// non-zero; Eq. 6) and Debye length debye_length_m (> 0, inf for none).
/// Throws cavoid::invalid_argument for non-finite input, mu = 0, a non-positive or NaN
/// Debye length, a negative duration, r = 0 or rectilinear motion (h = 0: no plane);
/// cavoid::convergence_error if a quadrature or root find fails its tolerance.
ShieldedPhase propagate_shielded_phase(const KeplerState& start, double mu_m3ps2, double debye_length_m,
                                       double duration_s, const ShieldedFlightOptions& options = {});

/// The three-phase schedule flown by quadrature from its point A (the counterpart of
/// simulate_schedule in charged_simulation.hpp, with the same meanings).
struct ShieldedFlight {
  double r_min_m;
  double t_r_min_from_A_s;
  KeplerState at_B, at_C, at_E;
  /// Angle between the velocity at E and at A [deg]; |v_E| - |v_A| [m/s].
  double exit_angle_deg;
  double exit_speed_change_mps;
  ShieldedPhase phases[3];
};

/// Throws as propagate_shielded_phase.
ShieldedFlight fly_schedule_shielded(const ChargeSchedule& schedule, double debye_length_m,
                                     const ShieldedFlightOptions& options = {});

/// The two ways cavoid flies a schedule under shielding: the quadrature of this file (the
/// default) and CVODE (charged_simulation.hpp), kept as the independent check.
enum class FlightIntegrator { quadrature, cvode };

/// "quadrature" or "cvode".
const char* flight_integrator_name(FlightIntegrator integrator);

/// The quadrature flight in the form simulate_schedule returns (steps = 0).
SimulationResult to_simulation_result(const ShieldedFlight& flight);

/// Flies `schedule` at lambda_d by the chosen method; `cvode` is used by the CVODE method
/// (its sampling included), `quadrature` by the other. Throws as the method does.
SimulationResult fly_schedule(const ChargeSchedule& schedule, double debye_length_m, FlightIntegrator integrator,
                              const SimulationOptions& cvode = {}, const ShieldedFlightOptions& quadrature = {});

/// The quadrature flight with samples, as simulate_schedule gives them: for each phase its
/// start, every sample_interval_s [s] (> 0) after it, its closest approach when a periapsis
/// lies inside it, and its end, in time order, to on_sample. Each sample is propagated from
/// its phase's start (no accumulation). Throws cavoid::invalid_argument for an interval that
/// is not finite and > 0.
SimulationResult sample_schedule_shielded(const ChargeSchedule& schedule, double debye_length_m,
                                          double sample_interval_s,
                                          const std::function<void(const TrajectorySample&)>& on_sample,
                                          const ShieldedFlightOptions& options = {});

}  // namespace cavoid
