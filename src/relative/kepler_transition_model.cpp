// The exact two-body linear map of an impulse; see kepler_transition_model.hpp.
#include "cavoid/relative/kepler_transition_model.hpp"

#include <string>

#include "cavoid/core/errors.hpp"
#include "stm_impulse_maps.hpp"

namespace cavoid {

Matrix3d rtn_axes(const Vector3d& r_m, const Vector3d& v_mps) {
  Matrix3d m;
  m.col(0) = r_m.normalized();
  m.col(2) = r_m.cross(v_mps).normalized();
  m.col(1) = m.col(2).cross(m.col(0));
  return m;
}

KeplerTransitionModel::KeplerTransitionModel(const KeplerState& state_at_tca, double mu_m3ps2,
                                             double min_periapsis_radius_m)
    : tca_(state_at_tca), mu_(mu_m3ps2), conic_() {
  detail::require_positive("mu_m3ps2", mu_m3ps2);
  conic_ = conic_from_state(state_at_tca, mu_m3ps2);  // throws for non-finite or rectilinear states
  if (conic_.type != ConicType::ellipse)
    detail::throw_invalid("eccentricity of the manoeuvring object's orbit", conic_.e,
                          std::string("must be < 1 (the orbit is a ") + conic_type_name(conic_.type) +
                              "): the Kepler and J2 maps are for bound orbits");
  const double rp = conic_.periapsis_radius_m();
  if (rp < min_periapsis_radius_m)
    detail::throw_invalid("periapsis radius [m] of the manoeuvring object's orbit", rp,
                          "must be >= " + detail::format_value(min_periapsis_radius_m) +
                              " m (the Earth's equatorial radius): the orbit passes below the surface");
  rtn_tca_ = rtn_axes(state_at_tca.r_m, state_at_tca.v_mps);
}

ImpulseMaps KeplerTransitionModel::maps(double t_before_tca_s) const {
  detail::require_finite("t_before_tca_s", t_before_tca_s);
  const KeplerStm back = kepler_stm(tca_, mu_, -t_before_tca_s);  // Phi(b, TCA)
  const Vector3d w = back.state.r_m.cross(back.state.v_mps) / back.state.r_m.squaredNorm();
  return detail::impulse_maps_of_stm(back.phi, rtn_tca_, rtn_axes(back.state.r_m, back.state.v_mps), w);
}

ImpulseMaps detail::impulse_maps_of_stm(const Matrix6d& phi_b_tca, const Matrix3d& rtn_tca, const Matrix3d& rtn_b,
                                        const Vector3d& w) {
  const Matrix3d& m_b = rtn_b;
  const Matrix3d a = phi_b_tca.topLeftCorner<3, 3>(), b = phi_b_tca.topRightCorner<3, 3>();
  const Matrix3d d = phi_b_tca.bottomRightCorner<3, 3>();
  const Matrix3d phi_rv = -b.transpose(), phi_vv = a.transpose(), phi_rr = d.transpose();  // of Phi(TCA, b)
  Matrix3d w_cross;
  w_cross << 0.0, -w(2), w(1), w(2), 0.0, -w(0), -w(1), w(0), 0.0;
  ImpulseMaps out;
  out.position = rtn_tca.transpose() * phi_rv * m_b;
  out.velocity = rtn_tca.transpose() * phi_vv * m_b;
  out.position_rate = rtn_tca.transpose() * (phi_rr * m_b - phi_rv * w_cross * m_b);
  return out;
}

}  // namespace cavoid
