/// @file bind_electrostatic.cpp
/// Wang & Schaub (2009) three-phase charge schedule: planning, charge costs and the mu_I
/// optimum, the CVODE flight and the whole encounter, Debye compensation, the paper's
/// cases and design sweeps.

#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "bindings.hpp"
#include "cavoid/electrostatic/charge_cost.hpp"
#include "cavoid/electrostatic/charge_schedule.hpp"
#include "cavoid/electrostatic/charge_sweeps.hpp"
#include "cavoid/electrostatic/charged_simulation.hpp"
#include "cavoid/electrostatic/coulomb.hpp"
#include "cavoid/electrostatic/debye_compensation.hpp"
#include "cavoid/electrostatic/encounter_flight.hpp"
#include "cavoid/electrostatic/shielded_flight.hpp"
#include "cavoid/electrostatic/wang_schaub_cases.hpp"

namespace cavoid::python {

namespace {

std::string repr(const ChargeSchedule& s) {
  return ReprBuilder("ChargeSchedule")
      .field("branch", branch_name(s.branch))
      .field("t_A_s", s.t_A_s)
      .field("t_B_s", s.t_B_s)
      .field("t_II_s", s.t_II_s)
      .field("t_III_s", s.t_III_s)
      .field("Q_I_c2", s.Q_I_c2)
      .field("Q_II_c2", s.Q_II_c2)
      .field("Q_III_c2", s.Q_III_c2)
      .field("r_D_m", s.r_D_m)
      .str();
}

void bind_pair_and_request(py::module_& m) {
  py::class_<ChargedPair>(m, "ChargedPair", "Masses of the two craft [kg] and the Coulomb constant [N m^2/C^2].")
      .def(py::init([](double m1, double m2, double k) {
             ChargedPair p{m1, m2, k};
             p.validate();
             return p;
           }),
           py::arg("m1_kg"), py::arg("m2_kg"), py::arg("coulomb_constant") = constants::wang_schaub_coulomb_constant)
      .def_readwrite("m1_kg", &ChargedPair::m1_kg)
      .def_readwrite("m2_kg", &ChargedPair::m2_kg)
      .def_readwrite("coulomb_constant", &ChargedPair::coulomb_constant, "[N m^2/C^2]")
      .def("validate", &ChargedPair::validate)
      .def("mu_per_charge_product", &ChargedPair::mu_per_charge_product, "k_c (1/m1 + 1/m2) [m^3/s^2 per C^2].")
      .def("mu_from_charge_product", &ChargedPair::mu_from_charge_product, py::arg("q_c2"),
           "Eq. (6): mu [m^3/s^2] for the charge product Q [C^2].")
      .def("charge_product_from_mu", &ChargedPair::charge_product_from_mu, py::arg("mu_m3ps2"),
           "Inverse of Eq. (6): Q [C^2] for mu [m^3/s^2].")
      .def("__repr__", [](const ChargedPair& p) {
        return ReprBuilder("ChargedPair")
            .field("m1_kg", p.m1_kg)
            .field("m2_kg", p.m2_kg)
            .field("coulomb_constant", p.coulomb_constant)
            .str();
      });

  py::class_<TwoCraftState>(m, "TwoCraftState", "Inertial states of both craft [m, m/s].")
      .def(py::init([](const Vector3d& r1, const Vector3d& v1, const Vector3d& r2, const Vector3d& v2) {
             return TwoCraftState{r1, v1, r2, v2};
           }),
           py::arg("r1_m"), py::arg("v1_mps"), py::arg("r2_m"), py::arg("v2_mps"))
      .def_readwrite("r1_m", &TwoCraftState::r1_m)
      .def_readwrite("v1_mps", &TwoCraftState::v1_mps)
      .def_readwrite("r2_m", &TwoCraftState::r2_m)
      .def_readwrite("v2_mps", &TwoCraftState::v2_mps)
      .def("relative", &TwoCraftState::relative, "State of craft 2 relative to craft 1.")
      .def("__repr__", [](const TwoCraftState& s) {
        return ReprBuilder("TwoCraftState")
            .raw("r1_m", repr_vector(s.r1_m))
            .raw("v1_mps", repr_vector(s.v1_mps))
            .raw("r2_m", repr_vector(s.r2_m))
            .raw("v2_mps", repr_vector(s.v2_mps))
            .str();
      });

  py::enum_<ScheduleBranch>(m, "ScheduleBranch", "Where the Phase II symmetry point D lies.")
      .value("periapsis", ScheduleBranch::periapsis)
      .value("apoapsis", ScheduleBranch::apoapsis)
      .value("circular", ScheduleBranch::circular)
      .def(
          "__str__", [](ScheduleBranch v) { return std::string(branch_name(v)); }, py::prepend());

  py::class_<ScheduleRequest>(m, "ScheduleRequest",
                              "Trigger separation r_o [m], safety distance r_s [m] and factor gamma (closest "
                              "approach gamma r_s), Phase I mu_I < 0 [m^3/s^2], branch, t_B search tolerance.")
      .def(py::init([](double r_o, double r_s, double gamma, double mu_I, ScheduleBranch branch, double tol) {
             ScheduleRequest q;
             q.r_o_m = r_o, q.r_s_m = r_s, q.gamma = gamma, q.mu_I_m3ps2 = mu_I, q.branch = branch;
             q.relative_tolerance = tol;
             return q;
           }),
           py::arg("r_o_m") = 15.0, py::arg("r_s_m") = 7.0, py::arg("gamma") = 1.0, py::arg("mu_I_m3ps2") = -0.01,
           py::arg("branch") = ScheduleBranch::periapsis, py::arg("relative_tolerance") = 1e-11)
      .def_readwrite("r_o_m", &ScheduleRequest::r_o_m)
      .def_readwrite("r_s_m", &ScheduleRequest::r_s_m)
      .def_readwrite("gamma", &ScheduleRequest::gamma)
      .def_readwrite("mu_I_m3ps2", &ScheduleRequest::mu_I_m3ps2)
      .def_readwrite("branch", &ScheduleRequest::branch)
      .def_readwrite("relative_tolerance", &ScheduleRequest::relative_tolerance)
      .def("validate", &ScheduleRequest::validate)
      .def("__repr__", [](const ScheduleRequest& q) {
        return ReprBuilder("ScheduleRequest")
            .field("r_o_m", q.r_o_m)
            .field("r_s_m", q.r_s_m)
            .field("gamma", q.gamma)
            .field("mu_I_m3ps2", q.mu_I_m3ps2)
            .field("branch", branch_name(q.branch))
            .str();
      });
}

void bind_coulomb(py::module_& m) {
  m.def("debye_factor",
        py::vectorize([](double r_m, double debye_length_m) { return debye_factor(r_m, debye_length_m); }),
        py::arg("r_m"), py::arg("debye_length_m"),
        "Debye shielding factor (1 + r/lambda) exp(-r/lambda) of Eqs. (2)-(5); 1 for lambda = inf. Vectorised.");
}

void bind_schedule(py::module_& m) {
  py::class_<ChargeSchedule>(m, "ChargeSchedule",
                             "A planned three-phase schedule. Times [s] (Phase I starts at A), mu [m^3/s^2], charge "
                             "products Q [C^2] (1 uC^2 = 1e-12 C^2), radii [m], angles [rad].")
      .def_readonly("branch", &ChargeSchedule::branch)
      .def_readonly("t_A_s", &ChargeSchedule::t_A_s, "free drift from the initial state to A [s]")
      .def_readonly("t_B_s", &ChargeSchedule::t_B_s)
      .def_readonly("t_II_s", &ChargeSchedule::t_II_s)
      .def_readonly("t_III_s", &ChargeSchedule::t_III_s)
      .def_readonly("mu_I_m3ps2", &ChargeSchedule::mu_I_m3ps2)
      .def_readonly("mu_II_m3ps2", &ChargeSchedule::mu_II_m3ps2)
      .def_readonly("mu_III_m3ps2", &ChargeSchedule::mu_III_m3ps2)
      .def_readonly("Q_I_c2", &ChargeSchedule::Q_I_c2)
      .def_readonly("Q_II_c2", &ChargeSchedule::Q_II_c2)
      .def_readonly("Q_III_c2", &ChargeSchedule::Q_III_c2)
      .def_readonly("r_D_m", &ChargeSchedule::r_D_m)
      .def_readonly("r_min_ideal_m", &ChargeSchedule::r_min_ideal_m)
      .def_readonly("angle_AOD_rad", &ChargeSchedule::angle_AOD_rad)
      .def_readonly("angle_BOD_rad", &ChargeSchedule::angle_BOD_rad)
      .def_readonly("t_periapsis_I_s", &ChargeSchedule::t_periapsis_I_s)
      .def_readonly("at_A", &ChargeSchedule::at_A)
      .def_readonly("at_B", &ChargeSchedule::at_B)
      .def_readonly("at_C", &ChargeSchedule::at_C)
      .def_readonly("at_E", &ChargeSchedule::at_E)
      .def_readonly("exit_radius_error_m", &ChargeSchedule::exit_radius_error_m)
      .def_readonly("exit_direction_error_rad", &ChargeSchedule::exit_direction_error_rad)
      .def_readonly("iterations", &ChargeSchedule::iterations)
      .def_readonly("residual_m", &ChargeSchedule::residual_m)
      .def("J1_c2", &ChargeSchedule::J1_c2, "Eq. (66) peak charge product max |Q| [C^2].")
      .def("J2_c2", &ChargeSchedule::J2_c2, "Eq. (66) time-averaged |Q| over A to E [C^2].")
      .def("__repr__", [](const ChargeSchedule& s) { return repr(s); });

  m.def("plan_three_phase", &plan_three_phase, py::arg("initial"), py::arg("pair"), py::arg("request"),
        "Plans the three-phase schedule. InvalidArgument for bad input, NoSolution for valid input without a "
        "schedule (the message says which condition fails), ConvergenceError if the t_B search fails.");

  py::class_<TriggerPoint>(m, "TriggerPoint", "Free-drift geometry: time to A [s], state at A, impact parameter [m].")
      .def_readonly("t_A_s", &TriggerPoint::t_A_s)
      .def_readonly("at_A", &TriggerPoint::at_A)
      .def_readonly("impact_parameter_m", &TriggerPoint::impact_parameter_m)
      .def("__repr__", [](const TriggerPoint& p) {
        return ReprBuilder("TriggerPoint")
            .field("t_A_s", p.t_A_s)
            .field("impact_parameter_m", p.impact_parameter_m)
            .str();
      });
  m.def("find_trigger_point", &find_trigger_point, py::arg("relative"), py::arg("r_o_m"));
  m.def("circular_mu_I", &circular_mu_I, py::arg("at_A"), py::arg("rho_m"),
        "Eq. (24): circular-transition mu_I,c [m^3/s^2] for the state at A, rho = gamma r_s [m].");
  m.def("critical_impact_parameter_m", &critical_impact_parameter_m, py::arg("r_o_m"), py::arg("r_s_m"),
        "Theorem 3 corrected: d* = r_s sqrt(r_o / (3 r_o - 2 r_s)) [m].");
  m.def("minimum_phase_I_charge_product_c2", &minimum_phase_I_charge_product_c2, py::arg("pair"), py::arg("r_o_m"),
        py::arg("r_s_m"), py::arg("d_m"), py::arg("v0_mps"), "Eq. (61): lower bound of Q_I [C^2].");
  m.def("maximum_relative_speed_mps", &maximum_relative_speed_mps, py::arg("pair"), py::arg("q_max_c2"),
        py::arg("r_o_m"), py::arg("r_s_m"), py::arg("d_m"), "Eq. (63) corrected: largest turnable speed [m/s].");

  py::enum_<ChargeCost>(m, "ChargeCost", "j1: peak charge product; j2: time-averaged charge product (Eq. 66).")
      .value("j1", ChargeCost::j1)
      .value("j2", ChargeCost::j2)
      .def(
          "__str__", [](const py::object& v) { return py::str(v.attr("name")); }, py::prepend());
  py::class_<MuIOptimum>(m, "MuIOptimum", "The schedule at the cost-minimising mu_I.")
      .def_readonly("schedule", &MuIOptimum::schedule)
      .def_readonly("cost_c2", &MuIOptimum::cost_c2, "J1 or J2 at the optimum [C^2]")
      .def_readonly("on_lower_edge", &MuIOptimum::on_lower_edge)
      .def_readonly("on_upper_edge", &MuIOptimum::on_upper_edge)
      .def_readonly("evaluations", &MuIOptimum::evaluations)
      .def("__repr__", [](const MuIOptimum& o) {
        return ReprBuilder("MuIOptimum")
            .field("mu_I_m3ps2", o.schedule.mu_I_m3ps2)
            .field("cost_c2", o.cost_c2)
            .raw("on_lower_edge", o.on_lower_edge ? "True" : "False")
            .raw("on_upper_edge", o.on_upper_edge ? "True" : "False")
            .str();
      });
  m.def("optimise_mu_I", &optimise_mu_I, py::arg("initial"), py::arg("pair"), py::arg("request"), py::arg("cost"),
        py::arg("mu_I_max_abs") = 0.0,
        "Minimises J1 or J2 over |mu_I| in (|mu_I,c|, mu_I_max_abs] (<= 0: 100 |mu_I,c|) for the request's branch.");
  m.attr("optimize_mu_I") = m.attr("optimise_mu_I");  // the former spelling
}

void bind_flight(py::module_& m) {
  // Registered here (not in bind_shielded.cpp): fly_encounter's default argument needs it.
  py::enum_<FlightIntegrator>(m, "FlightIntegrator", "quadrature (default, exact) or cvode (independent check).")
      .value("quadrature", FlightIntegrator::quadrature)
      .value("cvode", FlightIntegrator::cvode)
      .def(
          "__str__", [](FlightIntegrator v) { return std::string(flight_integrator_name(v)); }, py::prepend());
  py::class_<CvodeOptions>(m, "CvodeOptions", "CVODE (Adams) tolerances: relative, absolute [m, m/s].")
      .def(py::init([](double rtol, double atol, long max_steps, int fp) {
             return CvodeOptions{rtol, atol, max_steps, fp};
           }),
           py::arg("relative_tolerance") = 1e-12, py::arg("absolute_tolerance") = 1e-12, py::arg("max_steps") = 1000000,
           py::arg("fixed_point_acceleration") = 0)
      .def_readwrite("relative_tolerance", &CvodeOptions::relative_tolerance)
      .def_readwrite("absolute_tolerance", &CvodeOptions::absolute_tolerance)
      .def_readwrite("max_steps", &CvodeOptions::max_steps)
      .def_readwrite("fixed_point_acceleration", &CvodeOptions::fixed_point_acceleration);

  py::enum_<Formulation>(m, "Formulation", "encke: deviation from each phase's conic; cowell: direct.")
      .value("encke", Formulation::encke)
      .value("cowell", Formulation::cowell)
      .def(
          "__str__", [](const py::object& v) { return py::str(v.attr("name")); }, py::prepend());

  py::class_<TrajectorySample>(m, "TrajectorySample")
      .def_readonly("t_from_A_s", &TrajectorySample::t_from_A_s)
      .def_readonly("phase", &TrajectorySample::phase)
      .def_readonly("relative", &TrajectorySample::relative);

  py::class_<SimulationOptions>(m, "SimulationOptions", "How simulate_schedule integrates (CVODE).")
      .def(py::init<>())
      .def_readwrite("formulation", &SimulationOptions::formulation)
      .def_readwrite("cvode", &SimulationOptions::cvode)
      .def_readwrite("sample_interval_s", &SimulationOptions::sample_interval_s, "> 0: sample every this [s]")
      .def_readwrite("on_sample", &SimulationOptions::on_sample, "callable(TrajectorySample) or None");

  py::class_<SimulationResult>(m, "SimulationResult", "CVODE flight of a schedule from A to E.")
      .def_readonly("r_min_m", &SimulationResult::r_min_m, "closest approach [m]")
      .def_readonly("t_r_min_from_A_s", &SimulationResult::t_r_min_from_A_s, "[s]")
      .def_readonly("at_E", &SimulationResult::at_E)
      .def_readonly("exit_angle_deg", &SimulationResult::exit_angle_deg, "[deg]")
      .def_readonly("exit_speed_change_mps", &SimulationResult::exit_speed_change_mps, "[m/s]")
      .def_readonly("steps", &SimulationResult::steps)
      .def("__repr__", [](const SimulationResult& r) {
        return ReprBuilder("SimulationResult")
            .field("r_min_m", r.r_min_m)
            .field("t_r_min_from_A_s", r.t_r_min_from_A_s)
            .field("exit_angle_deg", r.exit_angle_deg)
            .field("exit_speed_change_mps", r.exit_speed_change_mps)
            .raw("steps", std::to_string(r.steps))
            .str();
      });

  m.def("simulate_schedule", &simulate_schedule, py::arg("schedule"), py::arg("debye_length_m"),
        py::arg("options") = SimulationOptions{},
        "Flies `schedule` from A under Debye length [m] (inf: no shielding) with CVODE. InvalidArgument for a "
        "bad Debye length, IntegrationError if CVODE fails.");

  m.def(
      "fly_encounter",
      [](const TwoCraftState& initial, const ChargedPair& pair, const ChargeSchedule& schedule, double debye, double dt,
         const SimulationOptions& options, FlightIntegrator integrator) {
        std::vector<double> t, rel_r, rel_v, r1, r2;
        std::vector<int> phase;
        const SimulationResult result = fly_encounter(
            initial, pair, schedule, debye, dt,
            [&](const EncounterSample& s) {
              t.push_back(s.t_s);
              phase.push_back(s.phase);
              rel_r.insert(rel_r.end(), s.relative.r_m.data(), s.relative.r_m.data() + 3);
              rel_v.insert(rel_v.end(), s.relative.v_mps.data(), s.relative.v_mps.data() + 3);
              r1.insert(r1.end(), s.r1_m.data(), s.r1_m.data() + 3);
              r2.insert(r2.end(), s.r2_m.data(), s.r2_m.data() + 3);
            },
            options, integrator);
        const auto n = static_cast<py::ssize_t>(t.size());
        const std::vector<py::ssize_t> shape3{n, 3};
        py::dict track;
        track["t_s"] = py::array_t<double>(n, t.data());
        track["phase"] = py::array_t<int>(n, phase.data());
        track["relative_r_m"] = py::array_t<double>(shape3, rel_r.data());
        track["relative_v_mps"] = py::array_t<double>(shape3, rel_v.data());
        track["r1_m"] = py::array_t<double>(shape3, r1.data());
        track["r2_m"] = py::array_t<double>(shape3, r2.data());
        return py::make_tuple(result, track);
      },
      py::arg("initial"), py::arg("pair"), py::arg("schedule"), py::arg("debye_length_m"), py::arg("sample_interval_s"),
      py::arg("options") = SimulationOptions{}, py::arg("integrator") = FlightIntegrator::cvode,
      "The whole encounter (drift to A = phase 0, charged phases 1-3, coast = 4) sampled every "
      "sample_interval_s [s]: returns (SimulationResult, dict of NumPy arrays t_s, phase, relative_r_m, "
      "relative_v_mps, r1_m, r2_m (inertial, [m])).");
  m.def("encounter_sample_count", &encounter_sample_count, py::arg("schedule"), py::arg("sample_interval_s"));

  py::class_<CompensationOptions>(m, "CompensationOptions", "Shooting settings of compensate_debye.")
      .def(py::init<>())
      .def_readwrite("simulation", &CompensationOptions::simulation)
      .def_readwrite("tolerance", &CompensationOptions::tolerance)
      .def_readwrite("max_iterations", &CompensationOptions::max_iterations)
      .def_readwrite("jacobian_step", &CompensationOptions::jacobian_step)
      .def_readwrite("integrator", &CompensationOptions::integrator, "quadrature (default) or cvode");
  py::class_<CompensatedSchedule>(m, "CompensatedSchedule", "A schedule re-targeted for Debye shielding.")
      .def_readonly("schedule", &CompensatedSchedule::schedule)
      .def_readonly("check", &CompensatedSchedule::check, "CVODE flight of the compensated schedule")
      .def_readonly("converged", &CompensatedSchedule::converged)
      .def_readonly("iterations", &CompensatedSchedule::iterations)
      .def_readonly("residual", &CompensatedSchedule::residual)
      .def_readonly("extra_J1_c2", &CompensatedSchedule::extra_J1_c2, "[C^2]")
      .def_readonly("extra_J2_c2", &CompensatedSchedule::extra_J2_c2, "[C^2]")
      .def_readonly("message", &CompensatedSchedule::message)
      .def_readonly("force_vanishes", &CompensatedSchedule::force_vanishes,
                    "the shielding screens the force at gamma r_s: no schedule can be compensated")
      .def("__repr__", [](const CompensatedSchedule& c) {
        return ReprBuilder("CompensatedSchedule")
            .raw("converged", c.converged ? "True" : "False")
            .raw("iterations", std::to_string(c.iterations))
            .field("residual", c.residual)
            .field("extra_J1_c2", c.extra_J1_c2)
            .field("extra_J2_c2", c.extra_J2_c2)
            .str();
      });
  m.def("compensate_debye", &compensate_debye, py::arg("ideal"), py::arg("pair"), py::arg("r_o_m"), py::arg("rho_m"),
        py::arg("debye_length_m"), py::arg("options") = CompensationOptions{},
        "Re-targets `ideal` so that the shielded flight keeps r_min = rho [m] and exits at r_o [m]. Shooting "
        "failures are converged = False with a message, never raised.");
}

void bind_cases_and_sweeps(py::module_& m) {
  py::module_ ws = m.def_submodule("wang_schaub", "The test cases of Wang & Schaub (2009), SI units.");
  ws.def("eq64_pair", &wang_schaub::eq64_pair, "Eq. (64): two 50 kg craft, k_c = 8.99e9.");
  ws.def("eq64_request", &wang_schaub::eq64_request, py::arg("mu_I_m3ps2") = -0.01,
         py::arg("branch") = ScheduleBranch::periapsis, "Eq. (64): r_o = 15 m, r_s = 7 m, gamma = 1.");
  ws.def("eq65_state", &wang_schaub::eq65_state, "Eq. (65): d = 3 m at 0.02 m/s.");
  ws.def("eq67_state", &wang_schaub::eq67_state, "Eq. (67): d = 6 m at 0.03 m/s.");
  ws.def("eq62_state", &wang_schaub::eq62_state, py::arg("d_m"), "Eq. (62): craft 2 at (20, d, 0) m.");
  ws.attr("eq62_r_s_m") = wang_schaub::eq62_r_s_m;
  ws.attr("eq62_default_d_m") = wang_schaub::eq62_default_d_m;

  py::enum_<SweepPointStatus>(m, "SweepPointStatus", "Whether a sweep point has a schedule.")
      .value("ok", SweepPointStatus::ok)
      .value("no_solution", SweepPointStatus::no_solution)
      .def(
          "__str__", [](SweepPointStatus v) { return std::string(sweep_point_status_name(v)); }, py::prepend());

  py::class_<ImpactParameterPoint>(m, "ImpactParameterPoint", "A Fig. 8 sweep point (charge products [C^2]).")
      .def_readonly("d_m", &ImpactParameterPoint::d_m)
      .def_readonly("circular", &ImpactParameterPoint::circular)
      .def_readonly("Q_I_c2", &ImpactParameterPoint::Q_I_c2, "NaN when status is no_solution")
      .def_readonly("Q_II_c2", &ImpactParameterPoint::Q_II_c2, "NaN when status is no_solution")
      .def_readonly("status", &ImpactParameterPoint::status)
      .def_readonly("reason", &ImpactParameterPoint::reason, "the no_solution message, empty when ok")
      .def_readonly("q_multiple", &ImpactParameterPoint::q_multiple, "k of Q_I = k Q_I,c (1 for the circular row)")
      .def("__repr__", [](const ImpactParameterPoint& p) {
        return ReprBuilder("ImpactParameterPoint")
            .field("d_m", p.d_m)
            .raw("circular", p.circular ? "True" : "False")
            .field("q_multiple", p.q_multiple)
            .field("Q_I_c2", p.Q_I_c2)
            .field("Q_II_c2", p.Q_II_c2)
            .field("status", sweep_point_status_name(p.status))
            .str();
      });
  using ImpactSweep =
      std::vector<ImpactParameterPoint> (*)(const TwoCraftState&, const ChargedPair&, const ScheduleRequest&, double,
                                            double, int, const std::vector<double>&, bool);
  m.def("sweep_impact_parameter", static_cast<ImpactSweep>(&sweep_impact_parameter), py::arg("base"), py::arg("pair"),
        py::arg("request"), py::arg("d_min_m"), py::arg("d_max_m"), py::arg("points"), py::arg("q_multiples"),
        py::arg("feasible_only") = true,
        "Fig. 8 sweep of the charge products against the impact parameter d [m], both ends included: for each d "
        "the circular row and one row per multiple k of Q_I,c; feasible_only drops the no_solution points.");
  py::class_<MuIPoint>(m, "MuIPoint", "A Fig. 10 sweep point.")
      .def_readonly("mu_I_abs_m3ps2", &MuIPoint::mu_I_abs_m3ps2)
      .def_readonly("schedule", &MuIPoint::schedule, "meaningful only when status is ok")
      .def_readonly("status", &MuIPoint::status)
      .def_readonly("reason", &MuIPoint::reason)
      .def("__repr__", [](const MuIPoint& p) {
        return ReprBuilder("MuIPoint")
            .field("mu_I_abs_m3ps2", p.mu_I_abs_m3ps2)
            .field("status", sweep_point_status_name(p.status))
            .str();
      });
  using MuSweep = std::vector<MuIPoint> (*)(const TwoCraftState&, const ChargedPair&, const ScheduleRequest&, double,
                                            double, int, bool);
  m.def("sweep_mu_I", static_cast<MuSweep>(&sweep_mu_I), py::arg("initial"), py::arg("pair"), py::arg("request"),
        py::arg("mu_min_abs"), py::arg("mu_max_abs"), py::arg("points"), py::arg("feasible_only") = true,
        "Fig. 10 sweep over |mu_I| [m^3/s^2], log-spaced, both ends included (<= 0: just above |mu_I,c| and "
        "20 |mu_I,c|); feasible_only drops the no_solution points.");
}

}  // namespace

void bind_electrostatic(py::module_& m) {
  bind_pair_and_request(m);
  bind_coulomb(m);
  bind_schedule(m);
  bind_flight(m);
  bind_cases_and_sweeps(m);
}

}  // namespace cavoid::python
