/// @file bind_shielded.cpp
/// The Debye-shielded flight by quadrature (the default flight), the Debye-length sweep and
/// the schedule robust to the plasma.

#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <limits>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "cavoid/electrostatic/debye_sweep.hpp"
#include "cavoid/electrostatic/robust_schedule.hpp"
#include "cavoid/electrostatic/shielded_flight.hpp"
#include "cavoid/numerics/quadrature.hpp"

namespace cavoid::python {

namespace {

void bind_quadrature_flight(py::module_& m) {
  py::class_<QuadratureTolerance>(m, "QuadratureTolerance", "Adaptive Gauss-Kronrod acceptance.")
      .def(py::init([](double rel, double abs, int max_sub) {
             return QuadratureTolerance{rel, abs, max_sub};
           }),
           py::arg("relative") = 1e-13, py::arg("absolute") = 0.0, py::arg("max_subintervals") = 64)
      .def_readwrite("relative", &QuadratureTolerance::relative)
      .def_readwrite("absolute", &QuadratureTolerance::absolute)
      .def_readwrite("max_subintervals", &QuadratureTolerance::max_subintervals)
      .def("validate", &QuadratureTolerance::validate);

  py::class_<ShieldedFlightOptions>(m, "ShieldedFlightOptions", "Settings of the quadrature flight.")
      .def(py::init<>())
      .def_readwrite("quadrature", &ShieldedFlightOptions::quadrature)
      .def_readwrite("near_circular_eccentricity", &ShieldedFlightOptions::near_circular_eccentricity)
      .def_readwrite("near_circular_cvode", &ShieldedFlightOptions::near_circular_cvode)
      .def("validate", &ShieldedFlightOptions::validate);

  py::enum_<PhaseMethod>(m, "PhaseMethod", "How a constant-charge phase was flown.")
      .value("quadrature", PhaseMethod::quadrature)
      .value("cvode_near_circular", PhaseMethod::cvode_near_circular)
      .value("conic_near_circular", PhaseMethod::conic_near_circular)
      .def(
          "__str__", [](PhaseMethod v) { return std::string(phase_method_name(v)); }, py::prepend());

  py::class_<ShieldedPhase>(m, "ShieldedPhase", "One constant-charge phase flown for a duration.")
      .def_readonly("at_end", &ShieldedPhase::at_end)
      .def_readonly("r_min_m", &ShieldedPhase::r_min_m)
      .def_readonly("t_r_min_s", &ShieldedPhase::t_r_min_s, "from the phase start [s]")
      .def_readonly("energy_m2ps2", &ShieldedPhase::energy_m2ps2)
      .def_readonly("h_m2ps", &ShieldedPhase::h_m2ps)
      .def_readonly("periapsis_m", &ShieldedPhase::periapsis_m)
      .def_readonly("apoapsis_m", &ShieldedPhase::apoapsis_m, "inf for an unbound phase")
      .def_readonly("method", &ShieldedPhase::method)
      .def_readonly("evaluations", &ShieldedPhase::evaluations)
      .def("__repr__", [](const ShieldedPhase& p) {
        return ReprBuilder("ShieldedPhase")
            .field("r_min_m", p.r_min_m)
            .field("periapsis_m", p.periapsis_m)
            .field("apoapsis_m", p.apoapsis_m)
            .field("method", phase_method_name(p.method))
            .str();
      });
  m.def("propagate_shielded_phase", &propagate_shielded_phase, py::arg("start"), py::arg("mu_m3ps2"),
        py::arg("debye_length_m"), py::arg("duration_s"), py::arg("options") = ShieldedFlightOptions{},
        "Flies the relative state `start` for duration_s [s] under mu [m^3/s^2] and Debye length [m] by "
        "energy / angular-momentum quadrature (no ODE). ConvergenceError if a quadrature fails.");

  py::class_<ShieldedFlight>(m, "ShieldedFlight", "A three-phase schedule flown by quadrature from A.")
      .def_readonly("r_min_m", &ShieldedFlight::r_min_m)
      .def_readonly("t_r_min_from_A_s", &ShieldedFlight::t_r_min_from_A_s)
      .def_readonly("at_B", &ShieldedFlight::at_B)
      .def_readonly("at_C", &ShieldedFlight::at_C)
      .def_readonly("at_E", &ShieldedFlight::at_E)
      .def_readonly("exit_angle_deg", &ShieldedFlight::exit_angle_deg)
      .def_readonly("exit_speed_change_mps", &ShieldedFlight::exit_speed_change_mps)
      .def_property_readonly(
          "phases", [](const ShieldedFlight& f) { return std::vector<ShieldedPhase>(f.phases, f.phases + 3); },
          "[Phase I, II, III]")
      .def("__repr__", [](const ShieldedFlight& f) {
        return ReprBuilder("ShieldedFlight")
            .field("r_min_m", f.r_min_m)
            .field("exit_angle_deg", f.exit_angle_deg)
            .field("exit_speed_change_mps", f.exit_speed_change_mps)
            .str();
      });
  m.def("fly_schedule_shielded", &fly_schedule_shielded, py::arg("schedule"), py::arg("debye_length_m"),
        py::arg("options") = ShieldedFlightOptions{}, "Quadrature flight of `schedule` from its point A.");

  m.def("to_simulation_result", &to_simulation_result, py::arg("flight"));
  m.def("fly_schedule", &fly_schedule, py::arg("schedule"), py::arg("debye_length_m"),
        py::arg("integrator") = FlightIntegrator::quadrature, py::arg("cvode") = SimulationOptions{},
        py::arg("quadrature") = ShieldedFlightOptions{},
        "Flies `schedule` at Debye length [m] by the chosen integrator; a SimulationResult either way.");
  m.def("sample_schedule_shielded", &sample_schedule_shielded, py::arg("schedule"), py::arg("debye_length_m"),
        py::arg("sample_interval_s"), py::arg("on_sample"), py::arg("options") = ShieldedFlightOptions{},
        "The quadrature flight with samples every sample_interval_s [s] passed to on_sample(TrajectorySample).");
}

void bind_debye_sweep(py::module_& m) {
  m.attr("max_debye_sweep_points") = max_debye_sweep_points;
  py::class_<DebyeSweepGrid>(m, "DebyeSweepGrid", "Debye lengths from from_m to to_m [m], even or log spacing.")
      .def(py::init([](double from, double to, int points, bool log_spacing) {
             DebyeSweepGrid g;
             g.from_m = from, g.to_m = to, g.points = points, g.log_spacing = log_spacing;
             g.validate();
             return g;
           }),
           py::arg("from_m") = 10.0, py::arg("to_m") = 1000.0, py::arg("points") = 200, py::arg("log_spacing") = false)
      .def_readwrite("from_m", &DebyeSweepGrid::from_m)
      .def_readwrite("to_m", &DebyeSweepGrid::to_m)
      .def_readwrite("points", &DebyeSweepGrid::points)
      .def_readwrite("log_spacing", &DebyeSweepGrid::log_spacing)
      .def("validate", &DebyeSweepGrid::validate)
      .def("at", &DebyeSweepGrid::at, py::arg("k"));
  py::class_<DebyeSweepOptions>(m, "DebyeSweepOptions")
      .def(py::init([](FlightIntegrator integrator, bool compensate) {
             return DebyeSweepOptions{integrator, compensate};
           }),
           py::arg("integrator") = FlightIntegrator::quadrature, py::arg("compensate") = false)
      .def_readwrite("integrator", &DebyeSweepOptions::integrator)
      .def_readwrite("compensate", &DebyeSweepOptions::compensate);
  m.def(
      "sweep_debye_length",
      [](const ChargeSchedule& schedule, const ChargedPair& pair, double r_o_m, double rho_m,
         const DebyeSweepGrid& grid, const DebyeSweepOptions& options) {
        std::vector<double> debye, r_min, angle, speed, comp_r_min, extra_j1, extra_j2;
        std::vector<int> converged;
        {
          py::gil_scoped_release release;
          SignalCheck check_signals;
          sweep_debye_length(schedule, pair, r_o_m, rho_m, grid, options, [&](const DebyeSweepPoint& p) {
            check_signals();
            debye.push_back(p.debye_m);
            r_min.push_back(p.flight.r_min_m);
            angle.push_back(p.flight.exit_angle_deg);
            speed.push_back(p.flight.exit_speed_change_mps);
            if (p.compensated) {
              converged.push_back(p.compensated->converged ? 1 : 0);
              comp_r_min.push_back(p.compensated->check.r_min_m);
              extra_j1.push_back(p.compensated->extra_J1_c2);
              extra_j2.push_back(p.compensated->extra_J2_c2);
            }
          });
        }
        auto column = [](const std::vector<double>& v) {
          return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
        };
        py::dict out;
        out["debye_m"] = column(debye);
        out["r_min_m"] = column(r_min);
        out["exit_angle_deg"] = column(angle);
        out["exit_speed_change_mps"] = column(speed);
        if (options.compensate) {
          py::array_t<bool> ok(static_cast<py::ssize_t>(converged.size()));
          for (std::size_t i = 0; i < converged.size(); ++i) ok.mutable_at(i) = converged[i] != 0;
          out["compensated_converged"] = ok;
          out["compensated_r_min_m"] = column(comp_r_min);
          out["extra_J1_c2"] = column(extra_j1);
          out["extra_J2_c2"] = column(extra_j2);
        }
        return out;
      },
      py::arg("schedule"), py::arg("pair"), py::arg("r_o_m"), py::arg("rho_m"), py::arg("grid"),
      py::arg("options") = DebyeSweepOptions{},
      "Flies `schedule` at every Debye length of `grid` in one call: a dict of NumPy columns debye_m, r_min_m, "
      "exit_angle_deg, exit_speed_change_mps (and with options.compensate: compensated_converged, "
      "compensated_r_min_m, extra_J1_c2, extra_J2_c2 [C^2]).");
}

void bind_robust(py::module_& m) {
  py::class_<RobustDebyeRequest>(m, "RobustDebyeRequest", "Debye-length range [from_m, to_m] [m] (to_m may be inf).")
      .def(py::init([](double from, double to, int grid_points, double ratio, FlightIntegrator integrator) {
             RobustDebyeRequest r;
             r.from_m = from, r.to_m = to, r.grid_points = grid_points, r.max_design_ratio = ratio;
             r.integrator = integrator;
             r.validate();
             return r;
           }),
           py::arg("from_m") = 30.0, py::arg("to_m") = constants::no_shielding, py::arg("grid_points") = 24,
           py::arg("max_design_ratio") = 100.0, py::arg("integrator") = FlightIntegrator::quadrature)
      .def_readwrite("from_m", &RobustDebyeRequest::from_m)
      .def_readwrite("to_m", &RobustDebyeRequest::to_m)
      .def_readwrite("grid_points", &RobustDebyeRequest::grid_points)
      .def_readwrite("max_design_ratio", &RobustDebyeRequest::max_design_ratio)
      .def_readwrite("integrator", &RobustDebyeRequest::integrator)
      .def("validate", &RobustDebyeRequest::validate);
  py::class_<WorstDebye>(m, "WorstDebye", "The smallest closest approach over a Debye-length range.")
      .def_readonly("debye_m", &WorstDebye::debye_m, "inf when the unshielded case is the worst")
      .def_readonly("r_min_m", &WorstDebye::r_min_m)
      .def_readonly("flights", &WorstDebye::flights)
      .def("__repr__", [](const WorstDebye& w) {
        return ReprBuilder("WorstDebye").field("debye_m", w.debye_m).field("r_min_m", w.r_min_m).str();
      });
  m.def("worst_debye_length", &worst_debye_length, py::arg("schedule"), py::arg("request"));
  py::class_<RobustSchedule>(m, "RobustSchedule", "A schedule keeping r_min >= gamma r_s over a Debye range.")
      .def_readonly("schedule", &RobustSchedule::schedule)
      .def_readonly("design_debye_m", &RobustSchedule::design_debye_m)
      .def_readonly("worst", &RobustSchedule::worst)
      .def_readonly("check_at_worst", &RobustSchedule::check_at_worst)
      .def_readonly("extra_J1_c2", &RobustSchedule::extra_J1_c2)
      .def_readonly("extra_J2_c2", &RobustSchedule::extra_J2_c2)
      .def("__repr__", [](const RobustSchedule& r) {
        return ReprBuilder("RobustSchedule")
            .field("design_debye_m", r.design_debye_m)
            .field("worst_debye_m", r.worst.debye_m)
            .field("worst_r_min_m", r.worst.r_min_m)
            .field("extra_J2_c2", r.extra_J2_c2)
            .str();
      });
  m.def("plan_debye_robust", &plan_debye_robust, py::arg("ideal"), py::arg("pair"), py::arg("r_o_m"), py::arg("rho_m"),
        py::arg("request"),
        "The least-J2 compensated schedule that keeps r_min >= rho over the request's Debye range; NoSolution "
        "when none does.");
}

}  // namespace

void bind_shielded(py::module_& m) {
  bind_quadrature_flight(m);
  bind_debye_sweep(m);
  bind_robust(m);
}

}  // namespace cavoid::python
