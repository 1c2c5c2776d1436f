/// @file bind_multi.cpp
/// One burn for several conjunctions of the same manoeuvring object
/// (conjunction/multi_conjunction_avoidance.hpp) and the UTC time line of CDM TCAs.

#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "bindings.hpp"
#include "cavoid/avoidance/multi_conjunction_avoidance.hpp"
#include "cavoid/conjunction/utc_time.hpp"

namespace cavoid::python {

void bind_multi(py::module_& m) {
  m.def(
      "utc_seconds_since_2000", [](const std::string& text) { return utc_seconds_since_2000(text); }, py::arg("text"),
      "Seconds from 2000-01-01T00:00:00 UTC to a CCSDS date (YYYY-MM-DDThh:mm:ss[.d] or day-of-year "
      "YYYY-DDDThh:mm:ss[.d]), leap seconds not counted: for differences between TCAs.");

  py::class_<MultiAvoidanceOptions>(m, "MultiAvoidanceOptions", "Settings of MultiConjunctionPlanner.")
      .def(py::init<>())
      .def_readwrite("refinements", &MultiAvoidanceOptions::refinements)
      .def_readwrite("certificate_gap", &MultiAvoidanceOptions::certificate_gap)
      .def_readwrite("active_tolerance", &MultiAvoidanceOptions::active_tolerance)
      .def_readwrite("kkt_tolerance", &MultiAvoidanceOptions::kkt_tolerance)
      .def_readwrite("lower_bound_shortcut", &MultiAvoidanceOptions::lower_bound_shortcut)
      .def_readwrite("single", &MultiAvoidanceOptions::single);

  py::class_<MultiConjunctionOutcome>(m, "MultiConjunctionOutcome", "What the burn does to one of the conjunctions.")
      .def_readonly("t_before_tca_s", &MultiConjunctionOutcome::t_before_tca_s, "its own lead time [s]")
      .def_readonly("miss_before_m", &MultiConjunctionOutcome::miss_before_m, "(2,) [m]")
      .def_readonly("pc_before", &MultiConjunctionOutcome::pc_before)
      .def_readonly("miss_after_m", &MultiConjunctionOutcome::miss_after_m, "(2,) [m]")
      .def_readonly("pc_after", &MultiConjunctionOutcome::pc_after)
      .def_readonly("log_pc_after", &MultiConjunctionOutcome::log_pc_after)
      .def_readonly("violation_after", &MultiConjunctionOutcome::violation_after);

  py::class_<MultiAvoidanceBurn, Burn>(m, "MultiAvoidanceBurn",
                                       "One burn for several conjunctions (Burn's fields, t_before_tca_s before the "
                                       "earliest TCA).")
      .def_readonly("t_before_first_tca_s", &MultiAvoidanceBurn::t_before_tca_s,
                    "[s before the earliest TCA]: t_before_tca_s")
      .def_readonly("lower_bound_mps", &MultiAvoidanceBurn::lower_bound_mps,
                    "largest single-conjunction minimum: no burn avoiding all is smaller")
      .def_readonly("certified_global", &MultiAvoidanceBurn::certified_global,
                    "True when the burn attains lower_bound_mps (proven global); False: global to the grid")
      .def_readonly("conjunctions", &MultiAvoidanceBurn::conjunctions)
      .def("pc_before_max", &MultiAvoidanceBurn::pc_before_max)
      .def("pc_after_max", &MultiAvoidanceBurn::pc_after_max)
      .def("miss_before_min_m", &MultiAvoidanceBurn::miss_before_min_m)
      .def("miss_after_min_m", &MultiAvoidanceBurn::miss_after_min_m)
      .def("__repr__", [](const MultiAvoidanceBurn& b) {
        return ReprBuilder("MultiAvoidanceBurn")
            .field("status", std::string(avoidance_status_name(b.status)))
            .field("dv_norm_mps", b.dv_norm_mps)
            .field("lower_bound_mps", b.lower_bound_mps)
            .raw("certified_global", b.certified_global ? "True" : "False")
            .str();
      });

  py::class_<MultiConjunctionPlanner>(m, "MultiConjunctionPlanner",
                                      "Minimum-|dv| single burn keeping several conjunctions of the same "
                                      "manoeuvring object within their requirements, each at its own lead time.")
      .def(py::init([](const std::vector<const AvoidanceProblem*>& problems, const std::vector<double>& offsets,
                       const MultiAvoidanceOptions& options) {
             return new MultiConjunctionPlanner(problems, offsets, options);
           }),
           py::arg("problems"), py::arg("tca_offsets_s"), py::arg("options") = MultiAvoidanceOptions{},
           py::keep_alive<1, 2>(),
           "problems: AvoidanceProblems of one manoeuvring object; tca_offsets_s[i] = TCA_i - earliest TCA [s].")
      .def("__len__", &MultiConjunctionPlanner::size)
      .def("tca_offset_s", &MultiConjunctionPlanner::tca_offset_s, py::arg("i"))
      .def("shortest_period_s", &MultiConjunctionPlanner::shortest_period_s)
      .def("plan_at", &MultiConjunctionPlanner::plan_at, py::arg("t_before_first_tca_s"),
           "Minimum-|dv| burn t [s] before the earliest TCA (InvalidArgument unless t > 0).")
      .def("best_in", &MultiConjunctionPlanner::best_in, py::arg("window"), py::arg("step_s"),
           "The burn of least |dv| over `window` [s before the earliest TCA].");
}

}  // namespace cavoid::python
