/// @file bind_core.cpp
/// Exceptions, constants, orbit / box / burn window, Clohessy-Wiltshire matrices, the
/// linear transition model, TCA criteria (with the trampoline that lets Python subclass
/// TcaCriterion) and the conjunction record.

#include <pybind11/stl.h>

#include <cmath>
#include <optional>
#include <string>

#include "bindings.hpp"
#include "cavoid/astro/circular_orbit.hpp"
#include "cavoid/astro/conic.hpp"
#include "cavoid/avoidance/box_exit_criterion.hpp"
#include "cavoid/avoidance/sweep.hpp"
#include "cavoid/avoidance/tca_criterion.hpp"
#include "cavoid/conjunction/conjunction.hpp"
#include "cavoid/core/burn_window.hpp"
#include "cavoid/core/constants.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/electrostatic/charge_schedule.hpp"
#include "cavoid/electrostatic/coulomb.hpp"
#include "cavoid/impulsive/box_exit.hpp"
#include "cavoid/impulsive/proximity_box.hpp"
#include "cavoid/relative/cw.hpp"
#include "cavoid/relative/cw_transition_model.hpp"
#include "cavoid/relative/linear_transition_model.hpp"
#include "trampolines.hpp"

namespace cavoid::python {

namespace {

PyObject* new_exception(py::module_& m, const char* name, const char* doc, PyObject* bases) {
  const std::string qualified = std::string("cavoid.") + name;
  PyObject* type = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases, nullptr);
  if (!type) throw py::error_already_set();
  m.add_object(name, py::handle(type));  // the module keeps the reference
  return type;
}

PyObject* tuple_of(PyObject* a, PyObject* b) {
  PyObject* t = PyTuple_Pack(2, a, b);
  if (!t) throw py::error_already_set();
  return t;
}

}  // namespace

void bind_errors(py::module_& m) {
  static PyObject* error = nullptr;
  static PyObject* invalid = nullptr;
  static PyObject* no_sol = nullptr;
  static PyObject* convergence = nullptr;
  static PyObject* integration = nullptr;
  static PyObject* io = nullptr;
  error = new_exception(m, "Error", "Base class of every error cavoid raises.", PyExc_Exception);
  PyObject* invalid_bases = tuple_of(error, PyExc_ValueError);
  invalid = new_exception(m, "InvalidArgument",
                          "A value outside a function's documented domain (C++ cavoid::invalid_argument); the "
                          "message names the value. Also a ValueError.",
                          invalid_bases);
  Py_DECREF(invalid_bases);
  no_sol = new_exception(m, "NoSolution",
                         "Valid input for which the requested solution does not exist (C++ cavoid::no_solution); "
                         "the message says which condition fails, with numbers. Not a ValueError.",
                         error);
  convergence = new_exception(
      m, "ConvergenceError", "An iterative method did not reach its tolerance (C++ cavoid::convergence_error).", error);
  integration = new_exception(m, "IntegrationError",
                              "The ODE integrator (CVODE) failed (C++ cavoid::integration_error).", convergence);
  PyObject* io_bases = tuple_of(error, PyExc_OSError);
  io = new_exception(m, "IoError", "Reading or writing a file failed (C++ cavoid::io_error). Also an OSError.",
                     io_bases);
  Py_DECREF(io_bases);

  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const cavoid::invalid_argument& e) {
      PyErr_SetString(invalid, e.what());
    } catch (const cavoid::no_solution& e) {
      PyErr_SetString(no_sol, e.what());
    } catch (const cavoid::integration_error& e) {
      PyErr_SetString(integration, e.what());
    } catch (const cavoid::convergence_error& e) {
      PyErr_SetString(convergence, e.what());
    } catch (const cavoid::io_error& e) {
      PyErr_SetString(io, e.what());
    }
  });
}

namespace {

void bind_constants(py::module_& m) {
  py::module_ c = m.def_submodule("constants", "Physical constants and limits, SI units.");
  c.attr("pi") = constants::pi;
  c.attr("wgs84_earth_mu_m3ps2") = constants::wgs84_earth_mu_m3ps2;
  c.attr("gavigan_memo_earth_mu_m3ps2") = constants::gavigan_memo_earth_mu_m3ps2;
  c.attr("earth_equatorial_radius_m") = constants::earth_equatorial_radius_m;
  c.attr("memo_g0_mps2") = constants::memo_g0_mps2;
  c.attr("wang_schaub_coulomb_constant") = constants::wang_schaub_coulomb_constant;
  c.attr("coulomb_constant_codata") = constants::coulomb_constant_codata;
  c.attr("no_shielding") = constants::no_shielding;
  c.attr("speed_of_light_mps") = speed_of_light_mps;
  c.attr("max_burn_phase_rad") = max_burn_phase_rad;
  c.attr("max_window_grid_intervals") = max_window_grid_intervals;
  c.attr("max_sweep_points") = max_sweep_points;
  c.attr("max_mu_I_over_mu_I_c") = max_mu_I_over_mu_I_c;
  c.attr("debye_factor_zero_beyond") = debye_factor_zero_beyond;
}

void bind_geometry(py::module_& m) {
  py::enum_<Axis>(m, "Axis", "CW frame axes in state order: radial (x), intrack (y), crosstrack (z).")
      .value("radial", Axis::radial)
      .value("intrack", Axis::intrack)
      .value("crosstrack", Axis::crosstrack)
      .def(
          "__str__", [](Axis v) { return std::string(axis_name(v)); }, py::prepend());

  py::class_<ProximityBox>(m, "ProximityBox",
                           "Proximity box centred on the un-manoeuvred position: half sizes [m] along radial, "
                           "in-track, cross-track (memo Table 1).")
      .def(py::init([](const Vector3d& half_size_m) {
             ProximityBox b{half_size_m};
             b.validate();
             return b;
           }),
           py::arg("half_size_m"), "half_size_m: (3,) half sizes [m], each finite and > 0 (else InvalidArgument).")
      .def_readwrite("half_size_m", &ProximityBox::half_size_m, "(3,) half sizes [m]: radial, in-track, cross-track.")
      .def("half_size", &ProximityBox::half_size, py::arg("axis"), "Half size [m] along `axis`.")
      .def("validate", &ProximityBox::validate, "Raises InvalidArgument unless every half size is finite and > 0.")
      .def("is_outside", &ProximityBox::is_outside, py::arg("r_m"), py::arg("relative_tolerance") = 0.0,
           "Memo Eq. (4): True when some |r_i| [m] >= half size i (1 - relative_tolerance).")
      .def("__repr__", [](const ProximityBox& b) {
        return ReprBuilder("ProximityBox").raw("half_size_m", repr_vector(b.half_size_m)).str();
      });

  py::class_<CircularOrbit>(m, "CircularOrbit",
                            "Circular reference orbit: semi-major axis [m], gravitational parameter [m^3/s^2] "
                            "(default WGS-84 Earth).")
      .def(py::init([](double a, double mu) {
             CircularOrbit o{a, mu};
             o.validate();
             return o;
           }),
           py::arg("semi_major_axis_m"), py::arg("mu_m3ps2") = constants::wgs84_earth_mu_m3ps2)
      .def_readwrite("semi_major_axis_m", &CircularOrbit::semi_major_axis_m, "[m]")
      .def_readwrite("mu_m3ps2", &CircularOrbit::mu_m3ps2, "[m^3/s^2]")
      .def("mean_motion_radps", &CircularOrbit::mean_motion_radps, "Mean motion n = sqrt(mu / a^3) [rad/s].")
      .def("period_s", &CircularOrbit::period_s, "Orbital period 2 pi / n [s].")
      .def("validate", &CircularOrbit::validate)
      .def_static("from_altitude", &CircularOrbit::from_altitude, py::arg("altitude_m"),
                  py::arg("body_radius_m") = constants::earth_equatorial_radius_m,
                  py::arg("mu_m3ps2") = constants::wgs84_earth_mu_m3ps2,
                  "Circular orbit at altitude_m [m] above a sphere of body_radius_m [m] (default WGS-84 Earth).")
      .def("__repr__", [](const CircularOrbit& o) {
        return ReprBuilder("CircularOrbit")
            .field("semi_major_axis_m", o.semi_major_axis_m)
            .field("mu_m3ps2", o.mu_m3ps2)
            .str();
      });

  py::class_<BurnWindow>(m, "BurnWindow",
                         "Burn times t in [t_min_before_tca_s, t_max_before_tca_s], seconds BEFORE TCA "
                         "(0 < t_min <= t_max; equal ends: a fixed burn time).")
      .def(py::init([](double t_min, double t_max) {
             BurnWindow w{t_min, t_max};
             w.validate();
             return w;
           }),
           py::arg("t_min_before_tca_s"), py::arg("t_max_before_tca_s"))
      .def_readwrite("t_min_before_tca_s", &BurnWindow::t_min_before_tca_s, "Burn closest to TCA [s before TCA].")
      .def_readwrite("t_max_before_tca_s", &BurnWindow::t_max_before_tca_s, "Earliest burn [s before TCA].")
      .def_static("at", &BurnWindow::at, py::arg("t_before_tca_s"), "A fixed burn time [s before TCA].")
      .def("is_fixed", &BurnWindow::is_fixed)
      .def("length_s", &BurnWindow::length_s, "t_max - t_min [s].")
      .def("contains", &BurnWindow::contains, py::arg("t_before_tca_s"))
      .def("validate", &BurnWindow::validate, py::arg("what") = "burn window")
      .def("__repr__", [](const BurnWindow& w) {
        return ReprBuilder("BurnWindow")
            .field("t_min_before_tca_s", w.t_min_before_tca_s)
            .field("t_max_before_tca_s", w.t_max_before_tca_s)
            .str();
      });

  py::class_<KeplerState>(m, "KeplerState", "A position [m] and velocity [m/s] (relative or inertial).")
      .def(py::init([](const Vector3d& r, const Vector3d& v) {
             return KeplerState{r, v};
           }),
           py::arg("r_m"), py::arg("v_mps"))
      .def_readwrite("r_m", &KeplerState::r_m, "(3,) position [m]")
      .def_readwrite("v_mps", &KeplerState::v_mps, "(3,) velocity [m/s]")
      .def("__repr__", [](const KeplerState& s) {
        return ReprBuilder("KeplerState").raw("r_m", repr_vector(s.r_m)).raw("v_mps", repr_vector(s.v_mps)).str();
      });
}

/// Scalar and array forms of a CW block: f(n, t) with t a float (fast path, a (Rows, Cols)
/// array back) or any array of times (t.shape + (Rows, Cols)).
/// The CW matrices' domain: a mean motion n_radps finite and > 0, a time t_s finite, the
/// phase |n t| at most max_burn_phase_rad (beyond it sin(nt) has no correct digit). NaN or
/// n <= 0 once returned NaN matrices.
void check_cw_arguments(double n, double t) {
  detail::require_positive("n_radps", n);
  detail::require_finite("t_s", t);
  if (!(std::abs(n * t) <= max_burn_phase_rad))
    detail::throw_invalid("orbit phase |n_radps t_s| [rad]", std::abs(n * t), "must be <= 1e9");
}

template <int Rows, int Cols, class F>
void def_cw(py::module_& m, const char* name, F f, const char* doc) {
  m.def(
      name,
      [f](double n, double t) {
        check_cw_arguments(n, t);
        return f(n, t);
      },
      py::arg("n_radps"), py::arg("t_s").noconvert(), doc);
  m.def(
      name,
      [f](double n, const DoubleArray& t) {
        return map_fixed<Rows, Cols>(t, [f, n](double ti) {
          check_cw_arguments(n, ti);
          return f(n, ti);
        });
      },
      py::arg("n_radps"), py::arg("t_s"), doc);
}

void bind_cw(py::module_& m) {
  def_cw<3, 3>(
      m, "cw_phi_rr", [](double n, double t) { return cw_phi_rr(n, t); },
      "CW position-from-position block Phi_rr(t) (memo Eq. 1). n_radps: mean motion [rad/s]; t_s: elapsed "
      "time [s], a float or an array (result shape t.shape + (3, 3)).");
  def_cw<3, 3>(
      m, "cw_phi_rv", [](double n, double t) { return cw_phi_rv(n, t); },
      "CW position-from-velocity block Phi_rv(t) [s]: r(t) = Phi_rv v0 for r0 = 0 (memo Eq. 1). t_s a float "
      "or an array (result t.shape + (3, 3)).");
  def_cw<3, 3>(
      m, "cw_phi_vr", [](double n, double t) { return cw_phi_vr(n, t); },
      "CW velocity-from-position block Phi_vr(t) [1/s]. t_s a float or an array.");
  def_cw<3, 3>(
      m, "cw_phi_vv", [](double n, double t) { return cw_phi_vv(n, t); },
      "CW velocity-from-velocity block Phi_vv(t) (dimensionless). t_s a float or an array.");
  def_cw<6, 6>(
      m, "cw_stm", [](double n, double t) { return cw_stm(n, t); },
      "Full 6x6 CW state-transition matrix, x(t) = Phi(t) x(0), state [x, y, z, xdot, ydot, zdot] [m, m/s]. "
      "t_s a float or an array (result t.shape + (6, 6)).");
  m.def(
      "cw_propagate",
      [](const Vector6d& state, double n, double t) {
        check_cw_arguments(n, t);
        return cw_propagate(state, n, t);
      },
      py::arg("state"), py::arg("n_radps"), py::arg("t_s").noconvert(),
      "CW state [m, m/s] (6,) propagated by t_s [s].");
  m.def(
      "cw_propagate",
      [](const Vector6d& state, double n, const DoubleArray& t) {
        return map_fixed<6, 1>(t, [&state, n](double ti) {
          check_cw_arguments(n, ti);
          return Vector6d(cw_propagate(state, n, ti));
        });
      },
      py::arg("state"), py::arg("n_radps"), py::arg("t_s"),
      "CW state [m, m/s] (6,) propagated to each time of the array t_s [s]: result t.shape + (6,).");
  m.def(
      "cw_derivative", [](const Vector6d& state, double n) { return Vector6d(cw_derivative(state, n)); },
      py::arg("state"), py::arg("n_radps"), "Right-hand side of the CW equations d/dt [r, v] [m/s, m/s^2].");
}

void bind_models(py::module_& m) {
  py::class_<LinearTransitionModel, PyLinearTransitionModel, std::shared_ptr<LinearTransitionModel>>(
      m, "LinearTransitionModel",
      "Linear relative-motion model for a planner: r_tca = B(t) dv for one impulse dv [m/s] given t seconds before "
      "TCA (and v_tca = D(t) dv). Subclass it in Python and override name, position_from_impulse, "
      "position_from_impulse_rate, velocity_from_impulse and time_scale_s to plan with your own dynamics.")
      .def(py::init<>())
      .def("name", &LinearTransitionModel::name)
      .def("position_from_impulse", &LinearTransitionModel::position_from_impulse, py::arg("t_before_tca_s"),
           "B(t) [s], (3, 3): position at TCA [m] per unit impulse [m/s].")
      .def("position_from_impulse_rate", &LinearTransitionModel::position_from_impulse_rate, py::arg("t_before_tca_s"),
           "dB/dt (dimensionless), (3, 3).")
      .def("velocity_from_impulse", &LinearTransitionModel::velocity_from_impulse, py::arg("t_before_tca_s"),
           "D(t) (dimensionless), (3, 3): inertial velocity change at TCA [m/s] per unit impulse [m/s], on the "
           "axes of position_from_impulse.")
      .def("time_scale_s", &LinearTransitionModel::time_scale_s, "Time scale of B(t) [s] (CW: 1/n).");

  py::class_<CwTransitionModel, LinearTransitionModel, std::shared_ptr<CwTransitionModel>>(
      m, "CwTransitionModel", "Clohessy-Wiltshire about a circular orbit: B(t) = Phi_rv(t), dB/dt = Phi_vv(t).")
      .def(py::init<const CircularOrbit&>(), py::arg("orbit"))
      .def("orbit", &CwTransitionModel::orbit)
      .def("mean_motion_radps", &CwTransitionModel::mean_motion_radps, "[rad/s]")
      .def("__repr__", [](const CwTransitionModel& c) {
        return ReprBuilder("CwTransitionModel").field("semi_major_axis_m", c.orbit().semi_major_axis_m).str();
      });

  py::class_<TcaCriterion, PyTcaCriterion>(
      m, "TcaCriterion",
      "What a manoeuvre must achieve at TCA: a union of branches g_k(r_tca) <= 0 (r_tca [m], CW frame). Subclass "
      "it in Python and override name, branch_count, branch_label and branch_constraint (which returns (g, grad) "
      "with grad = dg/dr [1/m], shape (3,)); optionally branch_is_affine and mirror_of. solve_nlopt then "
      "optimises it in C++.")
      .def(py::init<>())
      .def("name", &TcaCriterion::name)
      .def("branch_count", &TcaCriterion::branch_count)
      .def("branch_label", &TcaCriterion::branch_label, py::arg("branch"))
      .def(
          "branch_constraint",
          [](const TcaCriterion& c, std::size_t branch, const Vector3d& r) {
            Vector3d grad = Vector3d::Zero();
            const double g = c.branch_constraint(branch, r, &grad);
            return py::make_tuple(g, grad);
          },
          py::arg("branch"), py::arg("r_tca_m"),
          "(g, grad): g_k(r) (dimensionless, <= 0 where branch k holds) and dg_k/dr [1/m], shape (3,).")
      .def("branch_is_affine", &TcaCriterion::branch_is_affine, py::arg("branch"))
      .def("mirror_of", &TcaCriterion::mirror_of, py::arg("branch"),
           "j < k when branch k is branch j seen through r -> -r, else None.")
      .def("is_satisfied", &TcaCriterion::is_satisfied, py::arg("r_tca_m"), py::arg("tolerance") = 0.0);

  py::class_<BoxExitCriterion, TcaCriterion>(m, "BoxExitCriterion",
                                             "Memo Eq. (4): |r_i| >= p_i for some axis i; branch 2i is the + face of "
                                             "axis i, 2i+1 the - face.")
      .def(py::init<const ProximityBox&>(), py::arg("box"))
      .def("box", &BoxExitCriterion::box)
      .def("__repr__", [](const BoxExitCriterion& c) {
        return ReprBuilder("BoxExitCriterion").raw("half_size_m", repr_vector(c.box().half_size_m)).str();
      });
}

void bind_conjunction(py::module_& m) {
  py::class_<ConjunctionObject>(m, "ConjunctionObject",
                                "One object of a conjunction at TCA, inertial frame, SI units; covariance in its RTN "
                                "frame [m^2, m^2/s, m^2/s^2].")
      .def(py::init<>())
      .def_readwrite("designator", &ConjunctionObject::designator)
      .def_readwrite("name", &ConjunctionObject::name)
      .def_readwrite("r_m", &ConjunctionObject::r_m, "(3,) position at TCA [m]")
      .def_readwrite("v_mps", &ConjunctionObject::v_mps, "(3,) velocity at TCA [m/s]")
      .def_readwrite("covariance_rtn", &ConjunctionObject::covariance_rtn, "(6, 6) RTN covariance")
      .def_readwrite("hbr_m", &ConjunctionObject::hbr_m, "Hard-body radius [m] or None")
      .def("__repr__", [](const ConjunctionObject& o) {
        return ReprBuilder("ConjunctionObject").field("designator", o.designator).field("name", o.name).str();
      });
  py::class_<Conjunction>(m, "Conjunction", "A conjunction at TCA as a CDM gives it, SI units, inertial frame.")
      .def(py::init<>())
      .def_readwrite("source", &Conjunction::source)
      .def_readwrite("message_id", &Conjunction::message_id)
      .def_readwrite("tca_utc", &Conjunction::tca_utc)
      .def_readwrite("ref_frame", &Conjunction::ref_frame)
      .def_readwrite("object1", &Conjunction::object1)
      .def_readwrite("object2", &Conjunction::object2)
      .def_readwrite("hbr_comment_m", &Conjunction::hbr_comment_m, "Combined HBR [m] from a COMMENT line, or None")
      .def_readwrite("warnings", &Conjunction::warnings)
      .def("__repr__", [](const Conjunction& c) {
        return ReprBuilder("Conjunction")
            .field("message_id", c.message_id)
            .field("tca_utc", c.tca_utc)
            .field("object1", c.object1.name)
            .field("object2", c.object2.name)
            .str();
      });
}

}  // namespace

void bind_core(py::module_& m) {
  bind_constants(m);
  bind_geometry(m);
  bind_cw(m);
  bind_models(m);
  bind_conjunction(m);
}

}  // namespace cavoid::python
