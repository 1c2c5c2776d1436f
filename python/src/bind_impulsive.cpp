/// @file bind_impulsive.cpp
/// Box exit (closed form, scalar and vectorised), window optimum, NLopt planner, thrusters
/// and propellant, the memo's regimes and the burn-time sweep.

#include <pybind11/stl.h>

#include <chrono>
#include <limits>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "cavoid/avoidance/burn.hpp"
#include "cavoid/avoidance/nlopt_cross_check.hpp"
#include "cavoid/avoidance/nlopt_planner.hpp"
#include "cavoid/avoidance/sweep.hpp"
#include "cavoid/impulsive/box_exit.hpp"
#include "cavoid/impulsive/gavigan_cases.hpp"
#include "cavoid/impulsive/propellant.hpp"
#include "cavoid/impulsive/thrusters.hpp"
#include "cavoid/relative/cw_transition_model.hpp"
#include "trampolines.hpp"

namespace cavoid::python {

namespace {

using Manoeuvre = BoxExitManoeuvre<double>;

/// The closed-form box exit at every burn time of an array, as NumPy columns.
struct BoxExitArrays {
  py::array_t<double> t_before_tca_s;
  py::array_t<double> dv_mps;
  py::array_t<double> dv_norm_mps;
  py::array_t<int> exit_axis;
  py::array_t<double> ddv_dt_mps_per_s;
};

/// box_exit_min_dv at each t: the inputs that do not depend on t are checked once, then
/// every point gets the same checks and kernel as the scalar call, without the GIL.
BoxExitArrays box_exit_arrays(const CircularOrbit& orbit, const DoubleArray& t, const ProximityBox& box) {
  orbit.validate();
  box.validate();
  detail::check_box_within_orbit(orbit, box);
  const double n = orbit.mean_motion_radps();
  BoxExitArrays out;
  out.t_before_tca_s = py::array_t<double>(mapped_shape(t, {}));
  out.dv_mps = py::array_t<double>(mapped_shape(t, {3}));
  out.dv_norm_mps = py::array_t<double>(mapped_shape(t, {}));
  out.exit_axis = py::array_t<int>(mapped_shape(t, {}));
  out.ddv_dt_mps_per_s = py::array_t<double>(mapped_shape(t, {}));
  const double* in = t.data();
  double* tt = out.t_before_tca_s.mutable_data();
  double* dv = out.dv_mps.mutable_data();
  double* norm = out.dv_norm_mps.mutable_data();
  int* axis = out.exit_axis.mutable_data();
  double* rate = out.ddv_dt_mps_per_s.mutable_data();
  const py::ssize_t count = t.size();
  {
    py::gil_scoped_release release;
    SignalCheck check_signals(4096);
    for (py::ssize_t i = 0; i < count; ++i) {
      check_signals();
      detail::check_box_exit_inputs(n, in[i], box);
      const Manoeuvre m = box_exit_min_dv_unchecked(n, in[i], box);
      detail::check_box_exit_result(m, in[i]);
      tt[i] = in[i];
      dv[3 * i] = m.dv_mps(0), dv[3 * i + 1] = m.dv_mps(1), dv[3 * i + 2] = m.dv_mps(2);
      norm[i] = m.dv_norm_mps;
      axis[i] = static_cast<int>(m.exit_axis);
      rate[i] = m.ddv_dt_mps_per_s;
    }
  }
  return out;
}

std::string repr(const Manoeuvre& m) {
  return ReprBuilder("BoxExitManoeuvre")
      .raw("dv_mps", repr_vector(m.dv_mps))
      .field("dv_norm_mps", m.dv_norm_mps)
      .raw("exit_axis", std::string("Axis.") + axis_name(m.exit_axis))
      .field("ddv_dt_mps_per_s", m.ddv_dt_mps_per_s)
      .str();
}

void bind_box_exit(py::module_& m) {
  py::class_<Manoeuvre>(m, "BoxExitManoeuvre", "Closed-form minimum box-exit impulse at one burn time.")
      .def_readonly("dv_mps", &Manoeuvre::dv_mps,
                    "(3,) optimal impulse [m/s], CW frame at the burn; -dv_mps (the - face) costs the same.")
      .def_readonly("dv_norm_mps", &Manoeuvre::dv_norm_mps, "|dv| [m/s] = min_i p_i / |a_i|.")
      .def_readonly("exit_axis", &Manoeuvre::exit_axis, "Face reached: the axis with the smallest p_i / |a_i|.")
      .def_readonly("ddv_dt_mps_per_s", &Manoeuvre::ddv_dt_mps_per_s,
                    "d|dv| / d(t_before_tca) [m/s per s]: negative where waiting costs delta-v.")
      .def("__repr__", [](const Manoeuvre& x) { return repr(x); });

  py::class_<BoxExitArrays>(m, "BoxExitArrays",
                            "box_exit_min_dv over an array of burn times, as arrays of the burn-time array's shape.")
      .def_readonly("t_before_tca_s", &BoxExitArrays::t_before_tca_s, "burn times [s before TCA]")
      .def_readonly("dv_mps", &BoxExitArrays::dv_mps, "shape + (3,): optimal impulses [m/s], CW frame")
      .def_readonly("dv_norm_mps", &BoxExitArrays::dv_norm_mps, "|dv| [m/s]")
      .def_readonly("exit_axis", &BoxExitArrays::exit_axis, "face reached: 0 radial, 1 intrack, 2 crosstrack")
      .def_readonly("ddv_dt_mps_per_s", &BoxExitArrays::ddv_dt_mps_per_s, "d|dv|/dt [m/s per s]")
      .def("__len__", [](const BoxExitArrays& a) { return a.dv_norm_mps.size(); })
      .def("__repr__",
           [](const BoxExitArrays& a) { return "BoxExitArrays(points=" + std::to_string(a.dv_norm_mps.size()) + ")"; });

  m.def(
      "box_exit_min_dv",
      [](const CircularOrbit& orbit, double t, const ProximityBox& box) { return box_exit_min_dv(orbit, t, box); },
      py::arg("orbit"), py::arg("t_before_tca_s").noconvert(), py::arg("box"),
      "Exact minimum-delta-v impulse that leaves `box` at TCA for a burn t_before_tca_s [s] (> 0) before TCA. "
      "A float gives a BoxExitManoeuvre; an array gives BoxExitArrays (one call, no Python loop). Raises "
      "InvalidArgument for a bad orbit, box or burn time (phase n t beyond constants.max_burn_phase_rad, a box "
      "not smaller than the orbit, dv at or above the speed of light).");
  m.def("box_exit_min_dv", &box_exit_arrays, py::arg("orbit"), py::arg("t_before_tca_s"), py::arg("box"));

  py::class_<BoxExitWindowOptimum>(m, "BoxExitWindowOptimum", "Best burn time in a window and its manoeuvre.")
      .def_readonly("t_before_tca_s", &BoxExitWindowOptimum::t_before_tca_s, "[s before TCA]")
      .def_readonly("manoeuvre", &BoxExitWindowOptimum::manoeuvre)
      .def("__repr__", [](const BoxExitWindowOptimum& w) {
        return ReprBuilder("BoxExitWindowOptimum")
            .field("t_before_tca_s", w.t_before_tca_s)
            .raw("manoeuvre", repr(w.manoeuvre))
            .str();
      });
  m.def("box_exit_window_optimum", &box_exit_window_optimum, py::arg("orbit"), py::arg("window"), py::arg("box"),
        py::arg("grid_points_per_period") = 64,
        "Exact box-exit optimum over the burn times of `window` [s before TCA]: critical points bracketed on a "
        "grid of grid_points_per_period (>= 16) per orbit and refined by bisection. Raises InvalidArgument, or "
        "ConvergenceError if a bracketed critical point cannot be refined.");
  m.def("intrack_theory_dv_mps", py::vectorize(&intrack_theory_dv_mps<double>), py::arg("n_radps"),
        py::arg("t_before_tca_s"), py::arg("intrack_half_m"),
        "Memo Eq. (6) magnitude: in-track-only impulse [m/s] reaching the in-track face, "
        "y_p / |4 sin(nt)/n - 3t|; inf where in-track thrust cannot move y at TCA. Vectorised.");
}

std::string repr(const NloptResult& r) {
  return ReprBuilder("NloptResult")
      .raw("status", std::string("SolveStatus.") + status_name(r.status))
      .field("dv_norm_mps", r.dv_norm_mps)
      .raw("dv_mps", repr_vector(r.dv_mps))
      .field("t_before_tca_s", r.t_before_tca_s)
      .raw("branch", std::to_string(r.branch))
      .raw("starts", std::to_string(r.starts))
      .str();
}

/// Runs `solve` (a call of the NLopt planner on model and criterion); re-raises what a Python
/// override raised during it. The GIL is released only when neither the model nor the
/// criterion is written in Python.
template <class Solve>
auto call_checked(const LinearTransitionModel& model, const TcaCriterion& criterion, const Solve& solve) {
  const auto* py_model = dynamic_cast<const PendingError*>(&model);
  const auto* py_criterion = dynamic_cast<const PendingError*>(&criterion);
  if (!py_model && !py_criterion) {
    py::gil_scoped_release release;
    return solve();
  }
  for (const PendingError* p : {py_model, py_criterion})
    if (p) p->clear();
  auto rethrow = [&] {
    for (const PendingError* p : {py_model, py_criterion})
      if (p) p->rethrow_if_pending();
  };
  decltype(solve()) result;
  try {
    result = solve();
  } catch (...) {
    rethrow();
    throw;
  }
  rethrow();
  return result;
}

NloptResult solve_checked(const LinearTransitionModel& model, const TcaCriterion& criterion,
                          const ImpulsiveProblem& problem, const NloptOptions& options) {
  return call_checked(model, criterion, [&] { return solve_nlopt(model, criterion, problem, options); });
}

NloptCrossCheck cross_check_checked(const Burn& burn, const LinearTransitionModel& model, const TcaCriterion& criterion,
                                    double dv_max_mps, const NloptOptions& options) {
  return call_checked(model, criterion, [&] { return nlopt_cross_check(burn, model, criterion, dv_max_mps, options); });
}

/// Burn (burn.hpp): the fields every planner's plan has; the plans of every planner derive from it.
void bind_burn(py::module_& m) {
  py::class_<Burn>(m, "Burn",
                   "The fields every planner's plan has (AvoidanceBurn, MultiAvoidanceBurn, ... derive from it); "
                   "construct one to cross-check or return from a burn planned elsewhere.")
      .def(py::init([](PlanStatus status, double t_before_tca_s, const Vector3d& dv_rtn_mps, std::string message) {
             Burn b;
             b.status = status;
             b.message = std::move(message);
             b.t_before_tca_s = t_before_tca_s;
             b.dv_rtn_mps = dv_rtn_mps;
             b.dv_norm_mps = dv_rtn_mps.norm();
             return b;
           }),
           py::arg("status"), py::arg("t_before_tca_s"), py::arg("dv_rtn_mps"), py::arg("message") = "")
      .def_readonly("status", &Burn::status)
      .def_readonly("message", &Burn::message, "why, when status is not ok; otherwise what the planner certified")
      .def_readonly("t_before_tca_s", &Burn::t_before_tca_s,
                    "[s before TCA] (several conjunctions: before the earliest TCA)")
      .def_readonly("dv_rtn_mps", &Burn::dv_rtn_mps, "(3,) [m/s], manoeuvring object's RTN at the burn")
      .def_readonly("dv_norm_mps", &Burn::dv_norm_mps, "|dv| [m/s]")
      .def("usable", &Burn::usable, "True for ok or not_needed (dv = 0).");
}

void bind_planner(py::module_& m) {
  py::class_<ImpulsiveProblem>(m, "ImpulsiveProblem",
                               "One impulse in `window` [s before TCA], each component bounded by dv_max_mps [m/s].")
      .def(py::init([](const BurnWindow& w, double dv_max) {
             return ImpulsiveProblem{w, dv_max};
           }),
           py::arg("window"), py::arg("dv_max_mps") = 100.0)
      .def_readwrite("window", &ImpulsiveProblem::window)
      .def_readwrite("dv_max_mps", &ImpulsiveProblem::dv_max_mps, "[m/s]")
      .def("validate", &ImpulsiveProblem::validate)
      .def("__repr__", [](const ImpulsiveProblem& p) {
        return ReprBuilder("ImpulsiveProblem")
            .raw("window", "BurnWindow(" + repr_number(p.window.t_min_before_tca_s) + ", " +
                               repr_number(p.window.t_max_before_tca_s) + ")")
            .field("dv_max_mps", p.dv_max_mps)
            .str();
      });

  py::class_<NloptOptions>(m, "NloptOptions", "Multistart and tolerance settings of solve_nlopt.")
      .def(py::init<>())
      .def_readwrite("seed", &NloptOptions::seed)
      .def_readwrite("starts_per_branch", &NloptOptions::starts_per_branch)
      .def_readwrite("starts_per_burn_time", &NloptOptions::starts_per_burn_time)
      .def_readwrite("burn_time_starts_per_period", &NloptOptions::burn_time_starts_per_period)
      .def_readwrite("max_burn_time_starts", &NloptOptions::max_burn_time_starts)
      .def_readwrite("xtol_rel", &NloptOptions::xtol_rel)
      .def_readwrite("ftol_rel", &NloptOptions::ftol_rel)
      .def_readwrite("max_evaluations_per_start", &NloptOptions::max_evaluations_per_start)
      .def_readwrite("restarts", &NloptOptions::restarts)
      .def_readwrite("constraint_tolerance", &NloptOptions::constraint_tolerance)
      .def_readwrite("kkt_tolerance", &NloptOptions::kkt_tolerance)
      .def("validate", &NloptOptions::validate);

  py::enum_<PlanStatus>(
      m, "PlanStatus",
      "Every planner's outcome. ok: certified; not_needed: the requirement already holds (dv 0); "
      "uncertified: feasible but a check failed; failed: no burn; blackout: the burn time is in a blackout window. "
      "str() is the CSV spelling.")
      .value("ok", PlanStatus::ok)
      .value("not_needed", PlanStatus::not_needed)
      .value("uncertified", PlanStatus::uncertified)
      .value("failed", PlanStatus::failed)
      .value("blackout", PlanStatus::blackout)
      .def(
          "__str__", [](PlanStatus s) { return std::string(plan_status_name(s)); }, py::prepend());
  // The names of the two enums it replaces.
  m.attr("SolveStatus") = m.attr("PlanStatus");
  m.attr("AvoidanceStatus") = m.attr("PlanStatus");
  bind_burn(m);

  py::class_<NloptResult>(m, "NloptResult", "Outcome of solve_nlopt.")
      .def_readonly("status", &NloptResult::status)
      .def_readonly("message", &NloptResult::message)
      .def_readonly("dv_mps", &NloptResult::dv_mps, "(3,) best impulse [m/s], model frame; NaN when failed")
      .def_readonly("dv_norm_mps", &NloptResult::dv_norm_mps, "[m/s]; NaN when failed")
      .def_readonly("t_before_tca_s", &NloptResult::t_before_tca_s, "burn time of the best point [s before TCA]")
      .def_readonly("branch", &NloptResult::branch, "criterion branch the best point satisfies")
      .def_readonly("starts", &NloptResult::starts)
      .def_readonly("failed_starts", &NloptResult::failed_starts)
      .def_readonly("unreachable_branches", &NloptResult::unreachable_branches)
      .def_readonly("evaluations", &NloptResult::evaluations)
      .def("proven_unreachable", &NloptResult::proven_unreachable,
           "True when no branch can be reached within dv_max (decided exactly, fixed burn time, affine branches).")
      .def("__repr__", [](const NloptResult& r) { return repr(r); });

  m.def("solve_nlopt", &solve_checked, py::arg("model"), py::arg("criterion"), py::arg("problem"),
        py::arg("options") = NloptOptions{},
        "Minimum |dv| [m/s] reaching `criterion` at TCA under linear dynamics `model` by NLopt multistart SLSQP, "
        "each point KKT-certified. `model` and `criterion` may be Python subclasses. Numerical failure is a "
        "status, not an exception; InvalidArgument for a bad problem or options; an exception raised by a "
        "Python override is re-raised.");
  m.def(
      "solve_nlopt",
      [](const CircularOrbit& orbit, const TcaCriterion& criterion, const ImpulsiveProblem& problem,
         const NloptOptions& options) { return solve_checked(CwTransitionModel(orbit), criterion, problem, options); },
      py::arg("orbit"), py::arg("criterion"), py::arg("problem"), py::arg("options") = NloptOptions{},
      "The same with Clohessy-Wiltshire dynamics about `orbit`.");

  py::class_<NloptCrossCheck>(m, "NloptCrossCheck", "A planner's burn checked by an NLopt solve at its time.")
      .def_readonly("nlopt", &NloptCrossCheck::nlopt, "the solve; a status other than failed carries a finite |dv|")
      .def_readonly("rel_gap", &NloptCrossCheck::rel_gap,
                    "|dv_nlopt| / |dv_burn| - 1 (< 0: NLopt found a cheaper burn); NaN when NLopt failed or the "
                    "burn has no impulse")
      .def("__repr__", [](const NloptCrossCheck& c) {
        return ReprBuilder("NloptCrossCheck").raw("nlopt", repr(c.nlopt)).field("rel_gap", c.rel_gap).str();
      });
  m.def("nlopt_cross_check", &cross_check_checked, py::arg("burn"), py::arg("model"), py::arg("criterion"),
        py::arg("dv_max_mps") = 100.0, py::arg("options") = NloptOptions{},
        "Any planner's burn (a Burn) checked by solve_nlopt at its time with `model` and `criterion` (the "
        "cross-check of cavoid-sweep --method both and cavoid-cdm plan --nlopt). `model` and `criterion` may be "
        "Python subclasses.");
}

void bind_thrusters(py::module_& m) {
  py::class_<Thruster>(m, "Thruster", "A row of the memo's Table 2: specific impulse range [s].")
      .def(py::init([](std::string name, std::string label, double isp_min, double isp_max) {
             return Thruster{std::move(name), std::move(label), isp_min, isp_max};
           }),
           py::arg("name"), py::arg("label"), py::arg("isp_min_s"), py::arg("isp_max_s"))
      .def_readwrite("name", &Thruster::name)
      .def_readwrite("label", &Thruster::label)
      .def_readwrite("isp_min_s", &Thruster::isp_min_s, "[s]")
      .def_readwrite("isp_max_s", &Thruster::isp_max_s, "[s]")
      .def("exhaust_velocity_min_mps", &Thruster::exhaust_velocity_min_mps, "[m/s], memo g0 = 9.81")
      .def("exhaust_velocity_max_mps", &Thruster::exhaust_velocity_max_mps, "[m/s], memo g0 = 9.81")
      .def("__repr__", [](const Thruster& t) {
        return ReprBuilder("Thruster")
            .field("name", t.name)
            .field("isp_min_s", t.isp_min_s)
            .field("isp_max_s", t.isp_max_s)
            .str();
      });
  m.def("thruster_catalogue", &thruster_catalogue, "Memo Table 2, in the memo's order.");
  m.def("find_thruster", &find_thruster, py::arg("name"), "The thruster called `name`; InvalidArgument otherwise.");
  m.def("thruster_names", &thruster_names);
  m.def("propellant_from_final_mass_kg", py::vectorize(&propellant_from_final_mass_kg), py::arg("dv_mps"),
        py::arg("exhaust_velocity_mps"), py::arg("final_mass_kg"),
        "Memo Eq. (9): propellant [kg] for dv [m/s] given the post-burn mass [kg]. Vectorised.");
  m.def("propellant_from_initial_mass_kg", py::vectorize(&propellant_from_initial_mass_kg), py::arg("dv_mps"),
        py::arg("exhaust_velocity_mps"), py::arg("initial_mass_kg"),
        "Memo Eqs. (7)-(8): propellant [kg] for dv [m/s] given the pre-burn mass [kg]. Vectorised.");
  m.def("exhaust_velocity_mps", py::vectorize(&exhaust_velocity_mps), py::arg("isp_s"),
        py::arg("g0_mps2") = constants::memo_g0_mps2, "Memo Eq. (2): v_e = I_sp g0 [m/s]. Vectorised.");

  py::class_<RegimePreset>(m, "RegimePreset", "One of the memo's regimes (Section 4, Table 1).")
      .def_readonly("name", &RegimePreset::name)
      .def_readonly("altitude_m", &RegimePreset::altitude_m, "[m]")
      .def_readonly("box", &RegimePreset::box)
      .def("orbit", &RegimePreset::orbit, "Circular orbit with the memo's mu and the WGS-84 radius.")
      .def("__repr__", [](const RegimePreset& r) {
        return ReprBuilder("RegimePreset").field("name", r.name).field("altitude_m", r.altitude_m).str();
      });
  m.def("regime_presets", &regime_presets, "LEO (800 km, box 0.2/1/1 km) and GEO (35 786 km, 10/10/10 km).");
  m.def("find_regime", &find_regime, py::arg("name"), "'leo' or 'geo'; InvalidArgument otherwise.");
  m.def("memo_orbit_from_altitude", &memo_orbit_from_altitude, py::arg("altitude_m"),
        "Circular orbit at altitude_m [m] with the memo's mu and the WGS-84 radius.");
}

void bind_sweep(py::module_& m) {
  py::enum_<SweepMethod>(m, "SweepMethod", "closed form only, or with an NLopt solve at every point.")
      .value("closed", SweepMethod::closed)
      .value("nlopt", SweepMethod::nlopt)
      .value("both", SweepMethod::both)
      .def(
          "__str__", [](const py::object& v) { return py::str(v.attr("name")); }, py::prepend());
  py::class_<SweepCase>(m, "SweepCase", "One orbit and box to sweep.")
      .def(py::init([](std::string regime, const CircularOrbit& orbit, const ProximityBox& box) {
             return SweepCase{std::move(regime), orbit, box};
           }),
           py::arg("regime"), py::arg("orbit"), py::arg("box"))
      .def_readwrite("regime", &SweepCase::regime)
      .def_readwrite("orbit", &SweepCase::orbit)
      .def_readwrite("box", &SweepCase::box)
      .def("validate", &SweepCase::validate);
  py::class_<SweepSettings>(m, "SweepSettings",
                            "Burn times from window.t_max_before_tca_s down to t_min in steps of step_s [s].")
      .def(py::init<>())
      .def_readwrite("window", &SweepSettings::window)
      .def_readwrite("step_s", &SweepSettings::step_s, "[s]")
      .def_readwrite("method", &SweepSettings::method)
      .def_readwrite("dv_max_mps", &SweepSettings::dv_max_mps, "[m/s]")
      .def_readwrite("nlopt", &SweepSettings::nlopt)
      .def_readwrite("thruster", &SweepSettings::thruster, "Thruster or None: propellant at its maximum I_sp")
      .def_readwrite("mass_kg", &SweepSettings::mass_kg, "spacecraft mass before the burn [kg]")
      .def("validate", &SweepSettings::validate)
      .def("point_count", &SweepSettings::point_count)
      .def("burn_times_s", [](const SweepSettings& s) {
        const std::vector<double> t = sweep_burn_times_s(s);
        return py::array_t<double>(static_cast<py::ssize_t>(t.size()), t.data());
      });

  m.def(
      "run_sweep",
      [](const SweepCase& sweep_case, const SweepSettings& settings) {
        const std::size_t count = settings.point_count();
        std::vector<double> t, dv_min, dv, theory, rate, nlopt_dv, nlopt_gap, propellant;
        std::vector<int> axis;
        std::vector<std::string> status;
        t.reserve(count);
        {
          py::gil_scoped_release release;
          SignalCheck check_signals;
          run_sweep(sweep_case, settings, [&](const SweepRow& row) {
            check_signals();
            const double nan = std::numeric_limits<double>::quiet_NaN();
            t.push_back(row.t_before_tca_s);
            dv_min.push_back(row.exact.dv_norm_mps);
            dv.insert(dv.end(), row.exact.dv_mps.data(), row.exact.dv_mps.data() + 3);
            axis.push_back(static_cast<int>(row.exact.exit_axis));
            theory.push_back(row.dv_intrack_theory_mps);
            rate.push_back(row.exact.ddv_dt_mps_per_s * 3600.0);
            if (settings.uses_nlopt()) {
              const bool ok = row.nlopt && row.nlopt->status != SolveStatus::failed;
              nlopt_dv.push_back(ok ? row.nlopt->dv_norm_mps : nan);
              nlopt_gap.push_back(ok ? row.nlopt_rel_gap : nan);
              status.emplace_back(row.nlopt ? status_name(row.nlopt->status) : "failed");
            }
            if (settings.thruster) propellant.push_back(row.propellant_kg ? *row.propellant_kg : nan);
          });
        }
        auto column = [](const std::vector<double>& v) {
          return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
        };
        py::dict out;
        const auto n = static_cast<py::ssize_t>(t.size());
        out["regime"] = sweep_case.regime;
        out["t_before_tca_s"] = column(t);
        out["dv_min_mps"] = column(dv_min);
        out["dv_mps"] = py::array_t<double>({n, py::ssize_t(3)}, dv.data());
        out["exit_axis"] = py::array_t<int>(n, axis.data());
        out["dv_intrack_theory_mps"] = column(theory);
        out["ddv_dt_mps_per_h"] = column(rate);
        if (settings.uses_nlopt()) {
          out["dv_nlopt_mps"] = column(nlopt_dv);
          out["nlopt_rel_gap"] = column(nlopt_gap);
          out["nlopt_status"] = status;
        }
        if (settings.thruster) out["propellant_kg"] = column(propellant);
        return out;
      },
      py::arg("sweep_case"), py::arg("settings"),
      "The cavoid-sweep table as a dict of NumPy columns named as the CSV's (t_before_tca_s, dv_min_mps, "
      "dv_mps (N, 3) for dv_radial/intrack/crosstrack_mps, exit_axis 0/1/2, dv_intrack_theory_mps (inf where "
      "the CSV cell is empty), ddv_dt_mps_per_h; with NLopt dv_nlopt_mps, nlopt_rel_gap (NaN when failed), "
      "nlopt_status; with a thruster propellant_kg). Raises InvalidArgument as run_sweep does.");
}

/// The C++ loop the vectorised call is benchmarked against (bench/bench_python.py): the
/// checked box_exit_min_dv at every t, results kept, timed with steady_clock [s].
void bind_bench(py::module_& m) {
  py::module_ b = m.def_submodule("_bench", "Timing helpers for bench/bench_python.py (not API).");
  b.def("box_exit_cpp_loop_s", [](const CircularOrbit& orbit, const DoubleArray& t, const ProximityBox& box) {
    std::vector<Manoeuvre> out(static_cast<std::size_t>(t.size()));
    const double* in = t.data();
    py::gil_scoped_release release;
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = box_exit_min_dv(orbit, in[i], box);
    const auto stop = std::chrono::steady_clock::now();
    volatile double sink = out.empty() ? 0.0 : out.back().dv_norm_mps;
    (void)sink;
    return std::chrono::duration<double>(stop - start).count();
  });
  b.def(
      "noop", [] {}, "An empty bound function: the floor of a call's overhead.");
}

}  // namespace

void bind_impulsive(py::module_& m) {
  bind_box_exit(m);
  bind_planner(m);
  bind_thrusters(m);
  bind_sweep(m);
  bind_bench(m);
}

}  // namespace cavoid::python
