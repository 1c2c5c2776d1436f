/// @file bind_nc.cpp
/// The curvilinear collision expectations Nc2D and Nc3D of a conjunction, and a
/// burn sized on the chosen method's Pc.

#include <string>

#include "bindings.hpp"
#include "cavoid/avoidance/pc_method_manoeuvre.hpp"
#include "cavoid/conjunction/nc2d.hpp"
#include "cavoid/conjunction/nc3d.hpp"
#include "cavoid/core/errors.hpp"

namespace cavoid::python {

PcMethod pc_method_from_name(const std::string& name) {
  if (name == "2d") return PcMethod::pc2d;
  if (name == "nc2d") return PcMethod::nc2d;
  if (name == "nc3d") return PcMethod::nc3d;
  throw invalid_argument("method '" + name + "': must be '2d', 'nc2d' or 'nc3d'");
}

void bind_nc(py::module_& m) {
  py::class_<Nc2dResult>(m, "Nc2dResult", "Curvilinear 2-D collision expectation (Hall, Baars & Casali 2023).")
      .def_readonly("nc", &Nc2dResult::nc)
      .def_property_readonly("status", [](const Nc2dResult& r) { return std::string(nc2d_status_name(r.status)); })
      .def_property_readonly("converged", &Nc2dResult::converged)
      .def_readonly("t_min_s", &Nc2dResult::t_min_s, "time of the minimum of Q [s from TCA]")
      .def_readonly("sigma_t_s", &Nc2dResult::sigma_t_s, "sqrt(2 / Q'') [s]")
      .def_readonly("q_min", &Nc2dResult::q_min)
      .def_readonly("sphere_evaluations", &Nc2dResult::sphere_evaluations)
      .def_readonly("linearisations", &Nc2dResult::linearisations)
      .def_readonly("frame_rotated", &Nc2dResult::frame_rotated)
      .def("__repr__", [](const Nc2dResult& r) {
        return ReprBuilder("Nc2dResult")
            .field("nc", r.nc)
            .raw("status", std::string("'") + nc2d_status_name(r.status) + "'")
            .str();
      });
  m.def(
      "nc2d", [](const Conjunction& c, double hbr_m) { return nc2d(c, hbr_m); }, py::arg("conjunction"),
      py::arg("hbr_m"), "Nc2D of a conjunction for a combined HBR [m].");

  py::class_<Nc3dResult>(m, "Nc3dResult", "3-D collision expectation (Hall 2021).")
      .def_readonly("nc", &Nc3dResult::nc)
      .def_property_readonly("status", [](const Nc3dResult& r) { return std::string(nc3d_status_name(r.status)); })
      .def_property_readonly("converged", &Nc3dResult::converged)
      .def_readonly("t_begin_s", &Nc3dResult::t_begin_s, "integration window [s from TCA]")
      .def_readonly("t_end_s", &Nc3dResult::t_end_s)
      .def_readonly("t_peak_s", &Nc3dResult::t_peak_s)
      .def_readonly("rate_evaluations", &Nc3dResult::rate_evaluations)
      .def_readonly("window_limited", &Nc3dResult::window_limited)
      .def("__repr__", [](const Nc3dResult& r) {
        return ReprBuilder("Nc3dResult")
            .field("nc", r.nc)
            .raw("status", std::string("'") + nc3d_status_name(r.status) + "'")
            .str();
      });
  m.def(
      "nc3d", [](const Conjunction& c, double hbr_m) { return nc3d(c, hbr_m); }, py::arg("conjunction"),
      py::arg("hbr_m"), "Nc3D of a conjunction for a combined HBR [m].");

  py::class_<PcMethodBurn>(m, "PcMethodBurn", "A burn sized on the chosen method's Pc, with that Pc before and after.")
      .def_readonly("burn", &PcMethodBurn::burn)
      .def_property_readonly("method", [](const PcMethodBurn& b) { return std::string(pc_method_name(b.method)); })
      .def_readonly("pc_before", &PcMethodBurn::pc_before)
      .def_readonly("pc_after", &PcMethodBurn::pc_after)
      .def_readonly("evaluations", &PcMethodBurn::evaluations)
      .def_readonly("pc_after_without_error", &PcMethodBurn::pc_after_without_error,
                    "with an execution error (plan_pc_method_constrained_burn): the method's Pc of the same burn "
                    "without it; NaN otherwise")
      .def("__repr__", [](const PcMethodBurn& b) {
        return ReprBuilder("PcMethodBurn")
            .raw("method", std::string("'") + pc_method_name(b.method) + "'")
            .field("pc_before", b.pc_before)
            .field("pc_after", b.pc_after)
            .str();
      });
  m.def(
      "plan_pc_method_burn",
      [](const AvoidanceProblem& problem, const Conjunction& c, const std::string& method, double t_before_tca_s) {
        return plan_pc_method_burn(problem, c, pc_method_from_name(method), t_before_tca_s);
      },
      py::arg("problem"), py::arg("conjunction"), py::arg("method"), py::arg("t_before_tca_s"),
      "The burn t_before_tca_s [s] before TCA bringing the method's ('2d', 'nc2d', 'nc3d') Pc to the problem's "
      "max_pc; uncertified for nc2d/nc3d (a 1-D search, not a proven minimum).");
}

}  // namespace cavoid::python
