#include "cdm/problem_inputs.hpp"

#include <iostream>

#include "cavoid/cavoid.hpp"
#include "cdm/common.hpp"
#include "cli_validators.hpp"

namespace cavoid::cli::cdm {

void add_problem_options(CLI::App& cmd, ProblemInputs& in, bool directories) {
  if (directories) {
    cmd.add_option("FILE", in.files,
                   "CDM file(s), KVN or XML, or directories of them (recursive: *.cdm, and *.xml, *.txt that are "
                   "CDMs)")
        ->check(file_or_directory);
    cmd.add_option("--files-from", in.files_from,
                   "Also the CDM files (or directories) listed in LIST, one path a line ('-': standard input)")
        ->check(list_file)
        ->type_name("LIST")
        ->allow_extra_args(false);  // one LIST per --files-from: a FILE after it stays a FILE
  } else {
    cmd.add_option("FILE", in.files, "CDM file(s), KVN or XML")->required()->check(existing_input_file);
  }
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
  cmd.add_option("--dynamics", in.dynamics,
                 "Linear model of the burn: cw (Clohessy-Wiltshire about the vis-viva circle, the earlier answer),\n"
                 "kepler (exact linearised two-body map about the actual orbit, any e < 1) or j2 (linearised\n"
                 "point mass + J2, integrated). Default j2, with one FILE or several and with the operational\n"
                 "constraints; cw with --optimise-total (the joint avoidance + return search is CW only)")
      ->check(CLI::IsMember({"cw", "kepler", "j2"}));
}

AvoidanceRequirement requirement(const ProblemInputs& in) {
  auto r =
      in.min_miss_m ? AvoidanceRequirement::miss_at_least(*in.min_miss_m) : AvoidanceRequirement::pc_at_most(in.max_pc);
  r.validate();
  return r;
}

BurnWindow window(const ProblemInputs& in) {
  if (in.from_h < in.to_h)
    throw invalid_argument("--from-h = " + format_shortest(in.from_h) + " is below --to-h = " +
                           format_shortest(in.to_h) + ": burns go from --from-h hours before TCA down to --to-h");
  BurnWindow w{in.to_h * 3600.0, in.from_h * 3600.0};
  w.validate("--from-h/--to-h");
  return w;
}

void check_from_h_for(Dynamics dynamics, const ProblemInputs& in) {
  if (dynamics == Dynamics::cw) return;
  const double max_h = ReferenceTrajectory::max_span_s / 3600.0;
  if (!(in.from_h <= max_h)) {
    throw invalid_argument("--from-h " + format_shortest(in.from_h) + ": --dynamics " + dynamics_name(dynamics) +
                           " plans burns at most " + format_shortest(max_h) + " h before TCA");
  }
}

void check_from_h(const AvoidanceProblem& problem, const ProblemInputs& in) {
  try {
    problem.check_burn_time(in.from_h * 3600.0);
  } catch (const invalid_argument& e) {
    throw invalid_argument("--from-h " + format_shortest(in.from_h) + ": " + e.what());
  }
}

Dynamics plan_dynamics(const ProblemInputs& in, bool cw_only, const char* why) {
  if (in.dynamics.empty()) return cw_only ? Dynamics::cw : Dynamics::j2;
  const Dynamics d = parse_dynamics(in.dynamics);
  if (cw_only && d != Dynamics::cw)
    throw invalid_argument("--dynamics " + in.dynamics + " with " + why +
                           " is not implemented (CW only): use --dynamics cw");
  return d;
}

AvoidanceProblem make_problem(const Conjunction& c, double hbr, const AvoidanceRequirement& req, int object, Dynamics d,
                              const BurnWindow& w) {
  if (d == Dynamics::cw) return AvoidanceProblem(c, hbr, req, object);
  return AvoidanceProblem(c, hbr, req, object, make_transition_model(d, c, object, w.t_max_before_tca_s));
}

ProblemInputs expand_cdm_paths(ProblemInputs in) {
  if (in.files.empty() && in.files_from.empty())
    throw invalid_argument("a FILE, a directory or --files-from LIST is needed");
  const std::string given = in.files.empty() ? "--files-from " + in.files_from.front() : in.files.front();
  CdmInputStream inputs(in.files, in.files_from, &std::cin);
  in.files = collect_cdm_paths(inputs);
  in.files_from.clear();
  if (in.files.empty())
    throw invalid_argument("no CDM in " + given + (inputs.count() > 1 ? " and the rest given" : ""));
  return in;
}

}  // namespace cavoid::cli::cdm
