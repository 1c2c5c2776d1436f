/// @file bind_pc_methods.cpp
/// Where the 2-D Pc is wrong. Usage checks of the 2-D method, covariance dilution,
/// the CARA-style method selection, and the two-body Monte Carlo Pc from TCA.

#include <pybind11/stl.h>

#include <optional>
#include <string>

#include "bindings.hpp"
#include "cavoid/conjunction/pc_dilution.hpp"
#include "cavoid/conjunction/pc_method.hpp"
#include "cavoid/conjunction/pc_monte_carlo.hpp"
#include "cavoid/conjunction/pc_usage.hpp"

namespace cavoid::python {

void bind_pc_methods(py::module_& m) {
  py::class_<Pc2dUsage>(m, "Pc2dUsage",
                        "Usage checks of the 2-D Pc: indicators, flags (see docs/conjunction.md) and the "
                        "curvilinear peak of the collision rate.")
      .def_readonly("npd_object1", &Pc2dUsage::npd_object1)
      .def_readonly("npd_object2", &Pc2dUsage::npd_object2)
      .def_readonly("npd_relative", &Pc2dUsage::npd_relative)
      .def_readonly("extended", &Pc2dUsage::extended, "duration / shorter period")
      .def_readonly("offset", &Pc2dUsage::offset, "max |encounter bound| / shorter period")
      .def_readonly("inaccurate", &Pc2dUsage::inaccurate, "1 - exp(-|ln(Nc2D / Pc2D)|), small-HBR estimate")
      .def_readonly("log_correction", &Pc2dUsage::log_correction, "ln(Nc2D / Pc2D) estimate")
      .def_readonly("curvilinear_converged", &Pc2dUsage::curvilinear_converged)
      .def_readonly("t_curvilinear_s", &Pc2dUsage::t_curvilinear_s)
      .def_readonly("sigma_curvilinear_s", &Pc2dUsage::sigma_curvilinear_s)
      .def_readonly("t_start_s", &Pc2dUsage::t_start_s)
      .def_readonly("t_end_s", &Pc2dUsage::t_end_s)
      .def_readonly("period_min_s", &Pc2dUsage::period_min_s)
      .def_property_readonly("flags", &Pc2dUsage::flags, "names of the violated checks")
      .def_property_readonly("flag_list", &Pc2dUsage::flag_list, "flags joined by ';' ('' when none)")
      .def("__repr__", [](const Pc2dUsage& u) {
        return ReprBuilder("Pc2dUsage").field("flags", u.flag_list()).field("inaccurate", u.inaccurate).str();
      });
  m.def(
      "pc_2d_usage", [](const Conjunction& c, double hbr_m) { return pc_2d_usage(c, hbr_m); }, py::arg("conjunction"),
      py::arg("hbr_m"), "Usage checks of the 2-D Pc for a conjunction and combined HBR [m].");

  py::class_<PcDilution>(m, "PcDilution", "2-D Pc over a covariance scale factor: its maximum and the dilution region.")
      .def_readonly("pc_at_one", &PcDilution::pc_at_one)
      .def_readonly("pc_max", &PcDilution::pc_max)
      .def_readonly("scale_at_max", &PcDilution::scale_at_max, "factor on the covariance")
      .def_readonly("diluted", &PcDilution::diluted, "scale_at_max < 1")
      .def_readonly("at_range_end", &PcDilution::at_range_end)
      .def("__repr__", [](const PcDilution& d) {
        return ReprBuilder("PcDilution").field("pc_max", d.pc_max).field("scale_at_max", d.scale_at_max).str();
      });
  m.def(
      "pc_dilution", [](const Conjunction& c, double hbr_m) { return pc_dilution(c, hbr_m); }, py::arg("conjunction"),
      py::arg("hbr_m"), "Dilution analysis of the conjunction's 2-D Pc (scales 1e-6 to 1e6).");

  py::class_<PcRecommendation>(m, "PcRecommendation", "The recommended Pc, its method and why 2-D was not used.")
      .def_property_readonly(
          "method", [](const PcRecommendation& r) { return std::string(pc_method_name(r.method)); },
          "'2d', 'nc2d' or 'nc3d'")
      .def_readonly("pc", &PcRecommendation::pc)
      .def_readonly("reason", &PcRecommendation::reason)
      .def("__repr__", [](const PcRecommendation& r) {
        return ReprBuilder("PcRecommendation")
            .field("method", std::string(pc_method_name(r.method)))
            .field("pc", r.pc)
            .str();
      });
  m.def(
      "recommend_pc",
      [](double pc_2d, const Pc2dUsage& usage, std::optional<double> nc2d, std::optional<double> nc3d) {
        return recommend_pc(pc_2d, usage, nc2d, nc3d);
      },
      py::arg("pc_2d"), py::arg("usage"), py::arg("nc2d") = std::optional<double>{},
      py::arg("nc3d") = std::optional<double>{}, "CARA's multi-step choice among 2-D Pc, Nc2D and Nc3D.");

  py::class_<PcMonteCarloResult>(m, "PcMonteCarloResult", "Monte Carlo Pc with its Clopper-Pearson 95 % interval.")
      .def_readonly("pc", &PcMonteCarloResult::pc)
      .def_readonly("lower95", &PcMonteCarloResult::lower95)
      .def_readonly("upper95", &PcMonteCarloResult::upper95)
      .def_readonly("hits", &PcMonteCarloResult::hits)
      .def_readonly("trials", &PcMonteCarloResult::trials)
      .def_readonly("accuracy_reached", &PcMonteCarloResult::accuracy_reached)
      .def_readonly("window_start_s", &PcMonteCarloResult::window_start_s)
      .def_readonly("window_end_s", &PcMonteCarloResult::window_end_s)
      .def_readonly("exact_trials", &PcMonteCarloResult::exact_trials)
      .def_readonly("unconverged_trials", &PcMonteCarloResult::unconverged_trials)
      .def("__repr__", [](const PcMonteCarloResult& r) {
        return ReprBuilder("PcMonteCarloResult")
            .field("pc", r.pc)
            .field("lower95", r.lower95)
            .field("upper95", r.upper95)
            .field("trials", static_cast<double>(r.trials))
            .str();
      });
  m.def(
      "pc_monte_carlo",
      [](const Conjunction& c, double hbr_m, double relative_accuracy, std::uint64_t max_trials, std::uint64_t seed,
         unsigned threads) {
        PcMonteCarloOptions o;
        o.relative_accuracy = relative_accuracy;
        o.max_trials = max_trials;
        o.seed = seed;
        o.threads = threads;
        py::gil_scoped_release release;
        return pc_monte_carlo(c, hbr_m, o);
      },
      py::arg("conjunction"), py::arg("hbr_m"), py::arg("relative_accuracy") = 0.1,
      py::arg("max_trials") = 10'000'000'000ULL, py::arg("seed") = 1, py::arg("threads") = 0,
      "Two-body Monte Carlo Pc from TCA; the same result for any number of threads.");
}

}  // namespace cavoid::python
