// cavoid-cdm: collision probability of CCSDS conjunction data messages and the minimum burn that
// brings it below a threshold. Parses, calls the library, streams CSV.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cavoid/cavoid.hpp"
#include "cdm_plan_several.hpp"
#include "cli_exit.hpp"
#include "cli_validators.hpp"
#include "output_file.hpp"
#include "output_guard.hpp"
#include "plan_restitution.hpp"

namespace {

using cavoid::cli::finite_positive;

const char* const program = "cavoid-cdm";

/// The library's parameter names in messages, and the options that set them.
const cavoid::cli::OptionNames option_names{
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
const CLI::Validator open_probability =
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
  /// --dynamics as given ("" = the default: j2, or cw where only cw is implemented).
  std::string dynamics;
  /// plan only: --oem FILE, the manoeuvred trajectory of the one planned burn.
  std::string oem;
  /// plan only: the return to the reference (plan_restitution.hpp).
  cavoid::cli::RestitutionOptionInputs restitution;
};

void warn(const std::vector<std::string>& warnings) {
  for (const auto& w : warnings) std::cerr << program << ": warning: " << w << "\n";
}

cavoid::Conjunction read(const std::string& path) {
  cavoid::Conjunction c = cavoid::read_conjunction(path);
  c.source = path;
  warn(c.warnings);
  return c;
}

double resolve_hbr(const cavoid::Conjunction& c, const std::optional<double>& user) {
  const cavoid::HardBodyRadius hbr = cavoid::resolve_hard_body_radius(c, user);
  warn(hbr.warnings);
  return hbr.hbr_m;
}

cavoid::AvoidanceRequirement requirement(const PlanInputs& in) {
  auto r = in.min_miss_m ? cavoid::AvoidanceRequirement::miss_at_least(*in.min_miss_m)
                         : cavoid::AvoidanceRequirement::pc_at_most(in.max_pc);
  r.validate();
  return r;
}

cavoid::BurnWindow window(const PlanInputs& in) {
  if (in.from_h < in.to_h)
    throw cavoid::invalid_argument("--from-h = " + cavoid::format_shortest(in.from_h) +
                                   " is below --to-h = " + cavoid::format_shortest(in.to_h) +
                                   ": burns go from --from-h hours before TCA down to --to-h");
  cavoid::BurnWindow w{in.to_h * 3600.0, in.from_h * 3600.0};
  w.validate("--from-h/--to-h");
  return w;
}

/// kepler and j2 store the reference trajectory over the window (ReferenceTrajectory::max_span_s):
/// a longer --from-h is refused as typed, before any work.
void check_from_h_for(cavoid::Dynamics dynamics, const PlanInputs& in) {
  if (dynamics == cavoid::Dynamics::cw) return;
  const double max_h = cavoid::ReferenceTrajectory::max_span_s / 3600.0;
  if (!(in.from_h <= max_h)) {
    throw cavoid::invalid_argument("--from-h " + cavoid::format_shortest(in.from_h) + ": --dynamics " +
                                   cavoid::dynamics_name(dynamics) + " plans burns at most " +
                                   cavoid::format_shortest(max_h) + " h before TCA");
  }
}

/// The earliest burn within the phase limit of the problem's orbit, reported with the option
/// as typed (the library names t_before_tca_s).
void check_from_h(const cavoid::AvoidanceProblem& problem, const PlanInputs& in) {
  try {
    problem.check_burn_time(in.from_h * 3600.0);
  } catch (const cavoid::invalid_argument& e) {
    throw cavoid::invalid_argument("--from-h " + cavoid::format_shortest(in.from_h) + ": " + e.what());
  }
}

/// --monte-carlo and its options (cavoid-cdm pc).
struct MonteCarloInputs {
  bool enabled = false;
  double accuracy = 0.1;
  std::uint64_t max_trials = 10'000'000'000ULL;
  std::uint64_t seed = 1;
  unsigned threads = 0;
};

int run_pc(const std::vector<std::string>& files, const std::optional<double>& hbr_m, const std::string& miss,
           const std::string& out, const MonteCarloInputs& mc) {
  cavoid::refuse_output_over_inputs(out, files);
  const auto convention = miss == "cara" ? cavoid::MissConvention::cara_pc_circle : cavoid::MissConvention::projected;
  cavoid::AtomicOutputFile file(out);
  cavoid::CsvWriter csv(file.stream());
  for (const char* c :
       {"file", "message_id", "tca_utc", "object1", "object2", "ref_frame", "miss_m", "relative_speed_mps", "hbr_m",
        "pc", "covariance_remediated", "log10_pc", "encounter_miss_m", "hbr_source"})
    csv.field(std::string(c));
  cavoid::write_pc_methods_header(csv, mc.enabled);
  csv.end_row();
  for (const auto& path : files) {
    const cavoid::Conjunction c = read(path);
    const cavoid::HardBodyRadius hbr = cavoid::resolve_hard_body_radius(c, hbr_m);
    warn(hbr.warnings);
    const cavoid::ConjunctionPc r = cavoid::conjunction_pc(c, hbr.hbr_m, convention);
    if (!r.pc.converged)
      throw cavoid::convergence_error(path + ": Pc quadrature did not reach its tolerance (estimate " +
                                      cavoid::format_shortest(r.pc.relative_error_estimate) + ")");
    csv.field(path).field(c.message_id).field(c.tca_utc).field(c.object1.designator).field(c.object2.designator);
    csv.field(c.ref_frame).field(r.geometry.miss_distance_m).field(r.geometry.relative_speed_mps).field(hbr.hbr_m);
    csv.field(r.pc.pc).field(std::string(r.pc.covariance_remediated ? "true" : "false"));
    csv.field(r.pc.log_pc / std::log(10.0)).field(r.miss_used_m.norm()).field(hbr.source);
    cavoid::PcMethodsRow m;
    const cavoid::PcAssessment assessment = cavoid::assess_pc(c, hbr.hbr_m, r.pc.pc);
    m.usage = assessment.usage;
    m.nc3d = assessment.nc3d;
    m.recommendation = assessment.recommendation;
    if (!assessment.nc3d_note.empty())
      std::cerr << program << ": warning: " << path << ": " << assessment.nc3d_note << "\n";
    m.dilution = cavoid::pc_dilution(r.miss_used_m, r.geometry.covariance_m2, hbr.hbr_m);
    if (mc.enabled) {
      cavoid::PcMonteCarloOptions o;
      o.relative_accuracy = mc.accuracy;
      o.max_trials = mc.max_trials;
      o.seed = mc.seed;
      o.threads = mc.threads;
      m.monte_carlo = cavoid::pc_monte_carlo(c, hbr.hbr_m, o);
    }
    if (m.usage.any())
      std::cerr << program << ": warning: " << path << ": the 2-D Pc's assumptions fail (" << m.usage.flag_list()
                << "): pc = " << cavoid::format_shortest(r.pc.pc) << " (2d), recommended "
                << cavoid::format_shortest(m.recommendation.pc) << " ("
                << cavoid::pc_method_name(m.recommendation.method) << ")\n";
    cavoid::write_pc_methods_fields(csv, m, mc.enabled);
    csv.end_row();
  }
  file.commit();
  return cavoid::cli::exit_ok;
}

/// Step of the --oem ephemeris [s].
constexpr double oem_step_s = 60.0;

/// The dynamics of a plan or trade space: --dynamics, else j2; cw where the other models are
/// not implemented (the return leg, several CDMs), which an explicit kepler or j2 refuses.
cavoid::Dynamics plan_dynamics(const PlanInputs& in, bool cw_only, const char* why) {
  if (in.dynamics.empty()) return cw_only ? cavoid::Dynamics::cw : cavoid::Dynamics::j2;
  const cavoid::Dynamics d = cavoid::parse_dynamics(in.dynamics);
  if (cw_only && d != cavoid::Dynamics::cw)
    throw cavoid::invalid_argument("--dynamics " + in.dynamics + " with " + why +
                                   " is not implemented (CW only): use --dynamics cw");
  return d;
}

/// The problem of one conjunction with the chosen dynamics (cw: the default model exactly).
cavoid::AvoidanceProblem make_problem(const cavoid::Conjunction& c, double hbr, const cavoid::AvoidanceRequirement& req,
                                      int object, cavoid::Dynamics d, const cavoid::BurnWindow& w) {
  if (d == cavoid::Dynamics::cw) return cavoid::AvoidanceProblem(c, hbr, req, object);
  return cavoid::AvoidanceProblem(c, hbr, req, object,
                                  cavoid::make_transition_model(d, c, object, w.t_max_before_tca_s));
}

/// --oem: the manoeuvred trajectory of `burn`, from the burn to TCA + one orbit.
void write_oem(const std::string& path, const cavoid::Conjunction& c, int object, cavoid::Dynamics dynamics,
               const cavoid::AvoidanceProblem& problem, const cavoid::BurnVerifier& verifier,
               const cavoid::AvoidanceBurn& burn) {
  const cavoid::ConjunctionObject& o = object == 1 ? c.object1 : c.object2;
  const double period_s = 2.0 * cavoid::constants::pi * problem.model().time_scale_s();
  const auto points =
      cavoid::manoeuvred_ephemeris(verifier, burn.t_before_tca_s, burn.dv_rtn_mps, oem_step_s, period_s);
  cavoid::OemHeader header;
  header.object_name = o.name;
  header.object_id = o.designator;
  header.ref_frame = c.ref_frame;
  header.tca_utc = c.tca_utc;
  const double tca_s = cavoid::utc_seconds_since_2000(c.tca_utc);
  header.creation_date = cavoid::format_utc_since_2000(tca_s);
  const auto& dv = burn.dv_rtn_mps;
  header.comments = {
      "Manoeuvred trajectory of OBJECT" + std::to_string(object) + " planned by cavoid-cdm plan --dynamics " +
          cavoid::dynamics_name(dynamics) + " for CDM " + c.message_id + " (TCA " + c.tca_utc + ")",
      "CREATION_DATE is the CDM's TCA (the writer does not read the clock)",
      "IMPULSIVE BURN at " + cavoid::format_utc_since_2000(tca_s - burn.t_before_tca_s) + " UTC (" +
          cavoid::format_shortest(burn.t_before_tca_s) + " s before TCA): dv RTN = (" + cavoid::format_shortest(dv(0)) +
          ", " + cavoid::format_shortest(dv(1)) + ", " + cavoid::format_shortest(dv(2)) +
          ") m/s, |dv| = " + cavoid::format_shortest(dv.norm()) +
          " m/s, in the object's RTN frame at the burn; the first state is just after it",
      std::string("Propagation: ") +
          (dynamics == cavoid::Dynamics::j2
               ? "point mass + J2 (mu 3.986004418e14 m^3/s^2, J2 1.08262668e-3, R 6378137 m, pole = frame z)"
               : "point mass (mu 3.986004418e14 m^3/s^2)") +
          ", no drag; step " + cavoid::format_shortest(oem_step_s) + " s from the burn to TCA + one orbit (" +
          cavoid::format_shortest(period_s) + " s)"};
  cavoid::AtomicOutputFile oem_file(path);
  cavoid::write_oem_kvn(oem_file.stream(), header, points);
  oem_file.commit();
}

int run_plan(const PlanInputs& in, bool best, const std::string& thruster, std::optional<double> mass_kg,
             bool with_nlopt) {
  cavoid::refuse_output_over_inputs(in.out, in.files);
  if (in.files.size() > 1) {
    if (with_nlopt) throw cavoid::invalid_argument("--nlopt takes one FILE (plan was given several)");
    std::optional<cavoid::PropellantModel> prop;
    if (!thruster.empty()) prop = cavoid::PropellantModel{cavoid::find_thruster(thruster), mass_kg.value_or(1.0)};
    plan_dynamics(in, true, "several FILEs");
    if (!in.oem.empty()) throw cavoid::invalid_argument("--oem takes one FILE (plan was given several)");
    return cavoid::cli::run_plan_several(
        {in.files, in.hbr_m, requirement(in), window(in), in.step_s, in.object, in.out, best, prop}, program);
  }
  const auto req = requirement(in);
  const auto w = window(in);
  cavoid::detail::require_positive("--step-s", in.step_s);
  std::optional<cavoid::PropellantModel> propellant;
  if (!thruster.empty()) propellant = cavoid::PropellantModel{cavoid::find_thruster(thruster), mass_kg.value_or(1.0)};
  const cavoid::Conjunction c = read(in.files[0]);
  const double hbr = resolve_hbr(c, in.hbr_m);
  const cavoid::Dynamics dynamics = plan_dynamics(in, in.restitution.requested(), "a return (--restitution-*)");
  check_from_h_for(dynamics, in);
  const cavoid::AvoidanceProblem problem = make_problem(c, hbr, req, in.object, dynamics, w);
  check_from_h(problem, in);
  const cavoid::ExactAvoidancePlanner planner(problem);
  const cavoid::Pc2dResult before = problem.pc(problem.miss_before_m());
  // kepler, j2: every burn verified by nonlinear propagation and refined (docs/dynamics.md).
  std::unique_ptr<cavoid::BurnVerifier> verifier;
  if (dynamics != cavoid::Dynamics::cw)
    verifier = cavoid::make_verifier(dynamics, c, hbr, req, in.object, w.t_max_before_tca_s, problem.shared_model());
  if (!in.oem.empty()) {
    if (!verifier) throw cavoid::invalid_argument("--oem needs --dynamics kepler or j2 (the ephemeris is propagated)");
    if (!best && w.t_min_before_tca_s != w.t_max_before_tca_s)
      throw cavoid::invalid_argument("--oem writes one burn: give --best or --from-h equal to --to-h");
  }
  std::optional<cavoid::AvoidanceBurn> oem_burn;  // the row's refined burn, for --oem
  // The dynamics are verified to 72 h (docs/dynamics.md); beyond, the CDM's covariance, carried
  // and not propagated, is the larger error of any plan.
  constexpr double covariance_dominates_h = 72.0;
  if (verifier && in.from_h > covariance_dominates_h)
    std::cerr << program << ": warning: --from-h " << in.from_h << ": burns more than " << covariance_dominates_h
              << " h before TCA are verified against the dynamics only; the CDM covariance (not propagated) dominates "
                 "the error there (docs/dynamics.md, Limits)\n";
  std::optional<cavoid::cli::CdmRestitutionRows> returns;
  if (in.restitution.requested())
    returns.emplace(planner, cavoid::cli::cdm_return_window(in.restitution, problem.reference_orbit(), {}),
                    in.restitution.optimise_total, propellant);

  cavoid::AtomicOutputFile file(in.out);
  cavoid::CsvWriter csv(file.stream());
  cavoid::PlanCsvLayout layout;
  layout.propellant = propellant.has_value();
  layout.nlopt = with_nlopt;
  layout.restitution = returns.has_value();
  layout.verification = verifier != nullptr;
  for (const auto& col : cavoid::plan_csv_columns(layout)) csv.field(col);
  csv.end_row();
  int exit_status = cavoid::cli::exit_ok;
  auto write = [&](cavoid::AvoidanceBurn b, std::optional<double> prop, const cavoid::PcRestitutionPlan* plan) {
    // kepler, j2: dv_* become the refined burn; pc_after and miss_after_m stay the linear model's.
    std::optional<cavoid::RefinedBurn> refined;
    if (verifier && b.status != cavoid::AvoidanceStatus::failed) {
      refined = verifier->refine(b.t_before_tca_s, b.dv_rtn_mps,
                                 cavoid::linear_violation_slope(problem, b.t_before_tca_s, b.dv_rtn_mps));
      if (!refined->converged) {
        exit_status = cavoid::cli::exit_uncertified;
        std::cerr << program << ": t = " << b.t_before_tca_s << " s: verification: " << refined->message << "\n";
      }
      b.dv_rtn_mps = refined->dv_rtn_mps;
      b.dv_norm_mps = refined->dv_rtn_mps.norm();
      if (propellant) prop = propellant->propellant_kg(b.dv_norm_mps);
    }
    if (b.status != cavoid::AvoidanceStatus::failed) oem_burn = b;
    if (b.status == cavoid::AvoidanceStatus::failed || b.status == cavoid::AvoidanceStatus::uncertified) {
      exit_status = cavoid::cli::exit_uncertified;
      std::cerr << program << ": t = " << b.t_before_tca_s << " s: " << cavoid::plan_status_name(b.status) << ": "
                << b.message << "\n";
    }
    cavoid::write_plan_csv_cells(csv, layout, b, before.pc, problem.miss_before_m().norm(), prop);
    if (with_nlopt)
      cavoid::write_plan_csv_nlopt_cells(
          csv, b, cavoid::solve_avoidance_nlopt(problem, cavoid::BurnWindow::at(b.t_before_tca_s)));
    if (plan) {
      returns->write_cells(csv, *plan);
      if (plan->status != cavoid::SolveStatus::ok) {
        exit_status = cavoid::cli::exit_uncertified;
        std::cerr << program << ": t = " << b.t_before_tca_s << " s: return " << cavoid::plan_status_name(plan->status)
                  << ": " << plan->message << "\n";
      }
    }
    if (verifier)
      cavoid::write_plan_csv_verification_cells(csv, cavoid::dynamics_name(dynamics), refined ? &*refined : nullptr);
    csv.end_row();
  };
  // With a return: the row's plan, whose burn (the joint one with --optimise-total) the
  // avoidance columns describe.
  auto write_with_return = [&](const cavoid::PcRestitutionPlan& plan) {
    std::optional<double> prop;
    if (propellant && plan.burn.status != cavoid::AvoidanceStatus::failed)
      prop = propellant->propellant_kg(plan.burn.dv_norm_mps);
    write(plan.burn, prop, &plan);
  };
  if (best && returns) {
    write_with_return(returns->best_in(w, in.step_s));
  } else if (best) {
    const cavoid::AvoidanceBurn b = planner.best_in(w, in.step_s);
    std::optional<double> prop;
    if (propellant && b.status != cavoid::AvoidanceStatus::failed) prop = propellant->propellant_kg(b.dv_norm_mps);
    write(b, prop, nullptr);
  } else {
    cavoid::sweep_avoidance(planner, w, in.step_s, propellant, [&](const cavoid::AvoidanceSweepRow& r) {
      if (returns)
        write_with_return(returns->plan_at(r.burn.t_before_tca_s));
      else
        write(r.burn, r.propellant_kg, nullptr);
    });
  }
  file.commit();
  if (!in.oem.empty()) {
    if (!oem_burn) throw cavoid::no_solution("--oem: no burn was found, so there is no manoeuvred trajectory to write");
    write_oem(in.oem, c, in.object, dynamics, problem, *verifier, *oem_burn);
  }
  return exit_status;
}

int run_tradespace(const PlanInputs& in, std::optional<double> dv_max_mps, int dv_points) {
  if (in.files.size() > 1) throw cavoid::invalid_argument("tradespace takes one FILE");
  cavoid::refuse_output_over_inputs(in.out, in.files);
  const auto req = requirement(in);
  const auto w = window(in);
  cavoid::detail::require_positive("--step-s", in.step_s);
  // The row limit up front (issue 17: 1.4e8 or 1e12 rows ran for hours): burn times x --dv-points.
  const double rows = cavoid::BurnTimeGrid::count(w, in.step_s) * dv_points;
  if (!(rows <= static_cast<double>(cavoid::constants::max_rows)))
    throw cavoid::invalid_argument("tradespace would write " + cavoid::format_shortest(rows) + " rows (" +
                                   cavoid::format_shortest(cavoid::BurnTimeGrid::count(w, in.step_s)) +
                                   " burn times from --from-h/--to-h/--step-s x --dv-points " +
                                   std::to_string(dv_points) + "), more than the limit of " +
                                   std::to_string(cavoid::constants::max_rows) + " rows per run");
  // A bad --out is reported before any work (it was after the whole computation).
  cavoid::AtomicOutputFile file(in.out);
  const cavoid::Conjunction c = read(in.files[0]);
  const cavoid::Dynamics dynamics = plan_dynamics(in, false, "");
  check_from_h_for(dynamics, in);
  const cavoid::AvoidanceProblem problem = make_problem(c, resolve_hbr(c, in.hbr_m), req, in.object, dynamics, w);
  check_from_h(problem, in);
  const cavoid::ExactAvoidancePlanner planner(problem);
  // The dv axis: up to --dv-max-mps, or twice the largest minimum dv over the window.
  const double dv_max = dv_max_mps ? *dv_max_mps : cavoid::trade_space_dv_max(planner, w, in.step_s);
  cavoid::CsvWriter csv(file.stream());
  for (const auto& col : cavoid::trade_space_csv_columns()) csv.field(col);
  csv.end_row();
  int exit_status = cavoid::cli::exit_ok;
  cavoid::trade_space(planner, w, in.step_s, dv_max, dv_points, [&](const cavoid::TradeSpacePoint& p) {
    if (!p.minimum->usable()) exit_status = cavoid::cli::exit_uncertified;
    cavoid::write_trade_space_csv_row(csv, p);
  });
  file.commit();
  return exit_status;
}

void add_plan_options(CLI::App& cmd, PlanInputs& in) {
  cmd.add_option("FILE", in.files, "CDM file(s), KVN or XML")->required()->check(cavoid::cli::existing_input_file);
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
                 "point mass + J2, integrated). Default j2; cw with a return or several FILEs (CW only there)")
      ->check(CLI::IsMember({"cw", "kepler", "j2"}));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "cavoid-cdm: 2-D probability of collision (Pc) of CCSDS conjunction data messages (CDM 1.0 and\n"
      "the 2.0 draft, KVN or XML) and the minimum impulsive burn that brings it below a threshold.\n\n"
      "Pc: both objects' RTN position covariances are rotated to the inertial frame with their own\n"
      "state and summed; the encounter plane is perpendicular to the relative velocity; Pc is the\n"
      "Gaussian integral over the hard-body disk, exact to ~1e-12 relative (down to 1e-308, and\n"
      "log10_pc below that). A non-positive-definite 2x2 covariance is eigenvalue-clipped as CARA\n"
      "does ((1e-4 HBR)^2) and covariance_remediated says so. HBR: --hbr-m, else the CDM 2.0 HBR\n"
      "keywords summed, else a `COMMENT HBR = ...` line, else an error.\n\n"
      "Burns (plan, tradespace): dv in the manoeuvring object's RTN frame at the burn (radial,\n"
      "in-track, cross-track), linearised with --dynamics: j2 (default; point mass + J2 about the\n"
      "object's actual trajectory), kepler (exact two-body map, any e < 1) or cw (Clohessy-Wiltshire\n"
      "about the circle of its vis-viva semi-major axis); mu = 3.986004418e14 m^3/s^2, J2 =\n"
      "1.08262668e-3, R = 6378137 m. plan verifies kepler and j2 burns nonlinearly (see plan --help).\n"
      "See docs/conjunction.md and docs/dynamics.md.\n\n" +
          std::string(cavoid::cli::exit_status_help()),
      program};
  app.set_version_flag("--version", CAVOID_VERSION_STRING);
  app.require_subcommand(1);

  std::vector<std::string> pc_files;
  std::optional<double> pc_hbr;
  std::string pc_out = "-", miss = "projected";
  auto* pc_cmd = app.add_subcommand(
      "pc",
      "Pc of each FILE, one CSV row per file in the order given:\n"
      "file (as given), message_id, tca_utc, object1, object2 (designators), ref_frame, miss_m (|r1 - r2| at\n"
      "TCA), relative_speed_mps, hbr_m, pc, covariance_remediated (true|false), log10_pc, encounter_miss_m\n"
      "(the miss integrated over: projected on the encounter plane, or |r| with --miss cara), hbr_source\n"
      "(user|cdm|comment); then pc_method (2d|nc2d|nc3d), pc_recommended, nc2d (not implemented yet:\n"
      "empty), nc3d (the 3-D collision expectation, computed only where the 2-D usage checks flag the\n"
      "conjunction: 0.04 s to a minute each), usage_violations (';'-separated 2-D usage flags, empty\n"
      "when none), pc_max_dilution,\n"
      "dilution_scale_at_max, diluted (true|false). The pc column stays the 2-D value; when the 2-D\n"
      "assumptions fail a warning on standard error names the file, the flags and both values.");
  pc_cmd->add_option("FILE", pc_files, "CDM file(s)")->required()->check(cavoid::cli::existing_input_file);
  pc_cmd->add_option("--hbr-m", pc_hbr, "Combined hard-body radius [m] (default: from the CDM)")
      ->check(finite_positive);
  pc_cmd
      ->add_option("--miss", miss,
                   "projected: the relative position projected on the encounter plane (= CARA's Pc2D, states\n"
                   "at the true TCA); cara: |r| along its in-plane direction, as CARA's PcCircle (= Pc2D_NoAdj)")
      ->check(CLI::IsMember({"projected", "cara"}))
      ->capture_default_str();
  pc_cmd->add_option("--out", pc_out, "Output CSV ('-' for standard output)")->capture_default_str();
  MonteCarloInputs mc_in;
  pc_cmd->add_flag("--monte-carlo", mc_in.enabled,
                   "Also the two-body Monte Carlo Pc from TCA: columns pc_mc, pc_mc_lo95, pc_mc_hi95\n"
                   "(Clopper-Pearson 95 %), mc_hits, mc_trials");
  auto* mc_acc = pc_cmd
                     ->add_option("--mc-accuracy", mc_in.accuracy,
                                  "Monte Carlo: stop when the 95 % half-width is this fraction of the estimate")
                     ->check(finite_positive)
                     ->capture_default_str();
  auto* mc_max = pc_cmd->add_option("--mc-max-trials", mc_in.max_trials, "Monte Carlo: at most this many trials")
                     ->check(CLI::PositiveNumber)
                     ->capture_default_str();
  auto* mc_seed = pc_cmd->add_option("--seed", mc_in.seed, "Monte Carlo: generator seed")->capture_default_str();
  auto* mc_threads = pc_cmd->add_option("--threads", mc_in.threads, "Monte Carlo: worker threads (0: all cores)")
                         ->capture_default_str();
  for (auto* o : {mc_acc, mc_max, mc_seed, mc_threads}) o->needs("--monte-carlo");

  PlanInputs plan_in;
  bool best = false, with_nlopt = false;
  std::string thruster;
  std::optional<double> mass_kg;
  auto* plan_cmd = app.add_subcommand(
      "plan",
      "Minimum-|dv| burn that brings Pc to --max-pc (default 1e-4) or the encounter-plane miss to\n"
      "--min-miss-m, one CSV row per burn time from --from-h down to --to-h hours before TCA in steps\n"
      "of --step-s (--from-h 6 --to-h 6: one row), or with --best the one row at the optimal burn time\n"
      "in that window. Columns: t_before_tca_s, dv_min_mps, dv_radial_mps, dv_intrack_mps,\n"
      "dv_crosstrack_mps (RTN at the burn), pc_before, pc_after, miss_before_m, miss_after_m (encounter-\n"
      "plane miss), status (ok | not_needed: already below, dv 0 | uncertified | failed: empty cells),\n"
      "then propellant_kg with --thruster (rocket equation at its maximum I_sp from --mass-kg), then\n"
      "dv_nlopt_mps,nlopt_status with --nlopt (NLopt multistart, 2 starts: an independent check; the\n"
      "feasible set is not convex and it can stop in a worse local minimum).\n"
      "--dynamics kepler|j2 (j2 is the default): each burn is verified by propagating both objects\n"
      "(two-body, or two-body + J2), finding the new TCA and recomputing Pc there, and refined along\n"
      "its direction until the verified Pc (or miss) is within 1e-3 of the requirement; the row then\n"
      "ends with dynamics, pc_after_verified, miss_after_verified_m (encounter-plane miss at the new\n"
      "TCA), tca_shift_s (new TCA - CDM TCA), verify_iterations, and dv_min_mps, dv_* (and\n"
      "propellant_kg) are the refined burn; pc_after and miss_after_m stay the linear model's\n"
      "prediction for its own burn. --dynamics cw: the earlier columns and values.\n\n" +
          std::string(cavoid::cli::plan_several_help()));
  add_plan_options(*plan_cmd, plan_in);
  plan_cmd->add_flag("--best", best, "Only the optimal burn time in the window");
  auto* thruster_opt =
      plan_cmd->add_option("--thruster", thruster, "Add propellant_kg for this thruster: " + cavoid::thruster_names());
  plan_cmd
      ->add_option("--mass-kg", mass_kg,
                   "Spacecraft mass before the burn [kg], for propellant_kg (default 1 kg, as cavoid-sweep)")
      ->check(finite_positive)
      ->needs(thruster_opt);
  plan_cmd->add_flag("--nlopt", with_nlopt, "Also solve each row with NLopt");
  plan_cmd->add_option("--oem", plan_in.oem,
                       "Also write the manoeuvred trajectory of the one planned burn (--best, or --from-h = --to-h)\n"
                       "as a CCSDS OEM 2.0 (KVN, the CDM's frame, UTC): from the burn to TCA + one orbit every 60 s,\n"
                       "the burn in a COMMENT. Needs --dynamics kepler or j2");
  cavoid::cli::add_restitution_options(*plan_cmd, plan_in.restitution);
  plan_cmd->footer(cavoid::cli::plan_restitution_help());

  PlanInputs trade_in;
  trade_in.step_s = 600.0;
  std::optional<double> dv_max_mps;
  int dv_points = 41;
  auto* trade_cmd = app.add_subcommand(
      "tradespace",
      "The operator's trade space: for each burn time (--from-h down to --to-h, --step-s, default 600 s)\n"
      "and each dv magnitude on [0, --dv-max-mps] (--dv-points values), the Pc after the burn. Columns:\n"
      "t_before_tca_s, dv_mps, pc_optimal_direction (along that time's minimum-dv direction),\n"
      "pc_radial, pc_intrack, pc_crosstrack (pure axis burns, the better sign), dv_min_mps (the minimum\n"
      "dv at that time), threshold_pc (0 with --min-miss-m), status (of the minimum-dv solve).\n"
      "docs/make_conjunction_figures.py turns it into a figure.");
  add_plan_options(*trade_cmd, trade_in);
  trade_cmd->add_option("--dv-max-mps", dv_max_mps, "Largest dv [m/s] (default: twice the largest minimum dv)")
      ->check(finite_positive);
  trade_cmd->add_option("--dv-points", dv_points, "Number of dv values (>= 2)")
      ->check(CLI::Range(2, 100000))
      ->capture_default_str();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? cavoid::cli::exit_ok : cavoid::cli::exit_bad_input;
  }
  return cavoid::cli::run_reporting_errors(
      program,
      [&]() -> int {
        if (*pc_cmd) return run_pc(pc_files, pc_hbr, miss, pc_out, mc_in);
        if (*plan_cmd && plan_in.restitution.requested()) cavoid::cli::require_one_file(plan_in.files.size());
        if (*plan_cmd) return run_plan(plan_in, best, thruster, mass_kg, with_nlopt);
        return run_tradespace(trade_in, dv_max_mps, dv_points);
      },
      option_names);
}
