#pragma once
// cavoid-cdm's options and the small input steps shared by plan and tradespace (reading a CDM
// with its warnings, the HBR, the requirement and the burn window as typed), kept apart from
// cavoid_cdm.cpp, which parses, calls the library and writes.
#include <CLI/CLI.hpp>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "cavoid/cavoid.hpp"
#include "cli_exit.hpp"
#include "cli_restitution.hpp"
#include "cli_validators.hpp"

namespace cavoid::cli::cdm {

using cavoid::cli::finite_positive;

inline const char* const program = "cavoid-cdm";

/// The library's parameter names in messages, and the options that set them.
inline const cavoid::cli::OptionNames option_names{
    {"step_s", "--step-s"},
    {"max_pc", "--max-pc"},
    {"min_miss_m", "--min-miss-m"},
    {"manoeuvring_object", "--manoeuvring-object"},
    {"mass_kg", "--mass-kg"},
    {"hbr_m", "--hbr-m"},
    {"dv_max_mps", "--dv-max-mps"},
    {"dv_points", "--dv-points"},
    {"the return window (restitution)", "the return window (--restitution-after-h/--restitution-within-h)"}};

/// A probability strictly inside (0, 1), as a decimal number (no hex, nan, inf or junk).
inline const CLI::Validator open_probability =
    cavoid::cli::number_validator([](double v) { return v > 0.0 && v < 1.0; }, "in the open interval (0, 1)", "PC");

/// Options shared by plan and tradespace.
struct PlanInputs {
  std::vector<std::string> files;
  std::optional<double> hbr_m;
  double max_pc = 1e-4;
  std::optional<double> min_miss_m;
  double from_h = 24.0, to_h = 1.0, step_s = 60.0;
  int object = 1;
  std::string out = "-";
  /// plan only: the return to the reference (plan_restitution.hpp).
  cavoid::cli::RestitutionOptionInputs restitution;
};

inline void warn(const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) std::cerr << program << ": warning: " << w << "\n";
}

inline cavoid::Conjunction read(const std::string& path) {
  cavoid::Conjunction c = cavoid::read_conjunction(path);
  c.source = path;
  warn(c.warnings);
  return c;
}

inline double resolve_hbr(const cavoid::Conjunction& c, const std::optional<double>& user) {
  const cavoid::HardBodyRadius hbr = cavoid::resolve_hard_body_radius(c, user);
  warn(hbr.warnings);
  return hbr.hbr_m;
}

inline cavoid::AvoidanceRequirement requirement(const PlanInputs& in) {
  auto r = in.min_miss_m ? cavoid::AvoidanceRequirement::miss_at_least(*in.min_miss_m)
                         : cavoid::AvoidanceRequirement::pc_at_most(in.max_pc);
  r.validate();
  return r;
}

inline cavoid::BurnWindow window(const PlanInputs& in) {
  if (in.from_h < in.to_h)
    throw cavoid::invalid_argument("--from-h = " + cavoid::format_shortest(in.from_h) +
                                   " is below --to-h = " + cavoid::format_shortest(in.to_h) +
                                   ": burns go from --from-h hours before TCA down to --to-h");
  cavoid::BurnWindow w{in.to_h * 3600.0, in.from_h * 3600.0};
  w.validate("--from-h/--to-h");
  return w;
}

inline void add_plan_options(CLI::App& cmd, PlanInputs& in) {
  cmd.add_option("FILE", in.files, "CDM file(s), KVN or XML")->required()->check(CLI::ExistingFile);
  cmd.add_option("--hbr-m", in.hbr_m, "Combined hard-body radius [m] (default: from the CDM)")->check(finite_positive);
  auto* max_pc =
      cmd.add_option("--max-pc", in.max_pc, "Pc threshold, in (0, 1)")->check(open_probability)->capture_default_str();
  cmd.add_option("--min-miss-m", in.min_miss_m, "Instead of a Pc threshold: encounter-plane miss distance to reach [m]")
      ->check(finite_positive)
      ->excludes(max_pc);
  cmd.add_option("--from-h", in.from_h, "Earliest burn [h before TCA]")->check(finite_positive)->capture_default_str();
  cmd.add_option("--to-h", in.to_h, "Latest burn [h before TCA] (<= --from-h)")
      ->check(finite_positive)
      ->capture_default_str();
  cmd.add_option("--step-s", in.step_s, "Burn-time step [s]")->check(finite_positive)->capture_default_str();
  cmd.add_option("--manoeuvring-object", in.object, "Which object burns: 1 or 2")
      ->check(CLI::IsMember({1, 2}))
      ->capture_default_str();
  cmd.add_option("--out", in.out, "Output CSV ('-' for standard output)")->capture_default_str();
}

}  // namespace cavoid::cli::cdm
