// cavoid-sweep: minimum impulsive delta-v to leave the proximity box at TCA, swept over
// burn times before TCA (Gavigan 2013). Parses, checks, calls the library, writes CSV.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "cavoid/cavoid.hpp"
#include "cli_exit.hpp"
#include "cli_restitution.hpp"
#include "cli_validators.hpp"
#include "output_file.hpp"

namespace {

using cavoid::format_shortest;
using cavoid::cli::finite_positive;

// ---- Physical ranges of the inputs (documented in --help) ---------------------------

/// Mean Earth-Moon distance [km]: beyond it the Moon, not the Earth, dominates the motion,
/// and a circular Earth orbit is not a model of anything.
constexpr double max_altitude_km = 384400.0;
/// IAU 2015 nominal solar radius [km]: no central body one flies proximity operations
/// about is larger. Also keeps a, a^3 and n far inside double range.
constexpr double max_body_radius_km = 695700.0;
/// IAU 2015 nominal solar GM [km^3/s^2], for the same reason.
constexpr double max_mu_km3ps2 = 1.3271244e11;

/// Running summary of one regime's rows: memory independent of the number of rows.
struct Summary {
  std::size_t points = 0;
  double dv_at_from = 0.0, dv_at_to = 0.0, dv_max_seen = 0.0;
  double t_first_s = 0.0, t_last_s = 0.0;  ///< the burn times actually swept (the step may not reach --to-h)
  double dv_min_seen = std::numeric_limits<double>::infinity(), t_of_dv_min_seen = 0.0;
  std::size_t exit_counts[3] = {0, 0, 0};
  std::size_t nlopt_certified = 0;                ///< status ok
  std::size_t nlopt_unreachable = 0;              ///< proven: no manoeuvre within --dv-max-mps
  std::size_t nlopt_not_ok = 0;                   ///< uncertified, or failed without a proof
  double worst_gap = 0.0;                         ///< over certified points only
  double total_at_from = 0.0, total_at_to = 0.0;  ///< with a return: dv_total_mps
  std::size_t return_not_ok = 0;                  ///< return search uncertified

  void add(const cavoid::SweepRow& row) {
    if (row.restitution) {
      if (points == 0) total_at_from = row.restitution->dv_total_mps;
      total_at_to = row.restitution->dv_total_mps;
      if (row.restitution->status != cavoid::SolveStatus::ok) ++return_not_ok;
    }
    const double dv = row.exact.dv_norm_mps;
    if (points == 0) dv_at_from = dv, t_first_s = row.t_before_tca_s;
    dv_at_to = dv, t_last_s = row.t_before_tca_s;
    ++points;
    dv_max_seen = std::max(dv_max_seen, dv);
    if (dv < dv_min_seen) dv_min_seen = dv, t_of_dv_min_seen = row.t_before_tca_s;
    ++exit_counts[static_cast<int>(row.exact.exit_axis)];
    if (!row.nlopt) return;
    if (row.nlopt->status == cavoid::SolveStatus::ok) {
      ++nlopt_certified;
      worst_gap = std::max(worst_gap, std::abs(row.nlopt->dv_norm_mps / dv - 1.0));
    } else if (row.nlopt->proven_unreachable()) {
      ++nlopt_unreachable;
    } else {
      ++nlopt_not_ok;
    }
  }
};

struct Inputs {
  std::string regime = "both";
  std::optional<double> altitude_km;
  std::vector<double> box_km;
  double earth_radius_km = cavoid::constants::earth_equatorial_radius_m / 1e3;
  double mu_km3ps2 = cavoid::constants::gavigan_memo_earth_mu_m3ps2 / 1e9;
  cavoid::SweepSettings settings;
  double from_h = settings.window.t_max_before_tca_s / 3600.0;
  double to_h = settings.window.t_min_before_tca_s / 3600.0;
  std::string method = "both";
  std::string thruster;
  std::string out = "cavoid-sweep.csv";
  bool quiet = false;
  cavoid::cli::RestitutionOptionInputs restitution;
};

/// The options as registered, to quote what the user typed.
struct Options {
  CLI::Option *regime, *altitude, *box, *earth_radius, *mu, *from, *to, *step, *dv_max, *seed, *starts;
};

[[noreturn]] void bad(const std::string& message) { throw cavoid::invalid_argument(message); }

/// Option combinations that would silently ignore an option.
void check_combinations(const Inputs& in, const Options& o) {
  if (in.regime == "both" && (o.altitude->count() > 0 || o.box->count() > 0))
    bad(std::string(o.altitude->count() > 0 ? "--altitude-km " + o.altitude->results().back()
                                            : "--box-km " + o.box->results().back()) +
        " sets one orbit or box, but --regime is both (the default), whose LEO and GEO cases would both get it; "
        "choose one regime with --regime leo or --regime geo");
  if (in.method == "closed")
    for (const CLI::Option* nlopt_only : {o.dv_max, o.seed, o.starts})
      if (nlopt_only->count() > 0)
        bad(nlopt_only->get_name() + " " + nlopt_only->results().back() +
            " applies only to NLopt, but --method is closed; use --method nlopt or both, or drop it");
  if (in.to_h > in.from_h)
    bad("--to-h " + cavoid::cli::typed_value(o.to, in.to_h) + " is earlier than --from-h " +
        cavoid::cli::typed_value(o.from, in.from_h) +
        ": burns run from --from-h down to --to-h hours before TCA, so --to-h must not exceed --from-h");
}

/// Physical ranges of the scalar inputs, checked before anything is derived from them.
void check_ranges(const Inputs& in, const Options& o) {
  if (in.altitude_km && *in.altitude_km > max_altitude_km)
    bad("--altitude-km " + cavoid::cli::typed_value(o.altitude, *in.altitude_km) +
        " is beyond the Moon's mean distance (" + format_shortest(max_altitude_km) +
        " km), where an Earth orbit is not a model of anything");
  if (in.earth_radius_km > max_body_radius_km)
    bad("--earth-radius-km " + cavoid::cli::typed_value(o.earth_radius, in.earth_radius_km) +
        " is larger than the Sun (" + format_shortest(max_body_radius_km) + " km)");
  if (in.mu_km3ps2 > max_mu_km3ps2)
    bad("--mu-km3ps2 " + cavoid::cli::typed_value(o.mu, in.mu_km3ps2) + " is larger than the Sun's (" +
        format_shortest(max_mu_km3ps2) + " km^3/s^2)");
}

/// The orbit and box of each regime asked for, checked against each other and the window.
std::vector<cavoid::SweepCase> build_cases(const Inputs& in, const Options& o) {
  std::vector<cavoid::SweepCase> cases;
  for (const auto& preset : cavoid::regime_presets()) {
    if (in.regime != "both" && in.regime != preset.name) continue;
    cavoid::SweepCase c{preset.name, {}, preset.box};
    const double altitude_m = in.altitude_km ? *in.altitude_km * 1e3 : preset.altitude_m;
    c.orbit = cavoid::CircularOrbit::from_altitude(altitude_m, in.earth_radius_km * 1e3, in.mu_km3ps2 * 1e9);
    if (!in.box_km.empty()) c.box.half_size_m = cavoid::Vector3d(in.box_km[0], in.box_km[1], in.box_km[2]) * 1e3;
    const double a_km = c.orbit.semi_major_axis_m / 1e3;
    const double n = c.orbit.mean_motion_radps();
    if (!(std::isfinite(n) && n > 0.0))
      bad(c.regime + ": the orbit radius a = " + format_shortest(a_km) + " km (--earth-radius-km " +
          cavoid::cli::typed_value(o.earth_radius, in.earth_radius_km) + " plus the altitude) with --mu-km3ps2 " +
          cavoid::cli::typed_value(o.mu, in.mu_km3ps2) +
          " gives a mean motion n = sqrt(mu/a^3) = " + format_shortest(n) + " rad/s, outside double precision");
    for (int i = 0; i < 3; ++i)
      if (!(c.box.half_size_m(i) < c.orbit.semi_major_axis_m))
        bad(c.regime + ": box half size " + format_shortest(c.box.half_size_m(i) / 1e3) + " km (" +
            (in.box_km.empty() ? std::string("the regime's") : "--box-km " + o.box->results().back()) +
            ") is not smaller than the orbit radius a = " + format_shortest(a_km) +
            " km: linearised (CW) relative motion does not hold at that scale");
    const double phase = n * in.from_h * 3600.0;
    if (!(phase <= cavoid::max_burn_phase_rad))
      bad("--from-h " + cavoid::cli::typed_value(o.from, in.from_h) + ": " + c.regime + " orbit phase n t = " +
          format_shortest(phase) + " rad at the earliest burn exceeds " + format_shortest(cavoid::max_burn_phase_rad) +
          " rad, beyond which n t loses its precision (about 1.6e8 orbits)");
    try {  // the latest burn needs the largest impulse: below the speed of light, finite
      cavoid::box_exit_min_dv(c.orbit, in.to_h * 3600.0, c.box);
    } catch (const cavoid::invalid_argument& e) {
      bad("--to-h " + cavoid::cli::typed_value(o.to, in.to_h) + ": " + c.regime + ": " + e.what());
    }
    if (in.settings.restitution)  // the return search's grid must fit its limit
      cavoid::cli::check_return_grid(in.restitution, c.orbit, *in.settings.restitution,
                                     in.settings.restitution_options.return_search, c.regime + ": ");
    cases.push_back(c);
  }
  return cases;
}

/// Refuses up front a request beyond cavoid::max_sweep_points rows in all.
void check_row_limit(const Inputs& in, const Options& o, std::size_t regimes) {
  const double per_regime = cavoid::BurnTimeGrid::count({in.to_h * 3600.0, in.from_h * 3600.0}, in.settings.step_s);
  const double rows = per_regime * static_cast<double>(regimes);
  if (in.from_h > in.to_h && in.settings.step_s < 8.0 * std::numeric_limits<double>::epsilon() * in.from_h * 3600.0)
    bad("--step-s " + cavoid::cli::typed_value(o.step, in.settings.step_s) +
        " is too small to separate burn times near --from-h " + cavoid::cli::typed_value(o.from, in.from_h) +
        " in double precision (consecutive times would be equal)");
  if (!(rows <= static_cast<double>(cavoid::max_sweep_points)))
    bad("--step-s " + cavoid::cli::typed_value(o.step, in.settings.step_s) + " from --from-h " +
        cavoid::cli::typed_value(o.from, in.from_h) + " to --to-h " + cavoid::cli::typed_value(o.to, in.to_h) +
        " implies " + format_shortest(per_regime) + " burn times x " + std::to_string(regimes) +
        " regime(s) = " + format_shortest(rows) + " rows, more than the limit of " +
        std::to_string(cavoid::max_sweep_points) + " rows; use a larger --step-s or a shorter window");
}

/// The settings of the sweep from the inputs (checked), and its cases.
std::vector<cavoid::SweepCase> prepare(Inputs& in, const Options& o) {
  if (in.out.empty()) bad("--out '' is empty: give a file name, or '-' for standard output");
  check_combinations(in, o);
  check_ranges(in, o);
  cavoid::SweepSettings& settings = in.settings;
  if (in.restitution.requested()) settings.restitution = cavoid::cli::checked_return_window(in.restitution);
  settings.optimise_total = in.restitution.optimise_total;
  settings.method = in.method == "closed"  ? cavoid::SweepMethod::closed
                    : in.method == "nlopt" ? cavoid::SweepMethod::nlopt
                                           : cavoid::SweepMethod::both;
  if (!in.thruster.empty()) settings.thruster = cavoid::find_thruster(in.thruster);
  std::vector<cavoid::SweepCase> cases = build_cases(in, o);
  check_row_limit(in, o, cases.size());
  settings.window = {in.to_h * 3600.0, in.from_h * 3600.0};
  settings.validate();
  return cases;
}

/// Every case's rows, written to `output` as they are computed; one summary per case.
std::vector<Summary> sweep_cases(const std::vector<cavoid::SweepCase>& cases, const cavoid::SweepSettings& settings,
                                 bool show_progress, cavoid::AtomicOutputFile& output) {
  std::vector<Summary> summaries(cases.size());
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto& c = cases[i];
    Summary& summary = summaries[i];
    cavoid::run_sweep(
        c, settings,
        [&](const cavoid::SweepRow& row) {
          cavoid::write_sweep_csv_row(output.stream(), settings, row);
          summary.add(row);
        },
        [&](std::size_t done, std::size_t total) {
          if (show_progress && (done % 200 == 0 || done == total))
            std::fprintf(stderr, "\r%s: %zu/%zu burn times", c.regime.c_str(), done, total);
        });
    if (show_progress) std::fprintf(stderr, "\n");
  }
  return summaries;
}

/// Valid input, no solution: with NLopt, no burn time of any regime can leave the box
/// within the impulse bound (throws cavoid::no_solution).
void check_reachable(const Inputs& in, const Options& o, const std::vector<cavoid::SweepCase>& cases,
                     const std::vector<Summary>& summaries) {
  const cavoid::SweepSettings& settings = in.settings;
  bool any_reachable = false;
  for (const auto& s : summaries) any_reachable = any_reachable || s.nlopt_unreachable < s.points;
  if (!any_reachable) {
    std::string why = "no burn time from --from-h " + cavoid::cli::typed_value(o.from, in.from_h) + " to --to-h " +
                      cavoid::cli::typed_value(o.to, in.to_h) +
                      " can leave the box with every impulse component within --dv-max-mps " +
                      cavoid::cli::typed_value(o.dv_max, settings.dv_max_mps) + " m/s";
    for (std::size_t i = 0; i < cases.size(); ++i)
      why += "; " + cases[i].regime +
             ": the cheapest exit needs dv_min = " + format_shortest(summaries[i].dv_min_seen) + " m/s (at " +
             format_shortest(summaries[i].t_of_dv_min_seen / 3600.0) + " h before TCA)";
    throw cavoid::no_solution(why);
  }
}

/// The summary of each regime on `log`.
void print_summaries(std::ostream& log, const Inputs& in, const std::vector<cavoid::SweepCase>& cases,
                     const std::vector<Summary>& summaries) {
  const cavoid::SweepSettings& settings = in.settings;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Summary& s = summaries[i];
    const auto& c = cases[i];
    log << c.regime << ": a = " << c.orbit.semi_major_axis_m / 1e3 << " km, box " << c.box.half_size_m(0) / 1e3 << "/"
        << c.box.half_size_m(1) / 1e3 << "/" << c.box.half_size_m(2) / 1e3 << " km, " << s.points << " burn times from "
        << in.from_h << " h to " << in.to_h << " h before TCA\n"
        << "  dv_min = " << s.dv_at_from << " m/s at " << s.t_first_s / 3600.0 << " h, " << s.dv_at_to << " m/s at "
        << s.t_last_s / 3600.0 << " h (max " << s.dv_max_seen << " m/s)\n"
        << "  exit face: radial " << s.exit_counts[0] << ", intrack " << s.exit_counts[1] << ", crosstrack "
        << s.exit_counts[2] << " points\n";
    if (settings.restitution)
      log << "  with the return" << (settings.optimise_total ? " (avoidance burn minimising the total)" : "")
          << ": dv_total = " << s.total_at_from << " m/s at " << s.t_first_s / 3600.0 << " h, " << s.total_at_to
          << " m/s at " << s.t_last_s / 3600.0 << " h\n";
    if (settings.uses_nlopt()) {
      log << "  nlopt: " << s.nlopt_certified << "/" << s.points << " certified";
      if (s.nlopt_certified > 0)
        log << ", worst |dv_nlopt/dv_min - 1| = " << s.worst_gap;
      else
        log << " (no certified point, so no gap to report)";
      if (s.nlopt_unreachable > 0)
        log << "; " << s.nlopt_unreachable << " points have no manoeuvre within --dv-max-mps";
      log << "\n";
    }
  }
}

/// Every regime's warning on standard error; returns whether any point is uncertified.
bool warn_uncertified(const Inputs& in, const Options& o, const std::vector<cavoid::SweepCase>& cases,
                      const std::vector<Summary>& summaries) {
  const cavoid::SweepSettings& settings = in.settings;
  bool uncertified = false;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Summary& s = summaries[i];
    if (s.return_not_ok > 0) {
      uncertified = true;
      std::cerr << "cavoid-sweep: warning: " << cases[i].regime << ": the return search was not certified at "
                << s.return_not_ok << " of " << s.points << " points (see return_status)\n";
    }
    if (s.nlopt_not_ok + s.nlopt_unreachable == 0) continue;
    uncertified = true;
    std::cerr << "cavoid-sweep: warning: " << cases[i].regime << ": NLopt was not certified at "
              << s.nlopt_not_ok + s.nlopt_unreachable << " of " << s.points << " points (see nlopt_status)";
    if (s.nlopt_unreachable > 0)
      std::cerr << "; " << s.nlopt_unreachable << " of them have no manoeuvre within --dv-max-mps "
                << cavoid::cli::typed_value(o.dv_max, settings.dv_max_mps) << " m/s (dv_min is above the bound)";
    std::cerr << "\n";
  }
  return uncertified;
}

int run(Inputs& in, const Options& o) {
  const std::vector<cavoid::SweepCase> cases = prepare(in, o);
  std::ostream& log = in.out == "-" ? std::cerr : std::cout;
  const bool show_progress = !in.quiet && ::isatty(STDERR_FILENO);
  cavoid::AtomicOutputFile output(in.out);  // fails now, before any work, if it cannot be written
  cavoid::write_sweep_csv_header(output.stream(), in.settings);
  const std::vector<Summary> summaries = sweep_cases(cases, in.settings, show_progress, output);
  // Nothing is written when there is no solution (the output is not committed).
  if (in.settings.uses_nlopt()) check_reachable(in, o, cases, summaries);
  output.commit();
  if (!in.quiet) {
    print_summaries(log, in, cases, summaries);
    if (in.out != "-") log << "wrote " << in.out << "\n";
  }
  // Every regime's warning, then the status.
  return warn_uncertified(in, o, cases, summaries) ? cavoid::cli::exit_uncertified : cavoid::cli::exit_ok;
}

std::string app_description() {
  return "cavoid-sweep: minimum impulsive delta-v that puts a spacecraft outside its proximity box at the\n"
         "time of closest approach (TCA), for burns from --from-h to --to-h hours before TCA.\n"
         "Model: Clohessy-Wiltshire relative motion about a circular orbit (Gavigan 2013, Eq. 1); the box\n"
         "exit condition is Eq. 4. dv_min_mps is exact (closed form); with --method nlopt|both an NLopt\n"
         "multistart solve is run at every point and checked against it (nlopt_rel_gap, nlopt_status).\n"
         "Frame: radial / in-track / cross-track at the burn. Units: CSV columns carry them.\n"
         "Defaults reproduce the memo: LEO 800 km altitude, box 0.2,1,1 km; GEO 35786 km, box 10,10,10 km;\n"
         "Earth equatorial radius 6378.137 km; mu = 3.986004356e5 km^3/s^2 (the memo's value).\n\n"
         "CSV columns: regime,t_before_tca_s,dv_min_mps,dv_radial_mps,dv_intrack_mps,dv_crosstrack_mps,\n"
         "exit_axis,dv_intrack_theory_mps (memo Eq. 6, in-track only; empty where in-track thrust cannot\n"
         "reach the face),ddv_dt_mps_per_h (d dv_min / d t_before_tca; negative: waiting costs delta-v),\n"
         "then with NLopt dv_nlopt_mps,nlopt_rel_gap (dv_nlopt/dv_min - 1; both empty when NLopt failed),\n"
         "nlopt_status (ok|uncertified|failed), then with --thruster propellant_kg.\n"
         "With --restitution-after-h A --restitution-within-h W, the two-impulse CW return that brings\n"
         "the relative state back to zero (first burn no earlier than A h after TCA, second no later\n"
         "than A + W h after TCA, both chosen to minimise |dv_return_1| + |dv_return_2|): columns\n"
         "t_return_1_after_tca_s,dv_return_1_radial_mps,dv_return_1_intrack_mps,dv_return_1_crosstrack_mps,\n"
         "t_return_2_after_tca_s,dv_return_2_radial_mps,dv_return_2_intrack_mps,dv_return_2_crosstrack_mps,\n"
         "dv_return_total_mps,dv_total_mps (avoidance + return),return_status (ok|uncertified), then with\n"
         "--thruster propellant_total_kg. Return impulses are in the CW frame at each burn. Transfer times\n"
         "at which the CW return is singular (whole orbits, tan(nT/2) = 3nT/8; half orbits out of plane)\n"
         "are never chosen. --optimise-total makes the avoidance burn the one that minimises\n"
         "avoidance + return (still leaving the box at TCA): the avoidance columns then describe that\n"
         "burn, ddv_dt_mps_per_h is empty, nlopt_rel_gap still compares with the minimum-delta-v exit.\n"
         "The impulse shown exits through the + face of exit_axis; its negative costs the same.\n"
         "Every number written is finite; rows are written as they are computed.\n\n"
         "Limits (input errors, exit 2, checked before any work): at most 10000000 rows in all (burn\n"
         "times x regimes); --altitude-km <= 384400 (the Moon's mean distance); --earth-radius-km <=\n"
         "695700 and --mu-km3ps2 <= 1.3271244e11 (the Sun's radius and GM); box half sizes below the orbit\n"
         "radius (CW is linear); orbit phase n t <= 1e9 rad at --from-h (n t keeps 2e-7 rad precision);\n"
         "dv_min below the speed of light at --to-h. --altitude-km and --box-km need one --regime (leo or\n"
         "geo); --mass-kg needs --thruster; --dv-max-mps, --seed and --starts need --method nlopt|both.\n\n" +
         std::string(cavoid::cli::exit_status_help()) +
         "\nFor cavoid-sweep: 4 when, with NLopt, no burn time can leave the box within --dv-max-mps;\n"
         "3 when NLopt is not ok at some point, including points with no manoeuvre within --dv-max-mps\n"
         "(nlopt_status failed: the warning counts them separately), or the return search is not\n"
         "certified at some point (return_status).";
}

/// The options, into `in`; `o` keeps the ones whose typed text messages quote.
void add_options(CLI::App& app, Inputs& in, Options& o) {
  o.regime = app.add_option("--regime", in.regime, "Orbit case: leo, geo or both (default both); sets altitude and box")
                 ->check(CLI::IsMember({"leo", "geo", "both"}));
  o.altitude = app.add_option("--altitude-km", in.altitude_km,
                              "Circular-orbit altitude [km] (<= 384400); overrides the regime's (one --regime only)")
                   ->check(finite_positive);
  o.box = cavoid::cli::add_vector3_option(app, "--box-km", in.box_km,
                                          "Proximity box half sizes R,I,C [km] (radial,in-track,cross-track); "
                                          "overrides the regime's (one --regime only)",
                                          true);
  o.earth_radius = app.add_option("--earth-radius-km", in.earth_radius_km,
                                  "Earth equatorial radius [km] for altitude -> semi-major axis (default 6378.137, "
                                  "WGS-84; <= 695700)")
                       ->check(finite_positive);
  o.mu = app.add_option("--mu-km3ps2", in.mu_km3ps2,
                        "Earth gravitational parameter [km^3/s^2] (default 3.986004356e5, the memo's value; "
                        "<= 1.3271244e11)")
             ->check(finite_positive);
  o.from = app.add_option("--from-h", in.from_h, "First (earliest) burn time before TCA [h]")
               ->capture_default_str()
               ->check(finite_positive);
  o.to = app.add_option("--to-h", in.to_h, "Last burn time before TCA [h] (0.05 h = 3 min)")
             ->capture_default_str()
             ->check(finite_positive);
  o.step = app.add_option("--step-s", in.settings.step_s, "Step between burn times [s]")
               ->capture_default_str()
               ->check(finite_positive);
  app.add_option("--method", in.method, "closed (exact only), nlopt or both (exact + NLopt checked against it)")
      ->capture_default_str()
      ->check(CLI::IsMember({"closed", "nlopt", "both"}));
  o.dv_max = app.add_option("--dv-max-mps", in.settings.dv_max_mps, "Bound on each impulse component for NLopt [m/s]")
                 ->capture_default_str()
                 ->check(finite_positive);
  o.seed = app.add_option("--seed", in.settings.nlopt.seed, "Seed of NLopt's start points")
               ->capture_default_str()
               ->check(cavoid::cli::whole_number_in_range(0, std::numeric_limits<std::uint64_t>::max()));
  o.starts = app.add_option("--starts", in.settings.nlopt.starts_per_branch,
                            "NLopt random starts per pair of opposite box faces (a - face mirrors its + face)")
                 ->capture_default_str()
                 ->check(cavoid::cli::whole_number_in_range(1, 1000));
  auto* thruster = app.add_option("--thruster", in.thruster,
                                  "Add propellant_kg for this thruster of memo Table 2 at its maximum I_sp (g0 = "
                                  "9.81): " +
                                      cavoid::thruster_names());
  app.add_option("--mass-kg", in.settings.mass_kg,
                 "Spacecraft mass before the burn [kg], for propellant_kg (needs --thruster)")
      ->capture_default_str()
      ->check(finite_positive)
      ->needs(thruster);
  app.add_option("--out", in.out, "Output CSV file ('-' for standard output); it appears only when complete")
      ->capture_default_str();
  cavoid::cli::add_restitution_options(app, in.restitution);
  app.add_flag("--quiet", in.quiet, "No progress or summary");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{app_description(), "cavoid-sweep"};
  app.set_version_flag("--version", CAVOID_VERSION_STRING);
  Inputs in;
  Options o{};
  add_options(app, in, o);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? cavoid::cli::exit_ok : cavoid::cli::exit_bad_input;  // CLI11 printed the message
  }
  // The library's parameter names in messages, and the options that set them.
  const cavoid::cli::OptionNames option_names{
      {"step_s", "--step-s"},
      {"dv_max_mps", "--dv-max-mps"},
      {"mass_kg", "--mass-kg"},
      {"the return window (restitution)", "the return window (--restitution-after-h/--restitution-within-h)"}};
  return cavoid::cli::run_reporting_errors(
      "cavoid-sweep", [&] { return run(in, o); }, option_names);
}
