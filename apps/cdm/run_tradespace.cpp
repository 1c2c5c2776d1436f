#include "cdm/run_tradespace.hpp"

#include <algorithm>
#include <iostream>
#include <map>
#include <memory>

#include "cavoid/cavoid.hpp"
#include "cdm/common.hpp"
#include "cli_exit.hpp"
#include "output_file.hpp"
#include "output_guard.hpp"

namespace cavoid::cli::cdm {

namespace {

/// kepler, j2: the minimum burn of each burn time of the sweep verified by nonlinear propagation
/// and refined exactly as cavoid-cdm plan does it (BurnVerifier::refine with the linear slope),
/// keyed by the burn time [s]; a time without a burn (failed, blackout) has no entry.
struct VerifiedMinima {
  std::map<double, RefinedBurn> refined;
  /// The default dv axis: twice the largest refined |dv| of the certified (ok) minima, 1 m/s
  /// if there is none (as trade_space_dv_max for the linear ones), so that the verified
  /// minimum-dv line lies inside the grid.
  double dv_max_mps = 1.0;
};

VerifiedMinima verified_minima(const ExactAvoidancePlanner& planner, const BurnVerifier& verifier, const BurnWindow& w,
                               double step_s) {
  VerifiedMinima v;
  double dv_max = 0.0;
  sweep_avoidance(planner, w, step_s, std::nullopt, [&](const AvoidanceSweepRow& r) {
    const AvoidanceBurn& b = r.burn;
    if (!plan_has_burn(b.status)) return;
    const double slope = linear_violation_slope(planner.problem(), b.t_before_tca_s, b.dv_rtn_mps);
    const RefinedBurn& refined =
        v.refined.emplace(b.t_before_tca_s, verifier.refine(b.t_before_tca_s, b.dv_rtn_mps, slope)).first->second;
    if (b.status == PlanStatus::ok) dv_max = std::max(dv_max, 2.0 * refined.dv_rtn_mps.norm());
  });
  if (dv_max > 0.0) v.dv_max_mps = dv_max;
  return v;
}

}  // namespace

int run_tradespace(const TradespaceInputs& in) {
  if (in.files.size() > 1) throw invalid_argument("tradespace takes one FILE");
  refuse_output_over_inputs(in.out, in.files);
  const auto req = requirement(in);
  const auto w = window(in);
  detail::require_positive("--step-s", in.step_s);
  // The row limit up front (1.4e8 or 1e12 rows ran for hours): burn times x --dv-points.
  const double rows = BurnTimeGrid::count(w, in.step_s) * in.dv_points;
  if (!(rows <= static_cast<double>(constants::max_rows)))
    throw invalid_argument("tradespace would write " + format_shortest(rows) + " rows (" +
                           format_shortest(BurnTimeGrid::count(w, in.step_s)) +
                           " burn times from --from-h/--to-h/--step-s x --dv-points " + std::to_string(in.dv_points) +
                           "), more than the limit of " + std::to_string(constants::max_rows) + " rows per run");
  // A bad --out is reported before any work (it was after the whole computation).
  AtomicOutputFile file(in.out);
  const Conjunction c = read(in.files[0]);
  const Dynamics dynamics = plan_dynamics(in, false, "");
  check_from_h_for(dynamics, in);
  const double hbr = resolve_hbr(c, in.hbr_m);
  const AvoidanceProblem problem = make_problem(c, hbr, req, in.object, dynamics, w);
  check_from_h(problem, in);
  const ExactAvoidancePlanner planner(problem);
  int exit_status = exit_ok;
  // kepler, j2: each time's minimum burn verified and refined as plan does (docs/dynamics.md);
  // the grid itself stays the linear map's.
  std::unique_ptr<BurnVerifier> verifier;
  VerifiedMinima verified;
  if (dynamics != Dynamics::cw) {
    verifier = make_verifier(dynamics, c, hbr, req, in.object, w.t_max_before_tca_s, problem.shared_model());
    verified = verified_minima(planner, *verifier, w, in.step_s);
    for (const auto& [t, r] : verified.refined)
      if (!r.converged) {
        exit_status = exit_uncertified;
        std::cerr << program << ": t = " << t << " s: verification: " << r.message << "\n";
      }
  }
  // The dv axis: up to --dv-max-mps, or twice the largest minimum dv over the window (the
  // verified one with kepler/j2).
  const double dv_max = in.dv_max_mps ? *in.dv_max_mps
                        : verifier    ? verified.dv_max_mps
                                      : trade_space_dv_max(planner, w, in.step_s);
  CsvWriter csv(file.stream());
  for (const auto& col : trade_space_csv_columns()) csv.field(col);
  if (verifier)
    for (const auto& col : trade_space_verification_csv_columns()) csv.field(col);
  csv.end_row();
  trade_space(planner, w, in.step_s, dv_max, in.dv_points, [&](const TradeSpacePoint& p) {
    if (!p.minimum->usable()) exit_status = exit_uncertified;
    write_trade_space_csv_cells(csv, p);
    if (verifier) {
      const auto it = verified.refined.find(p.t_before_tca_s);
      const RefinedBurn* r = it == verified.refined.end() ? nullptr : &it->second;
      write_trade_space_csv_verification_cells(csv, dynamics_name(dynamics), r);
    }
    csv.end_row();
  });
  file.commit();
  return exit_status;
}

}  // namespace cavoid::cli::cdm
