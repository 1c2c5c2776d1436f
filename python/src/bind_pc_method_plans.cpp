/// @file bind_pc_method_plans.cpp
/// The operational plans under Nc2D / Nc3D (avoidance/pc_method_constraints.hpp: fixed axis,
/// execution error, trigger and blackouts at one burn time), one burn for several conjunctions
/// sized on each one's method (pc_method_several.hpp) and the several-conjunction burn with
/// its execution error (several_execution_error.hpp). Methods are named as in bind_nc.cpp:
/// '2d', 'nc2d', 'nc3d'.

#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "cavoid/avoidance/pc_method_constraints.hpp"
#include "cavoid/avoidance/pc_method_several.hpp"
#include "cavoid/avoidance/pc_method_several_constraints.hpp"
#include "cavoid/avoidance/several_execution_error.hpp"

namespace cavoid::python {
namespace {

std::vector<PcMethod> methods_from_names(const std::vector<std::string>& names) {
  std::vector<PcMethod> methods;
  methods.reserve(names.size());
  for (const std::string& name : names) methods.push_back(pc_method_from_name(name));
  return methods;
}

void bind_constrained(py::module_& m) {
  py::class_<PcMethodConstraints>(
      m, "PcMethodConstraints",
      "The constraints of one Nc2D / Nc3D plan, of one conjunction or several (PcMethodSeveralConstraints is "
      "the same class): operations (trigger_pc, compared with the method's Pc before the burn, for several "
      "the largest or aggregate; blackout windows, for several in seconds before the earliest TCA), axis (a "
      "fixed thrust axis in RTN at the burn, normalised by the planner; None: any direction, for several the "
      "2-D plan's direction) and error (the burn's 1-sigma execution error, for several mapped to each "
      "conjunction's TCA by its own map; ExecutionError(): executed exactly).")
      .def(py::init([](const OperationalConstraints& operations, const std::optional<Vector3d>& axis,
                       const ExecutionError& error) {
             return PcMethodConstraints{operations, axis, error};
           }),
           py::arg("operations") = OperationalConstraints{}, py::arg("axis") = py::none(),
           py::arg("error") = ExecutionError{})
      .def_readwrite("operations", &PcMethodConstraints::operations)
      .def_readwrite("axis", &PcMethodConstraints::axis, "(3,) RTN unit vector or None")
      .def_readwrite("error", &PcMethodConstraints::error);

  m.def(
      "plan_pc_method_axis_burn",
      [](const AvoidanceProblem& p, const Conjunction& c, const std::string& method, double t, const Vector3d& axis) {
        return plan_pc_method_axis_burn(p, c, pc_method_from_name(method), t, axis);
      },
      py::arg("problem"), py::arg("conjunction"), py::arg("method"), py::arg("t_before_tca_s"), py::arg("axis_rtn"),
      py::call_guard<py::gil_scoped_release>(),
      "The burn s * axis_rtn [m/s] (RTN at the burn, t_before_tca_s [s] before TCA) of least |s| found bringing the "
      "method's ('nc2d', 'nc3d') Pc to the problem's max_pc, without execution error: status uncertified (the "
      "crossing on each side of s = 0 by doubling then the Illinois method, not a proven minimum) or failed. "
      "InvalidArgument for '2d' (FixedAxisPlanner is exact), a zero axis or a miss requirement.");
  m.def(
      "plan_pc_method_constrained_burn",
      [](const AvoidanceProblem& p, const Conjunction& c, const std::string& method, double t,
         const PcMethodConstraints& constraints) {
        return plan_pc_method_constrained_burn(p, c, pc_method_from_name(method), t, constraints);
      },
      py::arg("problem"), py::arg("conjunction"), py::arg("method"), py::arg("t_before_tca_s"), py::arg("constraints"),
      py::call_guard<py::gil_scoped_release>(),
      "The 'nc2d' / 'nc3d' plan t_before_tca_s [s] before TCA under `constraints`: status blackout (pc_before and "
      "pc_after NaN, not evaluated), not_needed (the method's Pc before at or below the trigger), uncertified (a "
      "burn, RTN at the burn [m/s]; with an execution error pc_after includes it and pc_after_without_error is the "
      "Pc of the same burn without it) or failed. InvalidArgument for '2d', a miss requirement, or a bad axis, "
      "error, trigger or blackout.");
  m.def("burn_state_covariance_at_tca", &burn_state_covariance_at_tca, py::arg("problem"), py::arg("conjunction"),
        py::arg("t_before_tca_s"), py::arg("dv_rtn_mps"), py::arg("error"),
        "(6, 6) G C_dv G^T [m^2, m^2/s, m^2/s^2], inertial at TCA: the manoeuvring object's state covariance from "
        "the burn's execution error, G = [M B(t); M D(t)] the impulse's map (M its RTN-to-inertial rotation at TCA).");
  m.def(
      "pc_after_burn_with_error",
      [](const AvoidanceProblem& p, const Conjunction& c, const std::string& method, double t, const Vector3d& dv,
         const ExecutionError& error) {
        bool converged = false;
        const double pc = pc_after_burn_with_error(p, c, pc_method_from_name(method), t, dv, error, {}, &converged);
        return py::make_tuple(pc, converged);
      },
      py::arg("problem"), py::arg("conjunction"), py::arg("method"), py::arg("t_before_tca_s"), py::arg("dv_rtn_mps"),
      py::arg("error"),
      "(pc, converged): the method's ('nc2d', 'nc3d') Pc after the burn dv_rtn_mps [m/s] (RTN at the burn) with "
      "burn_state_covariance_at_tca added to the manoeuvring object's covariance. InvalidArgument for '2d' "
      "(pc_with_execution_error) or a bad error.");
}

void bind_several(py::module_& m) {
  py::class_<PcMethodSeveralBurn>(
      m, "PcMethodSeveralBurn",
      "One burn for several conjunctions sized on each one's method: burn."
      "conjunctions[i].pc_before / pc_after are conjunction i's method Pc (miss_* the 2-D "
      "model's); pc_before / pc_after the largest of them or, aggregate, 1 - prod(1 - Pc_i).")
      .def_readonly("burn", &PcMethodSeveralBurn::burn)
      .def_property_readonly("methods",
                             [](const PcMethodSeveralBurn& b) {
                               std::vector<std::string> names;
                               for (PcMethod method : b.methods) names.emplace_back(pc_method_name(method));
                               return names;
                             })
      .def_readonly("pc_before", &PcMethodSeveralBurn::pc_before)
      .def_readonly("pc_after", &PcMethodSeveralBurn::pc_after)
      .def_readonly("evaluations", &PcMethodSeveralBurn::evaluations)
      .def("__repr__", [](const PcMethodSeveralBurn& b) {
        return ReprBuilder("PcMethodSeveralBurn")
            .raw("status", std::string("PlanStatus.") + avoidance_status_name(b.burn.status))
            .field("dv_norm_mps", b.burn.dv_norm_mps)
            .field("pc_before", b.pc_before)
            .field("pc_after", b.pc_after)
            .str();
      });
  m.def(
      "plan_pc_method_several_burn",
      [](const MultiConjunctionPlanner& planner, const std::vector<Conjunction>& conjunctions,
         const std::vector<std::string>& methods, double t, bool aggregate) {
        const std::vector<PcMethod> parsed = methods_from_names(methods);
        py::gil_scoped_release release;
        return plan_pc_method_several_burn(planner, conjunctions, parsed, t, aggregate);
      },
      py::arg("planner"), py::arg("conjunctions"), py::arg("methods"), py::arg("t_before_first_tca_s"),
      py::arg("aggregate") = false,
      "The burn t [s] before the earliest TCA along the 2-D several-conjunction plan's direction, scaled to the "
      "first crossing of max_i Pc_i <= max_pc (aggregate: 1 - prod(1 - Pc_i) <= max_pc), Pc_i conjunction i's "
      "method ('2d', 'nc2d', 'nc3d'). conjunctions[i] is the one planner's problem i was built from. Status "
      "uncertified, not_needed or failed (never raises for a numerical failure).");

  // The several-conjunction plan takes the same constraints (a C++ alias of the same type).
  m.attr("PcMethodSeveralConstraints") = m.attr("PcMethodConstraints");
  py::class_<PcMethodSeveralConstrainedBurn, PcMethodSeveralBurn>(
      m, "PcMethodSeveralConstrainedBurn",
      "PcMethodSeveralBurn with pc_after_without_error: with an execution error and a burn, each Pc_i of the same "
      "burn without the error (burn.conjunctions[i].pc_after and pc_after include it); empty otherwise.")
      .def_readonly("pc_after_without_error", &PcMethodSeveralConstrainedBurn::pc_after_without_error);
  m.def(
      "plan_pc_method_several_constrained_burn",
      [](const MultiConjunctionPlanner& planner, const std::vector<Conjunction>& conjunctions,
         const std::vector<std::string>& methods, double t, bool aggregate,
         const PcMethodSeveralConstraints& constraints) {
        const std::vector<PcMethod> parsed = methods_from_names(methods);
        py::gil_scoped_release release;
        return plan_pc_method_several_constrained_burn(planner, conjunctions, parsed, t, aggregate, constraints);
      },
      py::arg("planner"), py::arg("conjunctions"), py::arg("methods"), py::arg("t_before_first_tca_s"),
      py::arg("aggregate") = false, py::arg("constraints") = PcMethodSeveralConstraints{},
      "plan_pc_method_several_burn under `constraints`: status blackout (not evaluated), not_needed (the largest or "
      "aggregate method Pc before at or below the trigger), uncertified (a burn; with an axis the nearer end of "
      "the violating interval along +-axis; with an execution error each Pc_i includes it) or failed. "
      "InvalidArgument for an execution error with a '2d' method, a zero axis or a target above the trigger.");
}

void bind_several_error(py::module_& m) {
  py::class_<SeveralExecutionErrorOptions>(m, "SeveralExecutionErrorOptions",
                                           "Settings of SeveralExecutionErrorPlanner.")
      .def(py::init<>())
      .def_readwrite("search", &SeveralExecutionErrorOptions::search, "the rays and the multistart over directions")
      .def_readwrite("axis_scan_ratio", &SeveralExecutionErrorOptions::axis_scan_ratio,
                     "scan factor of each side's ray with a fixed axis")
      .def("validate", &SeveralExecutionErrorOptions::validate);

  py::class_<SeveralExecutionErrorBurn, AggregateAvoidanceBurn>(
      m, "SeveralExecutionErrorBurn",
      "A several-conjunction burn whose conjunctions[i].pc_after (and pc_aggregate_after) include the burn's "
      "execution error.")
      .def_readonly("pc_after_without_error", &SeveralExecutionErrorBurn::pc_after_without_error,
                    "Pc_i with the CDM covariance alone (empty without a burn)")
      .def_readonly("dv_without_error_mps", &SeveralExecutionErrorBurn::dv_without_error_mps,
                    "|dv| of the error-free plan at the same time [m/s] (NaN if it failed)")
      .def_readonly("rays", &SeveralExecutionErrorBurn::rays)
      .def("pc_after_without_error_max", &SeveralExecutionErrorBurn::pc_after_without_error_max)
      .def("pc_aggregate_after_without_error", &SeveralExecutionErrorBurn::pc_aggregate_after_without_error);

  py::class_<SeveralExecutionErrorPlanner>(
      m, "SeveralExecutionErrorPlanner",
      "One burn for several conjunctions of one manoeuvring object with the burn's execution error in every 2-D "
      "Pc_i (each mapped by its own transition map at its own lead time); max_i Pc_i <= max_pc or, with "
      "options.aggregate, 1 - prod(1 - Pc_i) <= max_pc. A multistart over directions (or the two signs of "
      "options.axis): status uncertified when found.")
      .def(py::init<const std::vector<Conjunction>&, const std::vector<double>&, double, int, const AggregatePcOptions&,
                    const ExecutionError&, const SeveralExecutionErrorOptions&>(),
           py::arg("conjunctions"), py::arg("hbr_m"), py::arg("max_pc"), py::arg("manoeuvring_object"),
           py::arg("options"), py::arg("error"), py::arg("search") = SeveralExecutionErrorOptions{})
      .def("error_free", &SeveralExecutionErrorPlanner::error_free, py::return_value_policy::reference_internal)
      .def("error", &SeveralExecutionErrorPlanner::error)
      .def("__len__", &SeveralExecutionErrorPlanner::size)
      .def("max_pc", &SeveralExecutionErrorPlanner::max_pc)
      .def("shortest_period_s", &SeveralExecutionErrorPlanner::shortest_period_s)
      .def("pc_after", &SeveralExecutionErrorPlanner::pc_after, py::arg("t_before_first_tca_s"), py::arg("dv_rtn_mps"),
           "Pc_i with the execution error of dv [m/s] (RTN at the burn), in order.")
      .def("requirement_pc", &SeveralExecutionErrorPlanner::requirement_pc, py::arg("pc"),
           "max_i pc_i, or 1 - prod(1 - pc_i) with options.aggregate.")
      .def("plan_at", &SeveralExecutionErrorPlanner::plan_at, py::arg("t_before_first_tca_s"),
           py::call_guard<py::gil_scoped_release>(),
           "The least burn found t [s] before the earliest TCA: uncertified, not_needed or failed (see message).")
      .def("unburnt", &SeveralExecutionErrorPlanner::unburnt, py::arg("t_before_first_tca_s"));
}

}  // namespace

void bind_pc_method_plans(py::module_& m) {
  bind_constrained(m);
  bind_several(m);
  bind_several_error(m);
}

}  // namespace cavoid::python
