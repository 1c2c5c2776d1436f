#pragma once
/// @file nlopt_cross_check.hpp
/// The NLopt cross-check of any planner's burn (burn.hpp: the box exit's closed form, one Pc,
/// several Pc), written once: an NLopt multistart solve (nlopt_planner.hpp) at the burn's time,
/// with the dynamics and criterion the caller gives (those the burn was planned with), and the
/// relative gap between the two |dv|. What cavoid-sweep --method both and cavoid-cdm plan
/// --nlopt report.

#include <limits>

#include "cavoid/avoidance/burn.hpp"
#include "cavoid/avoidance/nlopt_planner.hpp"
#include "cavoid/avoidance/tca_criterion.hpp"
#include "cavoid/relative/linear_transition_model.hpp"

namespace cavoid {

struct NloptCrossCheck {
  /// The solve at burn.t_before_tca_s. A status other than failed carries a finite |dv|: a
  /// non-finite NLopt result is marked failed and its message says so.
  NloptResult nlopt;
  /// |dv_nlopt| / |dv_burn| - 1 (nlopt_rel_gap): near 0 when the two agree; > 0 when NLopt's
  /// burn is the larger (a local minimum, or the planner's burn is the cheaper); < 0 when NLopt
  /// found a cheaper burn than the planner's. NaN when NLopt failed, or the burn carries no
  /// impulse (failed, blackout, not_needed) or a zero or non-finite one.
  double rel_gap = std::numeric_limits<double>::quiet_NaN();
};

/// solve_nlopt(model, criterion, {BurnWindow::at(burn.t_before_tca_s), dv_max_mps}, options)
/// compared with `burn`. The solve runs whatever the burn's status (a failed planner burn is
/// where an independent solve is most informative). An optimiser that does not converge is the
/// result's status, not an exception. Throws cavoid::invalid_argument for a burn time <= 0,
/// dv_max_mps <= 0 or bad options (as solve_nlopt), and whatever the criterion throws at a
/// point it cannot evaluate (PcCriterion: cavoid::convergence_error for a Pc that does not
/// converge).
NloptCrossCheck nlopt_cross_check(const Burn& burn, const LinearTransitionModel& model, const TcaCriterion& criterion,
                                  double dv_max_mps = 100.0, const NloptOptions& options = {});

}  // namespace cavoid
