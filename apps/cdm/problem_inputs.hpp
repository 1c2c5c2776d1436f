#pragma once
// cavoid-cdm plan and tradespace: the options of the problem both solve (the CDM files, the
// hard-body radius, the requirement, the burn window and step, the manoeuvring object, the
// output and the dynamics), and the problem built from them.
#include <CLI/CLI.hpp>
#include <optional>
#include <string>
#include <vector>

#include "cavoid/avoidance/avoidance_problem.hpp"
#include "cavoid/avoidance/dynamics.hpp"
#include "cavoid/core/burn_window.hpp"

namespace cavoid::cli::cdm {

/// Options shared by plan and tradespace.
struct ProblemInputs {
  std::vector<std::string> files;
  /// plan only: --files-from LIST (the paths of LIST, "-" standard input).
  std::vector<std::string> files_from;
  std::optional<double> hbr_m;
  double max_pc = 1e-4;
  std::optional<double> min_miss_m;
  double from_h = 24.0, to_h = 1.0, step_s = 60.0;
  int object = 1;
  std::string out = "-";
  /// --dynamics as given ("" = the default: j2, or cw where only cw is implemented).
  std::string dynamics;
};

/// FILE, --hbr-m, --max-pc | --min-miss-m, --from-h, --to-h, --step-s, --manoeuvring-object,
/// --out, --dynamics; the defaults shown are `in`'s at the call. `directories`: FILE may also be
/// a directory and --files-from LIST is added (plan: expanded by expand_cdm_paths).
void add_problem_options(CLI::App& cmd, ProblemInputs& in, bool directories = false);

/// `in` with its FILEs, directories (recursive: *.cdm, and *.xml, *.txt that are CDMs) and the
/// paths of --files-from expanded into the CDM files they name, in order; none found is bad
/// input naming what was given.
ProblemInputs expand_cdm_paths(ProblemInputs in);

/// --max-pc, or --min-miss-m when given; validated.
AvoidanceRequirement requirement(const ProblemInputs& in);

/// --from-h down to --to-h, in seconds before TCA; validated.
BurnWindow window(const ProblemInputs& in);

/// kepler and j2 store the reference trajectory over the window (ReferenceTrajectory::max_span_s):
/// a longer --from-h is refused as typed, before any work.
void check_from_h_for(Dynamics dynamics, const ProblemInputs& in);

/// The earliest burn within the phase limit of the problem's orbit, reported with the option
/// as typed (the library names t_before_tca_s).
void check_from_h(const AvoidanceProblem& problem, const ProblemInputs& in);

/// The dynamics of a plan or trade space: --dynamics, else j2; cw where the other models are
/// not implemented (the return leg, several CDMs), which an explicit kepler or j2 refuses.
Dynamics plan_dynamics(const ProblemInputs& in, bool cw_only, const char* why);

/// The problem of one conjunction with the chosen dynamics (cw: the default model exactly).
AvoidanceProblem make_problem(const Conjunction& c, double hbr, const AvoidanceRequirement& req, int object, Dynamics d,
                              const BurnWindow& w);

}  // namespace cavoid::cli::cdm
