/// @file bind_pc.cpp
/// Encounter geometry, hard-body radius, 2-D Pc (scalar and vectorised), and the Pc-sized
/// manoeuvre: the avoidance problem, the exact planner, NLopt on the PcCriterion, sweeps.

#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "cavoid/avoidance/avoidance_problem.hpp"
#include "cavoid/avoidance/exact_avoidance.hpp"
#include "cavoid/avoidance/pc_criterion.hpp"
#include "cavoid/avoidance/pc_manoeuvre.hpp"
#include "cavoid/conjunction/collision_probability.hpp"
#include "cavoid/conjunction/encounter_geometry.hpp"
#include "cavoid/conjunction/hard_body_radius.hpp"
#include "cavoid/conjunction/pc_2d.hpp"

namespace cavoid::python {

namespace {

void bind_pc_types(py::module_& m) {
  m.def("rtn_to_inertial", &rtn_to_inertial, py::arg("r_m"), py::arg("v_mps"),
        "(3, 3): columns R, T, N of the RTN frame of (r [m], v [m/s]) in the inertial frame.");
  py::class_<EncounterGeometry>(m, "EncounterGeometry",
                                "Short-term encounter frame at TCA: relative state (object 1 - object 2), "
                                "combined covariance, encounter plane, miss vector and its 2x2 covariance.")
      .def_readonly("relative_position_m", &EncounterGeometry::relative_position_m)
      .def_readonly("relative_velocity_mps", &EncounterGeometry::relative_velocity_mps)
      .def_readonly("combined_covariance_m2", &EncounterGeometry::combined_covariance_m2)
      .def_readonly("plane_axes", &EncounterGeometry::plane_axes, "(3, 2) inertial unit vectors of the plane")
      .def_readonly("miss_m", &EncounterGeometry::miss_m, "(2,) [m]")
      .def_readonly("covariance_m2", &EncounterGeometry::covariance_m2, "(2, 2) [m^2]")
      .def_readonly("miss_distance_m", &EncounterGeometry::miss_distance_m)
      .def_readonly("relative_speed_mps", &EncounterGeometry::relative_speed_mps)
      .def("__repr__", [](const EncounterGeometry& g) {
        return ReprBuilder("EncounterGeometry")
            .field("miss_distance_m", g.miss_distance_m)
            .field("relative_speed_mps", g.relative_speed_mps)
            .raw("miss_m", repr_vector(g.miss_m))
            .str();
      });
  m.def("encounter_geometry", &encounter_geometry, py::arg("conjunction"));

  py::class_<HardBodyRadius>(m, "HardBodyRadius", "The combined HBR [m] a Pc uses and where it came from.")
      .def_readonly("hbr_m", &HardBodyRadius::hbr_m)
      .def_readonly("source", &HardBodyRadius::source, "'user', 'cdm' or 'comment'")
      .def_readonly("warnings", &HardBodyRadius::warnings)
      .def("__repr__", [](const HardBodyRadius& h) {
        return ReprBuilder("HardBodyRadius").field("hbr_m", h.hbr_m).field("source", h.source).str();
      });
  m.def("resolve_hard_body_radius", &resolve_hard_body_radius, py::arg("conjunction"),
        py::arg("user_hbr_m") = std::optional<double>{},
        "The user's HBR [m] if given, else the CDM 2.0 HBRs summed, else COMMENT HBR; InvalidArgument if none.");

  py::class_<Pc2dOptions>(m, "Pc2dOptions", "Accuracy of pc_2d.")
      .def(py::init<>())
      .def_readwrite("relative_tolerance", &Pc2dOptions::relative_tolerance)
      .def_readwrite("max_intervals", &Pc2dOptions::max_intervals)
      .def_readwrite("clip_factor", &Pc2dOptions::clip_factor, "CARA's eigenvalue clipping factor")
      .def_readwrite("max_trapezoid_nodes", &Pc2dOptions::max_trapezoid_nodes,
                     "nodes before Gauss-Kronrod takes over from the periodic trapezoid rule (0: Gauss-Kronrod only)");
  py::class_<Pc2dResult>(m, "Pc2dResult", "2-D probability of collision.")
      .def_readonly("pc", &Pc2dResult::pc)
      .def_readonly("log_pc", &Pc2dResult::log_pc, "ln Pc, accurate where pc underflows")
      .def_readonly("grad_log_pc", &Pc2dResult::grad_log_pc, "(2,) d ln Pc / d miss [1/m]")
      .def_readonly("covariance_remediated", &Pc2dResult::covariance_remediated)
      .def_readonly("relative_error_estimate", &Pc2dResult::relative_error_estimate)
      .def_readonly("converged", &Pc2dResult::converged)
      .def_readonly("evaluations", &Pc2dResult::evaluations)
      .def_readonly("periodic_trapezoid", &Pc2dResult::periodic_trapezoid,
                    "True when the periodic trapezoid rule settled; False when Gauss-Kronrod was used")
      .def("__repr__", [](const Pc2dResult& r) {
        return ReprBuilder("Pc2dResult")
            .field("pc", r.pc)
            .field("log_pc", r.log_pc)
            .raw("converged", r.converged ? "True" : "False")
            .str();
      });
  m.def("pc_2d", &pc_2d, py::arg("miss_m"), py::arg("covariance_m2"), py::arg("hbr_m"),
        py::arg("options") = Pc2dOptions{},
        "2-D Pc of a hard-body disk of radius hbr_m [m] for a relative position ~ N(miss_m (2,) [m], "
        "covariance_m2 (2, 2) [m^2]). InvalidArgument for bad input.");
  py::class_<Pc2dKernel>(m, "Pc2dKernel", "pc_2d precomputed for one covariance and HBR, many miss vectors.")
      .def(py::init<const Matrix2d&, double, const Pc2dOptions&>(), py::arg("covariance_m2"), py::arg("hbr_m"),
           py::arg("options") = Pc2dOptions{})
      .def(
          "__call__", [](const Pc2dKernel& k, const Vector2d& miss) { return k(miss); }, py::arg("miss_m"))
      .def(
          "pc",
          [](const Pc2dKernel& k, const DoubleArray& miss) {
            if (miss.ndim() < 1 || miss.shape(miss.ndim() - 1) != 2)
              throw invalid_argument("miss_m must have shape (..., 2), got " + std::to_string(miss.ndim()) +
                                     " dimensions with last " +
                                     std::to_string(miss.ndim() ? miss.shape(miss.ndim() - 1) : 0));
            std::vector<py::ssize_t> shape(miss.shape(), miss.shape() + miss.ndim() - 1);
            py::array_t<double> pc(shape), log_pc(shape);
            const double* in = miss.data();
            double* p = pc.mutable_data();
            double* lp = log_pc.mutable_data();
            const py::ssize_t n = pc.size();
            {
              py::gil_scoped_release release;
              SignalCheck check_signals(256);  // a Pc: ~10 us
              for (py::ssize_t i = 0; i < n; ++i) {
                check_signals();
                const Pc2dResult r = k(Vector2d(in[2 * i], in[2 * i + 1]));
                if (!r.converged)
                  throw convergence_error("Pc2dKernel.pc: the integral did not reach its tolerance at miss_m[" +
                                          std::to_string(i) + "]");
                p[i] = r.pc;
                lp[i] = r.log_pc;
              }
            }
            return py::make_tuple(pc, log_pc);
          },
          py::arg("miss_m"), "(pc, log_pc) arrays for miss vectors of shape (..., 2) [m], in one call.")
      .def("hbr_m", &Pc2dKernel::hbr_m)
      .def("covariance_m2", &Pc2dKernel::covariance_m2)
      .def("covariance_remediated", &Pc2dKernel::covariance_remediated)
      .def("axes", &Pc2dKernel::axes)
      .def("sigma_m", &Pc2dKernel::sigma_m);

  py::enum_<MissConvention>(m, "MissConvention",
                            "projected: the relative position projected on the encounter plane (reproduces "
                            "CARA's Pc2D); cara_pc_circle: |r| along its in-plane direction (CARA's Pc2D_NoAdj).")
      .value("projected", MissConvention::projected)
      .value("cara_pc_circle", MissConvention::cara_pc_circle)
      .def(
          "__str__", [](const py::object& v) { return py::str(v.attr("name")); }, py::prepend());
  py::class_<ConjunctionPc>(m, "ConjunctionPc", "A conjunction's 2-D Pc with its geometry.")
      .def_readonly("geometry", &ConjunctionPc::geometry)
      .def_readonly("hbr_m", &ConjunctionPc::hbr_m)
      .def_readonly("miss_used_m", &ConjunctionPc::miss_used_m, "(2,) miss vector integrated over [m]")
      .def_readonly("pc", &ConjunctionPc::pc)
      .def("__repr__", [](const ConjunctionPc& c) {
        return ReprBuilder("ConjunctionPc")
            .field("pc", c.pc.pc)
            .field("hbr_m", c.hbr_m)
            .field("miss_distance_m", c.geometry.miss_distance_m)
            .str();
      });
  m.def("conjunction_pc", &conjunction_pc, py::arg("conjunction"), py::arg("hbr_m"),
        py::arg("convention") = MissConvention::projected, py::arg("options") = Pc2dOptions{},
        "2-D Pc of a conjunction at the message's TCA with hard-body radius hbr_m [m]; ConvergenceError if the "
        "integral does not reach its tolerance (never converged=False).");
}

void bind_avoidance(py::module_& m) {
  py::class_<AvoidanceRequirement> req(m, "AvoidanceRequirement",
                                       "When a conjunction counts as avoided: Pc <= max_pc, or miss >= min_miss_m.");
  py::enum_<AvoidanceRequirement::Kind>(req, "Kind")
      .value("max_pc", AvoidanceRequirement::Kind::max_pc)
      .value("min_miss", AvoidanceRequirement::Kind::min_miss)
      .def(
          "__str__", [](const py::object& v) { return py::str(v.attr("name")); }, py::prepend());
  req.def_readwrite("kind", &AvoidanceRequirement::kind)
      .def_readwrite("max_pc", &AvoidanceRequirement::max_pc)
      .def_readwrite("min_miss_m", &AvoidanceRequirement::min_miss_m)
      .def_static("pc_at_most", &AvoidanceRequirement::pc_at_most, py::arg("max_pc"))
      .def_static("miss_at_least", &AvoidanceRequirement::miss_at_least, py::arg("min_miss_m"))
      .def("validate", &AvoidanceRequirement::validate)
      .def("__repr__", [](const AvoidanceRequirement& r) {
        return r.kind == AvoidanceRequirement::Kind::max_pc
                   ? "AvoidanceRequirement.pc_at_most(" + repr_number(r.max_pc) + ")"
                   : "AvoidanceRequirement.miss_at_least(" + repr_number(r.min_miss_m) + ")";
      });

  py::class_<AvoidanceProblem>(m, "AvoidanceProblem",
                               "One conjunction's linearised avoidance problem for a burn of object 1 or 2.")
      .def(py::init<const Conjunction&, double, const AvoidanceRequirement&, int, const Pc2dOptions&>(),
           py::arg("conjunction"), py::arg("hbr_m"), py::arg("requirement"), py::arg("manoeuvring_object"),
           py::arg("pc_options") = Pc2dOptions{})
      .def(py::init([](const Conjunction& c, double hbr_m, const AvoidanceRequirement& r, int object,
                       std::shared_ptr<LinearTransitionModel> model, const Pc2dOptions& pc_options) {
             return AvoidanceProblem(c, hbr_m, r, object, std::move(model), pc_options);
           }),
           py::arg("conjunction"), py::arg("hbr_m"), py::arg("requirement"), py::arg("manoeuvring_object"),
           py::arg("model"), py::arg("pc_options") = Pc2dOptions{}, py::keep_alive<1, 6>(),
           "The same with your own LinearTransitionModel (e.g. a Python subclass) of the manoeuvring object.")
      .def("geometry", &AvoidanceProblem::geometry)
      .def("requirement", &AvoidanceProblem::requirement)
      .def("manoeuvring_object", &AvoidanceProblem::manoeuvring_object)
      .def("model",
           [](const AvoidanceProblem& p) { return std::const_pointer_cast<LinearTransitionModel>(p.shared_model()); })
      .def("miss_before_m", &AvoidanceProblem::miss_before_m)
      .def("plane_from_tca_rtn", &AvoidanceProblem::plane_from_tca_rtn,
           "(2, 3) P: miss change [m] per displacement [m] at TCA on the RTN axes at TCA")
      .def("relative_velocity_from_impulse", &AvoidanceProblem::relative_velocity_from_impulse,
           py::arg("t_before_tca_s"),
           "(3, 3) relative velocity change at TCA (object 1 - object 2, inertial) [m/s] per burn [m/s]")
      .def("reference_orbit", &AvoidanceProblem::reference_orbit)
      .def("miss_from_impulse", &AvoidanceProblem::miss_from_impulse, py::arg("t_before_tca_s"),
           "(2, 3) A(t) = P Phi_rv(t): miss change [m] per burn [m/s]")
      .def(
          "violation",
          [](const AvoidanceProblem& p, const Vector2d& miss) {
            Vector2d grad;
            const double v = p.violation(miss, &grad);
            return py::make_tuple(v, grad);
          },
          py::arg("miss_m"), "(v, dv/dm): ln(Pc/max_pc) or ln(min_miss/|m|); avoided when v <= 0.")
      .def("pc", &AvoidanceProblem::pc, py::arg("miss_m"))
      .def("burn_needed", &AvoidanceProblem::burn_needed);

  py::class_<AvoidanceBurn, Burn>(m, "AvoidanceBurn", "A burn for one conjunction (Burn's fields, and what it does).")
      .def_readonly("miss_after_m", &AvoidanceBurn::miss_after_m, "(2,) [m]")
      .def_readonly("pc_after", &AvoidanceBurn::pc_after)
      .def_readonly("log_pc_after", &AvoidanceBurn::log_pc_after)
      .def_readonly("violation_after", &AvoidanceBurn::violation_after)
      .def("__repr__", [](const AvoidanceBurn& b) {
        return ReprBuilder("AvoidanceBurn")
            .raw("status", std::string("AvoidanceStatus.") + avoidance_status_name(b.status))
            .field("t_before_tca_s", b.t_before_tca_s)
            .field("dv_norm_mps", b.dv_norm_mps)
            .raw("dv_rtn_mps", repr_vector(b.dv_rtn_mps))
            .field("pc_after", b.pc_after)
            .str();
      });

  py::class_<ExactAvoidanceOptions>(m, "ExactAvoidanceOptions")
      .def(py::init<>())
      .def_readwrite("certificate_gap", &ExactAvoidanceOptions::certificate_gap)
      .def_readwrite("max_splits", &ExactAvoidanceOptions::max_splits)
      .def_readwrite("kkt_tolerance", &ExactAvoidanceOptions::kkt_tolerance);

  py::class_<ExactAvoidancePlanner>(m, "ExactAvoidancePlanner",
                                    "Exact, certified minimum-|dv| avoidance burn (keeps `problem` alive).")
      .def(py::init<const AvoidanceProblem&, const ExactAvoidanceOptions&>(), py::arg("problem"),
           py::arg("options") = ExactAvoidanceOptions{}, py::keep_alive<1, 2>())
      .def("problem", &ExactAvoidancePlanner::problem, py::return_value_policy::reference_internal)
      .def("plan_at", &ExactAvoidancePlanner::plan_at, py::arg("t_before_tca_s"),
           "Minimum-|dv| burn t [s] before TCA; never raises for a numerical failure (see status).")
      .def(
          "plan_at_many",
          [](const ExactAvoidancePlanner& p, const DoubleArray& t) {
            std::vector<double> dv(static_cast<std::size_t>(t.size()) * 3), norm(t.size()), pc(t.size());
            std::vector<int> status(t.size());
            const double* in = t.data();
            {
              py::gil_scoped_release release;
              SignalCheck check_signals;
              for (py::ssize_t i = 0; i < t.size(); ++i) {
                check_signals();
                const AvoidanceBurn b = p.plan_at(in[i]);
                for (int k = 0; k < 3; ++k) dv[3 * i + k] = b.dv_rtn_mps(k);
                norm[i] = b.dv_norm_mps, pc[i] = b.pc_after, status[i] = static_cast<int>(b.status);
              }
            }
            py::dict out;
            out["t_before_tca_s"] = py::array_t<double>(mapped_shape(t, {}), in);
            out["dv_rtn_mps"] = py::array_t<double>(mapped_shape(t, {3}), dv.data());
            out["dv_norm_mps"] = py::array_t<double>(mapped_shape(t, {}), norm.data());
            out["pc_after"] = py::array_t<double>(mapped_shape(t, {}), pc.data());
            out["status"] = py::array_t<int>(mapped_shape(t, {}), status.data());
            return out;
          },
          py::arg("t_before_tca_s"),
          "plan_at over an array of burn times in one call: dict of arrays (status as int AvoidanceStatus).")
      .def("best_in", &ExactAvoidancePlanner::best_in, py::arg("window"), py::arg("step_s"))
      .def("boundary_m", [](const ExactAvoidancePlanner& p) {
        const std::vector<Vector2d> b = p.boundary_m();
        py::array_t<double> out({static_cast<py::ssize_t>(b.size()), py::ssize_t(2)});
        auto w = out.mutable_unchecked<2>();
        for (std::size_t i = 0; i < b.size(); ++i) w(i, 0) = b[i](0), w(i, 1) = b[i](1);
        return out;
      });

  py::class_<PcCriterion, TcaCriterion>(m, "PcCriterion",
                                        "The avoidance requirement as a TcaCriterion (keeps `problem` alive).")
      .def(py::init<const AvoidanceProblem&>(), py::arg("problem"), py::keep_alive<1, 2>());

  m.def("solve_avoidance_nlopt", &solve_avoidance_nlopt, py::arg("problem"), py::arg("window"),
        py::arg("dv_max_mps") = 100.0, py::arg("options") = NloptOptions{},
        "NLopt multistart on the PcCriterion over `window`; never raises for a numerical failure.",
        py::call_guard<py::gil_scoped_release>());

  py::class_<PropellantModel>(m, "PropellantModel", "Thruster (maximum I_sp) and pre-burn mass [kg].")
      .def(py::init([](const Thruster& t, double mass) {
             return PropellantModel{t, mass};
           }),
           py::arg("thruster"), py::arg("mass_kg") = 1.0)
      .def_readwrite("thruster", &PropellantModel::thruster)
      .def_readwrite("mass_kg", &PropellantModel::mass_kg)
      .def("propellant_kg", &PropellantModel::propellant_kg, py::arg("dv_mps"));

  m.def(
      "sweep_avoidance",
      [](const ExactAvoidancePlanner& planner, const BurnWindow& window, double step_s,
         const std::optional<PropellantModel>& propellant) {
        std::vector<double> t, dv, norm, pc, prop;
        std::vector<std::string> status;
        {
          py::gil_scoped_release release;
          SignalCheck check_signals;
          sweep_avoidance(planner, window, step_s, propellant, [&](const AvoidanceSweepRow& row) {
            check_signals();
            t.push_back(row.burn.t_before_tca_s);
            dv.insert(dv.end(), row.burn.dv_rtn_mps.data(), row.burn.dv_rtn_mps.data() + 3);
            norm.push_back(row.burn.dv_norm_mps);
            pc.push_back(row.burn.pc_after);
            status.emplace_back(avoidance_status_name(row.burn.status));
            if (propellant) prop.push_back(row.propellant_kg ? *row.propellant_kg : std::nan(""));
          });
        }
        const auto n = static_cast<py::ssize_t>(t.size());
        py::dict out;
        out["t_before_tca_s"] = py::array_t<double>(n, t.data());
        out["dv_rtn_mps"] = py::array_t<double>({n, py::ssize_t(3)}, dv.data());
        out["dv_norm_mps"] = py::array_t<double>(n, norm.data());
        out["pc_after"] = py::array_t<double>(n, pc.data());
        out["status"] = status;
        if (propellant) out["propellant_kg"] = py::array_t<double>(n, prop.data());
        return out;
      },
      py::arg("planner"), py::arg("window"), py::arg("step_s"), py::arg("propellant") = std::nullopt,
      "Exact burns from window.t_max down to t_min in steps of step_s [s]: dict of NumPy columns.");
}

}  // namespace

void bind_pc(py::module_& m) {
  bind_pc_types(m);
  bind_avoidance(m);
}

}  // namespace cavoid::python
