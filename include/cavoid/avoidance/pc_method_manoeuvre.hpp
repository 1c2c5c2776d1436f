#pragma once
/// @file pc_method_manoeuvre.hpp
/// A Pc-sized burn under a chosen collision-probability method: the 2-D Pc
/// (the exact planner, exact_avoidance.hpp, unchanged), or the curvilinear Nc2D (nc2d.hpp) or
/// Nc3D (nc3d.hpp), which see the whole encounter and so also the velocity change of a burn.
///
/// Model: a burn dv [m/s] (manoeuvring object's RTN at the burn) t seconds before TCA moves
/// the manoeuvring object's state at TCA by M (B(t) dv, D(t) dv): B, D the problem's
/// LinearTransitionModel (position and velocity rows), M its RTN-to-inertial rotation at TCA.
/// Both position and velocity changes are applied to the states fed to Nc2D / Nc3D; the
/// inertial covariances stay those of the CDM.
///
/// Search (not a certified minimum: the convexity of the high-Pc set that certifies the 2-D
/// planner is not known for Nc2D / Nc3D): along candidate directions of dv (the 2-D optimum's
/// when the 2-D planner plans a burn, and +- the right singular vector of the largest singular
/// value of the miss map A(t) = P B(t)), the least scale s with Pc(s d) <= max_pc, by
/// geometric growth to the first feasible scale (from the 2-D optimum's |dv|, else
/// initial_scale_mps) and then bisection to scale_tolerance (relative); a later direction is
/// searched only if it is feasible at the best scale so far. The cheapest feasible candidate is
/// the burn; its Pc is evaluated again at the returned dv, and the plan fails when that Pc is
/// below jump_fraction max_pc (a jump across the threshold). Status: uncertified (feasible,
/// minimality not proven), not_needed, or failed.

#include <limits>
#include <string>

#include "cavoid/avoidance/avoidance_problem.hpp"
#include "cavoid/avoidance/exact_avoidance.hpp"
#include "cavoid/conjunction/conjunction.hpp"
#include "cavoid/conjunction/nc2d.hpp"
#include "cavoid/conjunction/nc3d.hpp"
#include "cavoid/conjunction/pc_method.hpp"

namespace cavoid {

struct PcMethodManoeuvreOptions {
  /// Bisection stops when the bracket of the scale is below this fraction of it.
  double scale_tolerance = 1e-4;
  /// Growth factor of the scale until Pc <= max_pc, and at most this many growth steps.
  double growth = 2.0;
  int max_growth_steps = 60;
  /// First scale tried when the 2-D planner gives none [m/s].
  double initial_scale_mps = 1e-3;
  /// The plan fails when the method's Pc at the bisection's end is below this fraction of
  /// max_pc: a Pc that jumps across the threshold is not continuous there.
  double jump_fraction = 1e-2;
  Nc2dOptions nc2d;
  Nc3dOptions nc3d;
  ExactAvoidanceOptions exact;
};

/// The burn (burn.hpp's fields; miss_after_m and the 2-D pc_after of AvoidanceBurn are the
/// 2-D model's at the returned dv) and the chosen method's Pc before and after it.
struct PcMethodBurn {
  AvoidanceBurn burn;
  PcMethod method = PcMethod::pc2d;
  /// NaN (not known) when the method did not converge before the burn (status failed).
  double pc_before = 0.0;
  double pc_after = 0.0;
  /// Evaluations of the method's Pc (0 for the 2-D method, which the exact planner sizes).
  int evaluations = 0;
  /// With an execution error (pc_method_constraints.hpp): the method's Pc at the burn without
  /// it (pc_after includes it); NaN otherwise.
  double pc_after_without_error = std::numeric_limits<double>::quiet_NaN();
};

/// Nc2D or Nc3D (options.nc2d / options.nc3d) of inertial states and covariances at TCA; sets
/// *converged (if non-null). Throws cavoid::invalid_argument for pc2d (no states there).
double method_pc_of_states(PcMethod method, const Vector6d& x1, const Matrix6d& p1, const Vector6d& x2,
                           const Matrix6d& p2, double hbr_m, const PcMethodManoeuvreOptions& options, bool* converged);

/// The conjunction's inertial states after a burn dv_rtn_mps at t_before_tca_s under the
/// problem's model: object 1 and 2 states [m, m/s] at TCA (only the manoeuvring one moves).
void states_after_burn(const AvoidanceProblem& problem, const Conjunction& conjunction, double t_before_tca_s,
                       const Vector3d& dv_rtn_mps, Vector6d& x1, Vector6d& x2);

/// Pc under `method` after the burn (the 2-D Pc from the problem's kernel for pc2d). Sets
/// *converged (if non-null) to whether the method converged; an unconverged value is never
/// used to size a burn.
double pc_after_burn(const AvoidanceProblem& problem, const Conjunction& conjunction, PcMethod method,
                     double t_before_tca_s, const Vector3d& dv_rtn_mps, const PcMethodManoeuvreOptions& options = {},
                     bool* converged = nullptr);

/// The burn t_before_tca_s before TCA that brings the `method` Pc to the problem's max_pc
/// (see the file comment). `conjunction` is the one the problem was built from. Throws
/// cavoid::invalid_argument when the requirement is a miss distance and method is not pc2d.
/// Never throws for a numerical failure (status failed, with the reason).
PcMethodBurn plan_pc_method_burn(const AvoidanceProblem& problem, const Conjunction& conjunction, PcMethod method,
                                 double t_before_tca_s, const PcMethodManoeuvreOptions& options = {});

}  // namespace cavoid
