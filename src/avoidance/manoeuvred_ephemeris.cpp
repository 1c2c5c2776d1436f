// The manoeuvred trajectory for an ephemeris; see manoeuvred_ephemeris.hpp.
#include "cavoid/avoidance/manoeuvred_ephemeris.hpp"

#include <cmath>

#include "cavoid/astro/gravity.hpp"
#include "cavoid/conjunction/encounter_geometry.hpp"
#include "cavoid/core/errors.hpp"

namespace cavoid {

std::vector<EphemerisPoint> manoeuvred_ephemeris(const BurnVerifier& verifier, double t, const Vector3d& dv,
                                                 double step_s, double t_after) {
  detail::require_positive("ephemeris step [s]", step_s);
  detail::require_non_negative("ephemeris end after TCA [s]", t_after);
  detail::require_non_negative("burn time before TCA [s]", t);
  const double span = t + t_after;
  if (!(span / step_s < max_ephemeris_points))
    detail::throw_invalid("ephemeris points", span / step_s, "must be below 1e6 (a larger step is needed)");
  KeplerState s = verifier.reference().state(-t);  // exact to CVODE's tolerance
  s.v_mps += rtn_to_inertial(s.r_m, s.v_mps) * dv;
  PropagationOptions options;
  options.relative_tolerance = 1e-13;
  options.absolute_tolerance = 1e-14;
  std::vector<EphemerisPoint> out;
  out.push_back({-t, s});
  const int n = static_cast<int>(std::ceil(span / step_s - 1e-9));
  double tau = -t;
  for (int k = 1; k <= n; ++k) {
    const double next = k == n ? t_after : -t + k * step_s;
    s = propagate_gravity(verifier.options().gravity, s, next - tau, options);
    tau = next;
    out.push_back({tau, s});
  }
  return out;
}

}  // namespace cavoid
