#pragma once
/// @file propellant.hpp
/// Rocket equation, memo Eqs. (7)-(9), for an impulsive burn. SI units.

#include <cmath>
#include <string>

#include "cavoid/core/constants.hpp"
#include "cavoid/core/errors.hpp"

namespace cavoid {

/// Propellant mass [kg] for dv_mps [m/s] given the post-burn mass m_f [kg]: memo Eq. (9),
/// m_p = m_f (exp(dv / v_e) - 1), evaluated with expm1 so tiny dv keeps every digit.
inline double propellant_from_final_mass_kg(double dv_mps, double exhaust_velocity_mps, double final_mass_kg) {
  detail::require_non_negative("dv_mps", dv_mps);
  detail::require_positive("exhaust_velocity_mps", exhaust_velocity_mps);
  detail::require_positive("final_mass_kg", final_mass_kg);
  return final_mass_kg * std::expm1(dv_mps / exhaust_velocity_mps);
}

/// Propellant mass [kg] for dv_mps given the pre-burn (wet) mass m_0 [kg]: from Eqs. (7)-(8),
/// m_p = m_0 (1 - exp(-dv / v_e)). This is the form to use when the current mass is known.
inline double propellant_from_initial_mass_kg(double dv_mps, double exhaust_velocity_mps, double initial_mass_kg) {
  detail::require_non_negative("dv_mps", dv_mps);
  detail::require_positive("exhaust_velocity_mps", exhaust_velocity_mps);
  detail::require_positive("initial_mass_kg", initial_mass_kg);
  return -initial_mass_kg * std::expm1(-dv_mps / exhaust_velocity_mps);
}

/// Memo Eq. (2): exhaust velocity [m/s] from specific impulse [s], v_e = I_sp g_0.
inline double exhaust_velocity_mps(double isp_s, double g0_mps2) {
  detail::require_positive("isp_s", isp_s);
  detail::require_positive("g0_mps2", g0_mps2);
  return isp_s * g0_mps2;
}

/// A thruster of the memo's Table 2 (thrusters.hpp has the catalogue).
struct Thruster {
  /// CLI name, e.g. "cold-gas".
  std::string name;
  /// The memo's row label, e.g. "Cold Gas".
  std::string label;
  /// Typical specific impulse range [s] (Table 2).
  double isp_min_s;
  double isp_max_s;

  /// Exhaust velocity range [m/s] with the memo's g_0 = 9.81 m/s^2 (Eq. 2).
  double exhaust_velocity_min_mps() const { return exhaust_velocity_mps(isp_min_s, constants::memo_g0_mps2); }
  double exhaust_velocity_max_mps() const { return exhaust_velocity_mps(isp_max_s, constants::memo_g0_mps2); }
};

/// Thruster and spacecraft mass: the propellant of a burn, at the thruster's maximum I_sp
/// (the memo's Table 2 upper end), from the mass before the burn (Eq. 8).
struct PropellantModel {
  Thruster thruster;
  /// Mass before the burn [kg].
  double mass_kg = 1.0;
  /// Propellant [kg] for dv_mps at the thruster's maximum I_sp.
  double propellant_kg(double dv_mps) const {
    return propellant_from_initial_mass_kg(dv_mps, thruster.exhaust_velocity_max_mps(), mass_kg);
  }
};

}  // namespace cavoid
