// The "Using the library" example of README.md, verbatim between the markers, so that the
// install test compiles and runs it. Keep the two in step.
#include <cavoid/cavoid.hpp>
#include <cmath>
#include <cstdio>

int main() {
  // clang-format off
  // README example begins
  const auto orbit = cavoid::CircularOrbit::from_altitude(800e3);           // m; WGS-84 mu by default
  const cavoid::ProximityBox box{cavoid::Vector3d(200.0, 1000.0, 1000.0)};  // half sizes, m
  // Exact minimum for a burn 24 h before TCA:
  const auto exact = cavoid::box_exit_min_dv(orbit, 24 * 3600.0, box);
  // exact.dv_mps (radial, in-track, cross-track), exact.dv_norm_mps, exact.exit_axis

  // Best burn time in a window [1 h, 72 h] before TCA, exactly ...
  const cavoid::BurnWindow window{3600.0, 72 * 3600.0};  // s before TCA: nearest, earliest
  const auto best = cavoid::box_exit_window_optimum(orbit, window, box);
  // ... and by NLopt multistart, for any linear model and any TcaCriterion (the box is one):
  const cavoid::CwTransitionModel model(orbit);
  const cavoid::BoxExitCriterion criterion(box);
  const auto solved = cavoid::solve_nlopt(model, criterion, cavoid::ImpulsiveProblem{window});
  if (solved.status != cavoid::SolveStatus::ok) { /* solved.message says why */ }

  // Electrostatic: plan the Wang-Schaub schedule and fly it under Debye shielding.
  const auto plan = cavoid::plan_three_phase(cavoid::wang_schaub::eq65_state(), cavoid::wang_schaub::eq64_pair(),
                                             cavoid::wang_schaub::eq64_request());  // the paper's Eqs. (64)-(65)
  const auto flown = cavoid::simulate_schedule(plan, 50.0);  // lambda_d = 50 m
  // plan.t_B_s, plan.Q_II_c2, ...; flown.r_min_m, flown.exit_angle_deg
  // README example ends
  // clang-format on
  std::printf("readme example: dv %.6g m/s at 24 h, best %.6g m/s, nlopt %s %.6g m/s, Q_I %.6g C^2, r_min %.6g m\n",
              exact.dv_norm_mps, best.manoeuvre.dv_norm_mps, cavoid::status_name(solved.status), solved.dv_norm_mps,
              plan.Q_I_c2, flown.r_min_m);
  const bool agree = std::abs(solved.dv_norm_mps / best.manoeuvre.dv_norm_mps - 1.0) < 1e-6;
  return solved.status == cavoid::SolveStatus::ok && agree && flown.r_min_m > 0.0 ? 0 : 1;
}
