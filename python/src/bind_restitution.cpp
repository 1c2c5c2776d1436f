/// @file bind_restitution.cpp
/// Restitution (impulsive/restitution.hpp): the CW two-impulse return after TCA, its optimum
/// over a return window, and the avoidance burn that minimises avoidance + return.

#include <pybind11/stl.h>

#include "bindings.hpp"
#include "cavoid/avoidance/pc_restitution.hpp"
#include "cavoid/avoidance/restitution.hpp"
#include "cavoid/relative/cw_rendezvous.hpp"

namespace cavoid::python {

namespace {

void bind_return(py::module_& m) {
  py::class_<ReturnWindow>(m, "ReturnWindow",
                           "Return-burn times in seconds AFTER TCA: the first burn no earlier than start_after_tca_s, "
                           "the second no later than end_after_tca_s (0 <= start < end).")
      .def(py::init([](double start, double end) {
             ReturnWindow w{start, end};
             w.validate();
             return w;
           }),
           py::arg("start_after_tca_s"), py::arg("end_after_tca_s"))
      .def_static("after_within", &ReturnWindow::after_within, py::arg("after_s"), py::arg("within_s"),
                  "{after_s, after_s + within_s} (the CLIs' --restitution-after-h / --restitution-within-h).")
      .def_readwrite("start_after_tca_s", &ReturnWindow::start_after_tca_s, "[s after TCA]")
      .def_readwrite("end_after_tca_s", &ReturnWindow::end_after_tca_s, "[s after TCA]")
      .def("length_s", &ReturnWindow::length_s)
      .def("validate", &ReturnWindow::validate, py::arg("what") = "return window")
      .def("__repr__", [](const ReturnWindow& w) {
        return ReprBuilder("ReturnWindow")
            .field("start_after_tca_s", w.start_after_tca_s)
            .field("end_after_tca_s", w.end_after_tca_s)
            .str();
      });

  py::class_<CwReturn>(m, "CwReturn", "A two-impulse CW return: the relative state is zero after the second burn.")
      .def_readonly("t_1_after_tca_s", &CwReturn::t_1_after_tca_s)
      .def_readonly("t_2_after_tca_s", &CwReturn::t_2_after_tca_s)
      .def_readonly("dv_1_mps", &CwReturn::dv_1_mps, "(3,) CW frame at the first return burn [m/s]")
      .def_readonly("dv_2_mps", &CwReturn::dv_2_mps, "(3,) CW frame at the second return burn [m/s]")
      .def_readonly("dv_total_mps", &CwReturn::dv_total_mps, "|dv_1| + |dv_2| [m/s]")
      .def_readonly("drift_scale_m", &CwReturn::drift_scale_m,
                    "|r| + |v| / n at t_2 without the return [m]: the drift it removes")
      .def("__repr__", [](const CwReturn& r) {
        return ReprBuilder("CwReturn")
            .field("t_1_after_tca_s", r.t_1_after_tca_s)
            .field("t_2_after_tca_s", r.t_2_after_tca_s)
            .field("dv_total_mps", r.dv_total_mps)
            .str();
      });

  m.def("cw_state_at_tca_after_impulse", &cw_state_at_tca_after_impulse, py::arg("n_radps"), py::arg("dv_mps"),
        py::arg("t_before_tca_s"),
        "(6,) CW state at TCA [m, m/s] after an impulse t_before_tca_s [s] before TCA from rest at the reference.");
  m.def("cw_return", &cw_return, py::arg("orbit"), py::arg("state_at_tca"), py::arg("t_1_after_tca_s"),
        py::arg("t_2_after_tca_s"),
        "The return with burns t_1 and t_2 [s after TCA] from the CW state at TCA; InvalidArgument at a singular "
        "transfer time (in-plane at whole orbits and where tan(nT/2) = 3nT/8, out-of-plane every half orbit).");

  py::class_<ReturnSearchOptions>(m, "ReturnSearchOptions", "Grid and refinement settings of optimise_return.")
      .def(py::init<>())
      .def_readwrite("grid_points_per_period", &ReturnSearchOptions::grid_points_per_period)
      .def_readwrite("min_grid_intervals", &ReturnSearchOptions::min_grid_intervals)
      .def_readwrite("max_grid_intervals", &ReturnSearchOptions::max_grid_intervals)
      .def_readwrite("refine_candidates", &ReturnSearchOptions::refine_candidates)
      .def_readwrite("max_evaluations_per_refinement", &ReturnSearchOptions::max_evaluations_per_refinement)
      .def("validate", &ReturnSearchOptions::validate);
  m.def("return_grid_intervals", &return_grid_intervals, py::arg("orbit"), py::arg("window"),
        py::arg("options") = ReturnSearchOptions{},
        "Grid intervals optimise_return uses across `window`; InvalidArgument beyond max_grid_intervals.");

  py::class_<ReturnOptimum>(m, "ReturnOptimum", "The optimum return over a window, and how it was found.")
      .def_readonly("status", &ReturnOptimum::status)
      .def_readonly("message", &ReturnOptimum::message)
      .def_readonly("manoeuvre", &ReturnOptimum::manoeuvre)
      .def_readonly("grid_intervals", &ReturnOptimum::grid_intervals)
      .def_readonly("grid_evaluations", &ReturnOptimum::grid_evaluations)
      .def_readonly("refinement_evaluations", &ReturnOptimum::refinement_evaluations)
      .def("__repr__", [](const ReturnOptimum& r) {
        return ReprBuilder("ReturnOptimum")
            .field("status", std::string(status_name(r.status)))
            .field("dv_total_mps", r.manoeuvre.dv_total_mps)
            .str();
      });
  py::class_<ReturnAfterBurn>(m, "ReturnAfterBurn", "The optimal return after one planner's burn.")
      .def_readonly("state_at_tca", &ReturnAfterBurn::state_at_tca, "(6,) CW state at TCA after the burn [m, m/s]")
      .def_readonly("return_optimum", &ReturnAfterBurn::return_optimum)
      .def_readonly("dv_total_mps", &ReturnAfterBurn::dv_total_mps, "|dv| of the burn + |dv_1| + |dv_2| [m/s]")
      .def("__repr__", [](const ReturnAfterBurn& r) {
        return ReprBuilder("ReturnAfterBurn")
            .field("status", std::string(status_name(r.return_optimum.status)))
            .field("dv_total_mps", r.dv_total_mps)
            .str();
      });
  m.def("return_after_burn", &return_after_burn, py::arg("reference"), py::arg("burn"), py::arg("window"),
        py::arg("options") = ReturnSearchOptions{},
        "The optimal CW return about `reference` in `window` [s after TCA] after any planner's burn (a Burn: box "
        "exit, one Pc, several Pc; not_needed is no impulse). The keep-out at TCA is the caller's to check. "
        "InvalidArgument for a failed or blackout burn (no impulse), a burn time <= 0, or a bad window.");
  m.def("optimise_return", &optimise_return, py::arg("orbit"), py::arg("state_at_tca"), py::arg("window"),
        py::arg("options") = ReturnSearchOptions{},
        "Minimum |dv_1| + |dv_2| over return burns in `window` from the CW state at TCA (global to the grid's "
        "resolution; see restitution.hpp).");
}

void bind_plans(py::module_& m) {
  py::class_<RestitutionOptions>(m, "RestitutionOptions", "Settings of the joint (avoidance + return) search.")
      .def(py::init<>())
      .def_readwrite("return_search", &RestitutionOptions::return_search)
      .def_readwrite("direction_grid_points", &RestitutionOptions::direction_grid_points)
      .def_readwrite("direction_refinements", &RestitutionOptions::direction_refinements)
      .def("validate", &RestitutionOptions::validate);

  py::class_<RestitutionPlan>(m, "RestitutionPlan", "An avoidance burn, its optimal return, and the total.")
      .def_readonly("status", &RestitutionPlan::status)
      .def_readonly("message", &RestitutionPlan::message)
      .def_readonly("t_avoid_before_tca_s", &RestitutionPlan::t_avoid_before_tca_s)
      .def_readonly("dv_avoid_mps", &RestitutionPlan::dv_avoid_mps, "(3,) CW frame at the avoidance burn [m/s]")
      .def_readonly("dv_avoid_norm_mps", &RestitutionPlan::dv_avoid_norm_mps)
      .def_readonly("exit_axis", &RestitutionPlan::exit_axis)
      .def_readonly("r_tca_m", &RestitutionPlan::r_tca_m, "(3,) CW position at TCA [m], outside the box")
      .def_readonly("return_optimum", &RestitutionPlan::return_optimum)
      .def_readonly("dv_total_mps", &RestitutionPlan::dv_total_mps, "|dv_avoid| + |dv_return_1| + |dv_return_2|")
      .def("__repr__", [](const RestitutionPlan& p) {
        return ReprBuilder("RestitutionPlan")
            .field("status", std::string(status_name(p.status)))
            .field("dv_avoid_norm_mps", p.dv_avoid_norm_mps)
            .field("dv_total_mps", p.dv_total_mps)
            .str();
      });
  m.def("plan_avoidance_then_return", &plan_avoidance_then_return, py::arg("orbit"), py::arg("box"),
        py::arg("t_avoid_before_tca_s"), py::arg("window"), py::arg("options") = RestitutionOptions{},
        "The minimum-dv box exit at t_avoid_before_tca_s followed by its optimal return in `window`.");
  m.def("plan_minimum_total", &plan_minimum_total, py::arg("orbit"), py::arg("box"), py::arg("t_avoid_before_tca_s"),
        py::arg("window"), py::arg("options") = RestitutionOptions{},
        "The box-exit burn at t_avoid_before_tca_s that minimises avoidance + return in total (never dearer in "
        "total than plan_avoidance_then_return).");
}

void bind_pc_plans(py::module_& m) {
  py::class_<PcRestitutionOptions>(m, "PcRestitutionOptions", "Grid and refinement settings of plan_pc_minimum_total.")
      .def(py::init<>())
      .def_readwrite("return_search", &PcRestitutionOptions::return_search)
      .def_readwrite("boundary_angles", &PcRestitutionOptions::boundary_angles)
      .def_readwrite("null_points", &PcRestitutionOptions::null_points)
      .def_readwrite("refinements", &PcRestitutionOptions::refinements)
      .def_readwrite("max_evaluations_per_refinement", &PcRestitutionOptions::max_evaluations_per_refinement)
      .def("validate", &PcRestitutionOptions::validate);

  py::class_<PcRestitutionPlan>(m, "PcRestitutionPlan", "A Pc-sized avoidance burn, its optimal return and the total.")
      .def_readonly("status", &PcRestitutionPlan::status)
      .def_readonly("message", &PcRestitutionPlan::message)
      .def_readonly("burn", &PcRestitutionPlan::burn, "the avoidance burn (RTN at the burn), Pc after it")
      .def_readonly("return_optimum", &PcRestitutionPlan::return_optimum)
      .def_readonly("dv_total_mps", &PcRestitutionPlan::dv_total_mps, "|dv_avoid| + |dv_return_1| + |dv_return_2|")
      .def_readonly("grid_candidates", &PcRestitutionPlan::grid_candidates)
      .def_readonly("alpha_step_rad", &PcRestitutionPlan::alpha_step_rad,
                    "joint search: boundary-angle grid step, the resolution it is global to")
      .def_readonly("zeta_step_mps", &PcRestitutionPlan::zeta_step_mps, "joint search: null-direction grid step")
      .def("__repr__", [](const PcRestitutionPlan& p) {
        return ReprBuilder("PcRestitutionPlan")
            .field("status", std::string(status_name(p.status)))
            .field("dv_avoid_norm_mps", p.burn.dv_norm_mps)
            .field("dv_total_mps", p.dv_total_mps)
            .str();
      });
  m.def("plan_pc_avoidance_then_return", &plan_pc_avoidance_then_return, py::arg("planner"), py::arg("t_before_tca_s"),
        py::arg("window"), py::arg("options") = ReturnSearchOptions{},
        "The planner's minimum-|dv| burn t_before_tca_s [s] before TCA followed by its optimal return in `window`.");
  m.def("plan_pc_return_after_burn", &plan_pc_return_after_burn, py::arg("problem"), py::arg("burn"), py::arg("window"),
        py::arg("options") = ReturnSearchOptions{},
        "The optimal CW return in `window` after a given avoidance burn of the problem (e.g. a fixed-axis one, "
        "FixedAxisPlanner / constrained_plan_at): its state at TCA about the problem's reference orbit, then "
        "optimise_return; the return burns are free in direction. A not_needed burn is no impulse (a zero "
        "return); a failed or blackout burn gives a failed plan.");
  m.def("plan_pc_minimum_total", &plan_pc_minimum_total, py::arg("planner"), py::arg("t_before_tca_s"),
        py::arg("window"), py::arg("options") = PcRestitutionOptions{},
        "The burn meeting the planner's requirement that minimises avoidance + return in total (global to the "
        "grid resolution it reports; never dearer than plan_pc_avoidance_then_return).");
  m.def("plan_pc_best_time_by_total", &plan_pc_best_time_by_total, py::arg("planner"), py::arg("window"),
        py::arg("step_s"), py::arg("return_window"), py::arg("options") = ReturnSearchOptions{},
        "The burn time in `window` where the minimum-|dv| burn plus its optimal return costs least, and that plan.");
}

}  // namespace

void bind_restitution(py::module_& m) {
  bind_return(m);
  bind_plans(m);
  bind_pc_plans(m);
}

}  // namespace cavoid::python
