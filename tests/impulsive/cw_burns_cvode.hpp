#pragma once
// Test helper: the CW equations integrated by CVODE through a sequence of impulses, an
// independent check of plans whose burns come from the STM's closed forms.

#include <utility>
#include <vector>

#include "cavoid/core/eigen_types.hpp"
#include "cavoid/numerics/cvode_integrator.hpp"
#include "cavoid/relative/cw.hpp"

namespace cavoid::test {

/// CVODE tolerances for these integrations (Adams; a few tens of orbits at most).
inline constexpr double cw_burns_cvode_tolerance = 1e-13;

/// One impulse [m/s] at t_s seconds relative to TCA (negative before it).
struct Leg {
  double t_s;
  Vector3d dv;
};

inline void cw_rhs(double n, const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> ydot) {
  ydot = cw_derivative<double>(y, n);
}

/// Integrates the CW equations (mean motion n) from rest at the reference through the burns
/// (applied as velocity jumps; the first is before TCA, the others at or after it); returns
/// the state at TCA and after the last burn.
inline std::pair<Vector6d, Vector6d> integrate_burns(double n, const std::vector<Leg>& legs) {
  CvodeOptions options;
  options.relative_tolerance = cw_burns_cvode_tolerance;
  options.absolute_tolerance = cw_burns_cvode_tolerance;
  Vector6d y = Vector6d::Zero();
  y.tail<3>() = legs.front().dv;
  CvodeIntegrator integrator([n](double, const auto& s, auto d) { cw_rhs(n, s, d); }, y, legs.front().t_s, options);
  integrator.advance_to(0.0);
  const Vector6d at_tca = integrator.state();
  double t = 0.0;
  for (std::size_t k = 1; k < legs.size(); ++k) {
    if (legs[k].t_s > t) integrator.advance_to(legs[k].t_s);
    y = integrator.state();
    y.tail<3>() += legs[k].dv;
    t = legs[k].t_s;
    integrator.reinitialise(t, y);
  }
  return {at_tca, integrator.state()};
}

}  // namespace cavoid::test
