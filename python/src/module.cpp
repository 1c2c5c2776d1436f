/// @file module.cpp
/// cavoid._cavoid: the compiled half of the Python package `cavoid` (python/cavoid/).

#include "bindings.hpp"
#include "cavoid/version.hpp"

PYBIND11_MODULE(_cavoid, m) {
  m.doc() =
      "cavoid: spacecraft collision-avoidance manoeuvre planning (Gavigan 2013 impulsive CW box exit, "
      "Wang & Schaub 2009 electrostatic three-phase charge schedule). SI units (m, s, kg, C) unless a name "
      "says otherwise; CW / RTN frame x radial, y in-track, z cross-track.";
  m.attr("__version__") = CAVOID_VERSION_STRING;
  cavoid::python::bind_errors(m);
  cavoid::python::bind_core(m);
  cavoid::python::bind_impulsive(m);
  cavoid::python::bind_electrostatic(m);
  cavoid::python::bind_shielded(m);
  cavoid::python::bind_cdm(m);
  cavoid::python::bind_pc(m);
  cavoid::python::bind_pc_methods(m);
  cavoid::python::bind_nc(m);
  cavoid::python::bind_restitution(m);
  cavoid::python::bind_multi(m);
  // Before bind_dynamics: SeveralBurnVerifier's methods take an ExecutionError (a registered
  // type names itself in the signature; an unregistered one shows its C++ name).
  cavoid::python::bind_execution_error(m);
  cavoid::python::bind_dynamics(m);
  cavoid::python::bind_batch(m);
  cavoid::python::bind_operations(m);
  cavoid::python::bind_pc_method_plans(m);
}
