#pragma once
/// @file kepler_transition_model.hpp
/// The exact linearised two-body map about the manoeuvring object's actual orbit (any
/// e < 1), as a LinearTransitionModel: built from the object's inertial state at TCA.
///
/// With (r_b, v_b) the state t seconds before TCA (Kepler motion back from TCA) and
/// Phi(b, TCA) = [A, B; C, D] its transition matrix (astro/kepler_stm.hpp), the symplectic
/// inverse gives Phi(TCA, b) = [D^T, -B^T; -C^T, A^T]. An impulse dv in the RTN frame at the
/// burn (M_b, from (r_b, v_b)) changes the state at TCA by
///   position  M_tca^T (-B^T) M_b dv,  velocity  M_tca^T A^T M_b dv  (inertial, on RTN-at-TCA axes),
/// and, with d Phi_rv(TCA, tau) / d tau = -Phi_rr(TCA, tau) and d M_b / d tau = [w_b]x M_b
/// (w_b = r_b x v_b / r_b^2, the RTN frame's rate), the derivative with respect to t = -tau:
///   dB/dt = M_tca^T (D^T M_b - (-B^T) [w_b]x M_b).

#include <string>

#include "cavoid/astro/conic.hpp"
#include "cavoid/astro/kepler_stm.hpp"
#include "cavoid/core/eigen_types.hpp"
#include "cavoid/relative/linear_transition_model.hpp"

namespace cavoid {

/// The three matrices of one burn time, from one Kepler solve.
struct ImpulseMaps {
  Matrix3d position;       ///< B(t) [s]
  Matrix3d position_rate;  ///< dB/dt
  Matrix3d velocity;       ///< D(t)
};

/// Columns R, T, N of the RTN frame of (r, v) in the inertial frame (R = r/|r|, N along r x v).
Matrix3d rtn_axes(const Vector3d& r_m, const Vector3d& v_mps);

class KeplerTransitionModel final : public LinearTransitionModel {
 public:
  /// The manoeuvring object's inertial state at TCA. Throws cavoid::invalid_argument for a
  /// non-finite state, mu <= 0, an orbit that is not an ellipse (e >= 1), or a periapsis
  /// radius below min_periapsis_radius_m (default: the Earth's equatorial radius; the orbit
  /// would pass through the Earth).
  KeplerTransitionModel(const KeplerState& state_at_tca, double mu_m3ps2,
                        double min_periapsis_radius_m = constants::earth_equatorial_radius_m);

  std::string name() const override { return "kepler"; }
  Matrix3d position_from_impulse(double t_before_tca_s) const override { return maps(t_before_tca_s).position; }
  Matrix3d position_from_impulse_rate(double t_before_tca_s) const override {
    return maps(t_before_tca_s).position_rate;
  }
  Matrix3d velocity_from_impulse(double t_before_tca_s) const override { return maps(t_before_tca_s).velocity; }
  /// 1 / n, n = sqrt(mu / a^3) [s].
  double time_scale_s() const override { return 1.0 / conic_.mean_motion_radps(); }

  /// B, dB/dt and D from one Kepler solve.
  ImpulseMaps maps(double t_before_tca_s) const;
  const KeplerState& state_at_tca() const { return tca_; }
  const Conic& conic() const { return conic_; }
  double mu_m3ps2() const { return mu_; }

 private:
  KeplerState tca_;
  double mu_;
  Conic conic_;
  Matrix3d rtn_tca_;
};

}  // namespace cavoid
