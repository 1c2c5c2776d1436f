// Links the installed cavoid and checks one closed-form point against NLopt.
#include <cavoid/cavoid.hpp>
#include <cmath>
#include <cstdio>

int main() {
  const auto orbit = cavoid::CircularOrbit::from_altitude(800e3);
  const cavoid::ProximityBox box{cavoid::Vector3d(200.0, 1000.0, 1000.0)};
  const double t = 24.0 * 3600.0;
  const auto exact = cavoid::box_exit_min_dv(orbit, t, box);
  const cavoid::BoxExitCriterion criterion(box);
  const cavoid::CwTransitionModel model(orbit);
  const auto solved = cavoid::solve_nlopt(model, criterion, {cavoid::BurnWindow::at(t)});
  std::printf("cavoid %s: dv_min = %.9g m/s (%s face), nlopt %s %.9g m/s\n", CAVOID_VERSION_STRING, exact.dv_norm_mps,
              cavoid::axis_name(exact.exit_axis), cavoid::status_name(solved.status), solved.dv_norm_mps);
  return solved.status == cavoid::SolveStatus::ok && std::abs(solved.dv_norm_mps / exact.dv_norm_mps - 1.0) < 1e-6 ? 0
                                                                                                                   : 1;
}
