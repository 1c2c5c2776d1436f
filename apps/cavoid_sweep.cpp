// cavoid-sweep: minimum impulsive delta-v to leave the proximity box at TCA, swept over
// burn times before TCA (Gavigan 2013). Parses, calls the library, writes CSV.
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
#include "cli_validators.hpp"

namespace {

using cavoid::cli::finite_positive;

struct Summary {
  std::size_t points = 0;
  double dv_at_from = 0.0, dv_at_to = 0.0, dv_max_seen = 0.0;
  double worst_gap = 0.0;
  std::size_t nlopt_not_ok = 0;
  std::size_t exit_counts[3] = {0, 0, 0};
};

Summary summarise(const std::vector<cavoid::SweepRow>& rows) {
  Summary s;
  s.points = rows.size();
  if (rows.empty()) return s;
  s.dv_at_from = rows.front().exact.dv_norm_mps;
  s.dv_at_to = rows.back().exact.dv_norm_mps;
  for (const auto& row : rows) {
    s.dv_max_seen = std::max(s.dv_max_seen, row.exact.dv_norm_mps);
    ++s.exit_counts[static_cast<int>(row.exact.exit_axis)];
    if (row.nlopt) {
      if (row.nlopt->status != cavoid::SolveStatus::ok) {
        ++s.nlopt_not_ok;
      } else {
        s.worst_gap = std::max(s.worst_gap, std::abs(row.nlopt->dv_norm_mps / row.exact.dv_norm_mps - 1.0));
      }
    }
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "cavoid-sweep: minimum impulsive delta-v that puts a spacecraft outside its proximity box at the\n"
      "time of closest approach (TCA), for burns from --from-h to --to-h hours before TCA.\n"
      "Model: Clohessy-Wiltshire relative motion about a circular orbit (Gavigan 2013, Eq. 1); the box\n"
      "exit condition is Eq. 4. dv_min_mps is exact (closed form); with --method nlopt|both an NLopt\n"
      "multistart solve is run at every point and checked against it (nlopt_rel_gap, nlopt_status).\n"
      "Frame: radial / in-track / cross-track at the burn. Units: CSV columns carry them.\n"
      "Defaults reproduce the memo: LEO 800 km altitude, box 0.2,1,1 km; GEO 35786 km, box 10,10,10 km;\n"
      "Earth equatorial radius 6378.137 km; mu = 3.986004356e5 km^3/s^2 (the memo's value).\n\n"
      "CSV columns: regime,t_before_tca_s,dv_min_mps,dv_radial_mps,dv_intrack_mps,dv_crosstrack_mps,\n"
      "exit_axis,dv_intrack_theory_mps (memo Eq. 6, in-track only),ddv_dt_mps_per_h (d dv_min /\n"
      "d t_before_tca; negative: waiting costs delta-v), then with NLopt dv_nlopt_mps,nlopt_rel_gap\n"
      "(dv_nlopt/dv_min - 1),nlopt_status (ok|uncertified|failed), then with --thruster propellant_kg.\n"
      "The impulse shown exits through the + face of exit_axis; its negative costs the same.\n\n"
      "Exit status: 0 success; 2 bad input (nothing written); 1 other error such as I/O (nothing\n"
      "written); 3 NLopt not certified at some points (the CSV is written; see nlopt_status).",
      "cavoid-sweep"};
  app.set_version_flag("--version", CAVOID_VERSION_STRING);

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

  app.add_option("--regime", regime, "Orbit case: leo, geo or both (default both); sets altitude and box")
      ->check(CLI::IsMember({"leo", "geo", "both"}));
  app.add_option("--altitude-km", altitude_km, "Circular-orbit altitude [km]; overrides the regime's")
      ->check(finite_positive);
  cavoid::cli::add_vector3_option(
      app, "--box-km", box_km,
      "Proximity box half sizes R,I,C [km] (radial,in-track,cross-track); overrides the regime's", true);
  app.add_option("--earth-radius-km", earth_radius_km,
                 "Earth equatorial radius [km] for altitude -> semi-major axis (default 6378.137, WGS-84)")
      ->check(finite_positive);
  app.add_option("--mu-km3ps2", mu_km3ps2,
                 "Earth gravitational parameter [km^3/s^2] (default 3.986004356e5, the memo's value)")
      ->check(finite_positive);
  app.add_option("--from-h", from_h, "First (earliest) burn time before TCA [h]")
      ->capture_default_str()
      ->check(finite_positive);
  app.add_option("--to-h", to_h, "Last burn time before TCA [h] (0.05 h = 3 min)")
      ->capture_default_str()
      ->check(finite_positive);
  app.add_option("--step-s", settings.step_s, "Step between burn times [s]")
      ->capture_default_str()
      ->check(finite_positive);
  app.add_option("--method", method, "closed (exact only), nlopt or both (exact + NLopt checked against it)")
      ->capture_default_str()
      ->check(CLI::IsMember({"closed", "nlopt", "both"}));
  app.add_option("--dv-max-mps", settings.dv_max_mps, "Bound on each impulse component for NLopt [m/s]")
      ->capture_default_str()
      ->check(finite_positive);
  app.add_option("--seed", settings.nlopt.seed, "Seed of NLopt's start points")
      ->capture_default_str()
      ->check(cavoid::cli::whole_number_in_range(0, std::numeric_limits<std::uint64_t>::max()));
  app.add_option("--starts", settings.nlopt.starts_per_branch,
                 "NLopt random starts per pair of opposite box faces (a - face mirrors its + face)")
      ->capture_default_str()
      ->check(cavoid::cli::whole_number_in_range(1, 1000));
  app.add_option("--thruster", thruster,
                 "Add propellant_kg for this thruster of memo Table 2 at its maximum I_sp (g0 = 9.81): " +
                     cavoid::thruster_names());
  app.add_option("--mass-kg", settings.mass_kg, "Spacecraft mass before the burn [kg], for propellant_kg")
      ->capture_default_str()
      ->check(finite_positive);
  app.add_option("--out", out, "Output CSV file ('-' for standard output); written only when complete")
      ->capture_default_str();
  app.add_flag("--quiet", quiet, "No progress or summary");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;  // CLI11 has printed the message and a pointer to --help
  }

  try {
    if (to_h > from_h)
      throw cavoid::invalid_argument("--to-h " + cavoid::detail::format_value(to_h) + " is earlier than --from-h " +
                                     cavoid::detail::format_value(from_h) +
                                     ": burns run from --from-h down to --to-h hours before TCA");
    settings.window = {to_h * 3600.0, from_h * 3600.0};
    settings.method = method == "closed"  ? cavoid::SweepMethod::closed
                      : method == "nlopt" ? cavoid::SweepMethod::nlopt
                                          : cavoid::SweepMethod::both;
    if (!thruster.empty()) settings.thruster = cavoid::find_thruster(thruster);
    settings.validate();

    std::vector<cavoid::SweepCase> cases;
    for (const auto& preset : cavoid::regime_presets()) {
      if (regime != "both" && regime != preset.name) continue;
      cavoid::SweepCase c{preset.name, {}, preset.box};
      c.orbit = cavoid::CircularOrbit::from_altitude(altitude_km ? *altitude_km * 1e3 : preset.altitude_m,
                                                     earth_radius_km * 1e3, mu_km3ps2 * 1e9);
      if (!box_km.empty()) c.box.half_size_m = cavoid::Vector3d(box_km[0], box_km[1], box_km[2]) * 1e3;
      c.box.validate();
      cases.push_back(c);
    }

    std::ostream& log = out == "-" ? std::cerr : std::cout;
    const bool show_progress = !quiet && ::isatty(STDERR_FILENO);
    cavoid::AtomicOutputFile output(out);
    cavoid::write_sweep_csv_header(output.stream(), settings);
    std::vector<std::pair<std::string, Summary>> summaries;
    for (const auto& c : cases) {
      const auto rows = cavoid::run_sweep(c, settings, [&](std::size_t done, std::size_t total) {
        if (show_progress && (done % 200 == 0 || done == total))
          std::fprintf(stderr, "\r%s: %zu/%zu burn times", c.regime.c_str(), done, total);
      });
      if (show_progress) std::fprintf(stderr, "\n");
      cavoid::write_sweep_csv_rows(output.stream(), settings, rows);
      summaries.emplace_back(c.regime, summarise(rows));
    }
    output.commit();

    if (!quiet) {
      for (std::size_t i = 0; i < cases.size(); ++i) {
        const auto& [name, s] = summaries[i];
        const auto& c = cases[i];
        log << name << ": a = " << c.orbit.semi_major_axis_m / 1e3 << " km, box " << c.box.half_size_m(0) / 1e3 << "/"
            << c.box.half_size_m(1) / 1e3 << "/" << c.box.half_size_m(2) / 1e3 << " km, " << s.points
            << " burn times from " << from_h << " h to " << to_h << " h before TCA\n"
            << "  dv_min = " << s.dv_at_from << " m/s at " << from_h << " h, " << s.dv_at_to << " m/s at " << to_h
            << " h (max " << s.dv_max_seen << " m/s)\n"
            << "  exit face: radial " << s.exit_counts[0] << ", intrack " << s.exit_counts[1] << ", crosstrack "
            << s.exit_counts[2] << " points\n";
        if (settings.uses_nlopt())
          log << "  nlopt: " << s.points - s.nlopt_not_ok << "/" << s.points
              << " certified, worst |dv_nlopt/dv_min - 1| = " << s.worst_gap << "\n";
      }
      if (out != "-") log << "wrote " << out << "\n";
    }
    for (const auto& [name, s] : summaries)
      if (s.nlopt_not_ok > 0) {
        std::cerr << "cavoid-sweep: warning: " << name << ": NLopt was not certified at " << s.nlopt_not_ok
                  << " points (see nlopt_status)\n";
        return 3;
      }
  } catch (const cavoid::invalid_argument& e) {
    std::cerr << "cavoid-sweep: error: " << e.what() << "\nRun with --help for usage.\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "cavoid-sweep: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
