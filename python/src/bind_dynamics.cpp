/// @file bind_dynamics.cpp
/// The dynamics of a burn (avoidance/dynamics.hpp): the cw / kepler / j2 linear maps for the
/// planners, the nonlinear verification and refinement of a planned burn
/// (avoidance/burn_verification.hpp), and the same for one burn over several conjunctions
/// (avoidance/several_conjunctions.hpp, avoidance/several_verification.hpp).

#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "cavoid/avoidance/dynamics.hpp"
#include "cavoid/avoidance/exact_avoidance.hpp"
#include "cavoid/avoidance/several_verification.hpp"

namespace cavoid::python {

void bind_dynamics(py::module_& m) {
  py::enum_<Dynamics>(m, "Dynamics",
                      "Linear map of a burn and its verification: cw (Clohessy-Wiltshire, not verified), kepler "
                      "(exact two-body map, verified under two-body), j2 (point mass + J2, verified under J2).")
      .value("cw", Dynamics::cw)
      .value("kepler", Dynamics::kepler)
      .value("j2", Dynamics::j2)
      .def(
          "__str__", [](Dynamics d) { return std::string(dynamics_name(d)); }, py::prepend());
  m.def("parse_dynamics", &parse_dynamics, py::arg("name"), "'cw', 'kepler' or 'j2' to Dynamics.");

  m.def(
      "make_transition_model",
      [](Dynamics d, const Conjunction& c, int object, double t_max) {
        return std::const_pointer_cast<LinearTransitionModel>(make_transition_model(d, c, object, t_max));
      },
      py::arg("dynamics"), py::arg("conjunction"), py::arg("manoeuvring_object"), py::arg("t_max_before_tca_s"),
      "The linear model of the manoeuvring object (1 or 2) for burns up to t_max_before_tca_s [s] before TCA; "
      "pass it to AvoidanceProblem(..., model=...). j2 integrates the reference trajectory once (CVODE).");

  py::class_<VerificationOptions>(m, "VerificationOptions", "Settings of BurnVerifier (see docs/dynamics.md).")
      .def(py::init<>())
      .def_readwrite("relative_tolerance", &VerificationOptions::relative_tolerance,
                     "|Pc / max_pc - 1| accepted without refinement")
      .def_readwrite("max_iterations", &VerificationOptions::max_iterations)
      .def_readwrite("max_step_factor", &VerificationOptions::max_step_factor)
      .def_readwrite("max_tca_shift_s", &VerificationOptions::max_tca_shift_s)
      .def_readwrite("deviation_by_quadrature", &VerificationOptions::deviation_by_quadrature,
                     "the burn's deviation by variation of constants first (False: CVODE always)");

  py::class_<VerifiedEncounter>(m, "VerifiedEncounter", "The encounter after a burn under the nonlinear dynamics.")
      .def_readonly("found", &VerifiedEncounter::found, "False: no range-rate root within max_tca_shift_s")
      .def_readonly("message", &VerifiedEncounter::message)
      .def_readonly("tca_shift_s", &VerifiedEncounter::tca_shift_s, "new TCA - CDM TCA [s]")
      .def_readonly("miss_m", &VerifiedEncounter::miss_m, "(2,) encounter-plane miss at the new TCA [m]")
      .def_readonly("miss_distance_m", &VerifiedEncounter::miss_distance_m)
      .def_readonly("pc", &VerifiedEncounter::pc)
      .def_readonly("log_pc", &VerifiedEncounter::log_pc)
      .def_readonly("violation", &VerifiedEncounter::violation, "ln(Pc / max_pc) or ln(min_miss / miss)")
      .def_readonly("at_new_tca", &VerifiedEncounter::at_new_tca, "both states at the new TCA")
      .def_readonly("deviation_passes", &VerifiedEncounter::deviation_passes,
                    "Picard passes of the deviation; 0: integrated by CVODE");

  py::class_<RefinedBurn>(m, "RefinedBurn", "A planned burn verified and refined under the nonlinear dynamics.")
      .def_readonly("dv_rtn_mps", &RefinedBurn::dv_rtn_mps, "(3,) refined burn, RTN at the burn [m/s]")
      .def_readonly("encounter", &RefinedBurn::encounter)
      .def_readonly("iterations", &RefinedBurn::iterations, "verified propagations beyond the first")
      .def_readonly("converged", &RefinedBurn::converged)
      .def_readonly("message", &RefinedBurn::message)
      .def("__repr__", [](const RefinedBurn& r) {
        return "RefinedBurn(|dv|=" + repr_number(r.dv_rtn_mps.norm()) + " m/s, pc=" + repr_number(r.encounter.pc) +
               ", iterations=" + std::to_string(r.iterations) + ", converged=" + (r.converged ? "True" : "False") + ")";
      });

  py::class_<BurnVerifier>(m, "BurnVerifier", "Nonlinear verification and refinement of one conjunction's burns.")
      .def("evaluate", &BurnVerifier::evaluate, py::arg("t_before_tca_s"), py::arg("dv_rtn_mps"),
           "The encounter after dv_rtn_mps (RTN at the burn) t_before_tca_s seconds before TCA.")
      .def("refine", &BurnVerifier::refine, py::arg("t_before_tca_s"), py::arg("dv_plan_rtn_mps"),
           py::arg("linear_slope"), "Verifies and refines a planned burn (linear_slope: linear_violation_slope).");

  m.def(
      "make_verifier",
      [](Dynamics d, const Conjunction& c, double hbr_m, const AvoidanceRequirement& req, int object, double t_max,
         std::shared_ptr<LinearTransitionModel> model,
         const VerificationOptions& options) { return make_verifier(d, c, hbr_m, req, object, t_max, model, options); },
      py::arg("dynamics"), py::arg("conjunction"), py::arg("hbr_m"), py::arg("requirement"),
      py::arg("manoeuvring_object"), py::arg("t_max_before_tca_s"), py::arg("model") = nullptr,
      py::arg("options") = VerificationOptions{},
      "The verifier of the dynamics' burns (cw: verified under J2); a j2 model's reference trajectory is shared.");
  m.def("linear_violation_slope", &linear_violation_slope, py::arg("problem"), py::arg("t_before_tca_s"),
        py::arg("dv_rtn_mps"), "d violation / d s at s = 1 of the linear model for dv(s) = s dv (refine's slope).");
  m.def(
      "plan_and_verify",
      [](const AvoidanceProblem& problem, const BurnVerifier& verifier, double t) {
        const ExactAvoidancePlanner planner(problem);
        const AvoidanceBurn b = planner.plan_at(t);
        const RefinedBurn r = b.status == AvoidanceStatus::failed
                                  ? RefinedBurn{}
                                  : verifier.refine(t, b.dv_rtn_mps, linear_violation_slope(problem, t, b.dv_rtn_mps));
        return py::make_tuple(b, r);
      },
      py::arg("problem"), py::arg("verifier"), py::arg("t_before_tca_s"),
      "(AvoidanceBurn, RefinedBurn): the exact linear plan at one burn time and its verification / refinement "
      "(RefinedBurn() with converged False when the plan failed).");

  py::class_<SeveralConjunctions>(m, "SeveralConjunctions", "Problems and TCA offsets of several conjunctions.")
      .def_readonly("problems", &SeveralConjunctions::problems)
      .def_readonly("tca_offsets_s", &SeveralConjunctions::tca_offsets_s, "TCA_i - earliest TCA [s]")
      .def_readonly("warnings", &SeveralConjunctions::warnings);
  m.def(
      "several_conjunctions",
      [](const std::vector<Conjunction>& cs, const std::vector<double>& hbr, const AvoidanceRequirement& req,
         int object, Dynamics d, double t_max) { return several_conjunctions(cs, hbr, req, object, d, t_max); },
      py::arg("conjunctions"), py::arg("hbr_m"), py::arg("requirement"), py::arg("manoeuvring_object"),
      py::arg("dynamics") = Dynamics::cw, py::arg("t_max_before_first_tca_s") = 86400.0,
      "One problem per conjunction (each map from its own CDM's TCA state) and their TCA offsets.");

  py::class_<RefinedSeveralBurn>(m, "RefinedSeveralBurn", "One burn for several conjunctions, verified and refined.")
      .def_readonly("dv_rtn_mps", &RefinedSeveralBurn::dv_rtn_mps, "(3,) refined burn [m/s]")
      .def_readonly("encounters", &RefinedSeveralBurn::encounters, "per conjunction")
      .def_readonly("iterations", &RefinedSeveralBurn::iterations)
      .def_readonly("converged", &RefinedSeveralBurn::converged)
      .def_readonly("message", &RefinedSeveralBurn::message)
      .def("pc_max", &RefinedSeveralBurn::pc_max)
      .def("miss_min_m", &RefinedSeveralBurn::miss_min_m);
  py::class_<SeveralBurnVerifier>(m, "SeveralBurnVerifier",
                                  "One verifier per conjunction; refine() scales the burn until the largest verified "
                                  "Pc meets the threshold.")
      .def(py::init<Dynamics, const std::vector<Conjunction>&, const std::vector<double>&, const AvoidanceRequirement&,
                    int, const SeveralConjunctions&, double, const VerificationOptions&>(),
           py::arg("dynamics"), py::arg("conjunctions"), py::arg("hbr_m"), py::arg("requirement"),
           py::arg("manoeuvring_object"), py::arg("several"), py::arg("t_max_before_first_tca_s"),
           py::arg("options") = VerificationOptions{})
      .def("__len__", &SeveralBurnVerifier::size)
      .def("refine", &SeveralBurnVerifier::refine, py::arg("t_before_first_tca_s"), py::arg("dv_plan_rtn_mps"))
      .def("refine_aggregate", &SeveralBurnVerifier::refine_aggregate, py::arg("t_before_first_tca_s"),
           py::arg("dv_plan_rtn_mps"), py::arg("max_pc"),
           "refine with the verified total risk 1 - prod(1 - Pc_i) brought to max_pc.")
      .def("refine_with_execution_error", &SeveralBurnVerifier::refine_with_execution_error,
           py::arg("t_before_first_tca_s"), py::arg("dv_plan_rtn_mps"), py::arg("error"),
           "refine with the burn's execution error in every verified Pc_i (a max_pc requirement; ExecutionError() "
           "gives refine exactly).")
      .def("refine_aggregate_with_execution_error", &SeveralBurnVerifier::refine_aggregate_with_execution_error,
           py::arg("t_before_first_tca_s"), py::arg("dv_plan_rtn_mps"), py::arg("max_pc"), py::arg("error"));
}

}  // namespace cavoid::python
