#pragma once
// The return-to-reference options shared by cavoid-sweep and cavoid-cdm plan
// (--restitution-after-h, --restitution-within-h, --optimise-total) and their checks.
#include <CLI/CLI.hpp>
#include <cmath>
#include <optional>
#include <string>

#include "cavoid/avoidance/restitution.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/impulsive/box_exit.hpp"
#include "cavoid/io/csv_writer.hpp"
#include "cli_validators.hpp"

namespace cavoid::cli {

/// The options as typed, and the options themselves (to quote what the user typed).
struct RestitutionOptionInputs {
  std::optional<double> after_h, within_h;
  bool optimise_total = false;
  CLI::Option* after = nullptr;
  CLI::Option* within = nullptr;

  bool requested() const { return after_h.has_value(); }
};

inline void add_restitution_options(CLI::App& app, RestitutionOptionInputs& in) {
  in.after = app.add_option("--restitution-after-h", in.after_h,
                            "Add the return to the reference: its first burn no earlier than this many hours "
                            "after TCA (>= 0; needs --restitution-within-h)")
                 ->check(finite_number);
  in.within = app.add_option("--restitution-within-h", in.within_h,
                             "... and its second burn no later than --restitution-after-h + this many hours after "
                             "TCA (> 0)")
                  ->check(finite_number);
  in.after->needs(in.within);
  in.within->needs(in.after);
  app.add_flag("--optimise-total", in.optimise_total,
               "Make the avoidance burn the one that minimises avoidance + return delta-v (needs the "
               "--restitution options)")
      ->needs(in.after);
}

/// The return window after TCA, as typed; throws cavoid::invalid_argument (exit 2) for a
/// return before TCA or an empty window. Call only when requested().
inline ReturnWindow checked_return_window(const RestitutionOptionInputs& in) {
  if (*in.after_h < 0.0)
    throw invalid_argument("--restitution-after-h " + typed_value(in.after, *in.after_h) +
                           " is before TCA: the return starts after the conjunction, so it must be >= 0");
  if (!(*in.within_h > 0.0))
    throw invalid_argument("--restitution-within-h " + typed_value(in.within, *in.within_h) +
                           " gives an empty return window: both return burns must fit in it, so it must be > 0");
  const ReturnWindow w = ReturnWindow::after_within(*in.after_h * 3600.0, *in.within_h * 3600.0);
  if (!std::isfinite(w.start_after_tca_s))
    throw invalid_argument("--restitution-after-h " + typed_value(in.after, *in.after_h) +
                           " is too large: the return's start in seconds after TCA is not a finite number");
  if (!std::isfinite(w.end_after_tca_s))
    throw invalid_argument("--restitution-within-h " + typed_value(in.within, *in.within_h) +
                           " is too large: the return's end in seconds after TCA is not a finite number");
  if (!(w.end_after_tca_s > w.start_after_tca_s))
    throw invalid_argument("--restitution-within-h " + typed_value(in.within, *in.within_h) +
                           " is too short to be told apart from --restitution-after-h " +
                           typed_value(in.after, *in.after_h) + " in double precision: the window must be longer");
  return w;
}

/// Throws cavoid::invalid_argument naming --restitution-within-h when the window needs more
/// grid intervals than the return search allows; `what` (e.g. "leo: ") precedes the reason.
inline void check_return_grid(const RestitutionOptionInputs& in, const CircularOrbit& orbit, const ReturnWindow& w,
                              const ReturnSearchOptions& search, const std::string& what = "") {
  // The same phase limit as the burns (max_burn_phase_rad): beyond it n t has no precision
  // (without it --restitution-after-h 1e9 returned at 0.73 c; the sweep's return phase
  // exceeded its own limit).
  const double end_phase = orbit.mean_motion_radps() * w.end_after_tca_s;
  if (!(end_phase <= max_burn_phase_rad))
    throw invalid_argument("--restitution-after-h " + typed_value(in.after, *in.after_h) +
                           " with --restitution-within-h " + typed_value(in.within, *in.within_h) + ": " + what +
                           "the orbit phase n t = " + format_shortest(end_phase) +
                           " rad at the end of the return window exceeds " + format_shortest(max_burn_phase_rad) +
                           " rad, beyond which n t loses its precision");
  try {
    return_grid_intervals(orbit, w, search);
  } catch (const invalid_argument& e) {
    throw invalid_argument("--restitution-within-h " + typed_value(in.within, *in.within_h) + ": " + what + e.what() +
                           "; use a shorter window");
  }
}

}  // namespace cavoid::cli
