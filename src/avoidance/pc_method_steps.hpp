#pragma once
// The steps shared by the burns sized on Nc2D / Nc3D (pc_method_manoeuvre.cpp, the free
// direction; pc_method_constraints.cpp, a fixed axis, an execution error, the trigger and the
// blackouts): the counted Pc of the method, and the plans that are no burn or a failure.
// Private to src/avoidance.
#include <algorithm>
#include <cmath>
#include <exception>
#include <string>

#include "cavoid/avoidance/execution_error.hpp"
#include "cavoid/avoidance/fixed_axis_burn.hpp"
#include "cavoid/avoidance/pc_method_manoeuvre.hpp"
#include "cavoid/core/format.hpp"

namespace cavoid::detail {

/// The method's Pc after a burn dv at one burn time (with an execution error when `error` is
/// not none: pc_after_burn_with_error), counting the evaluations into *evaluations; `ok` is
/// whether the last one converged.
class MethodPc {
 public:
  MethodPc(const AvoidanceProblem& problem, const Conjunction& conjunction, PcMethod method, double t_before_tca_s,
           const PcMethodManoeuvreOptions& options, int* evaluations, const ExecutionError& error = {})
      : problem_(problem),
        conjunction_(conjunction),
        method_(method),
        t_(t_before_tca_s),
        options_(options),
        evaluations_(evaluations),
        error_(error) {}

  double operator()(const Vector3d& dv_rtn_mps);
  bool ok = false;

 private:
  const AvoidanceProblem& problem_;
  const Conjunction& conjunction_;
  PcMethod method_;
  double t_;
  const PcMethodManoeuvreOptions& options_;
  int* evaluations_;
  ExecutionError error_;
};

/// Throws cavoid::invalid_argument for a miss requirement with method != pc2d, or bad options.
void check_pc_method_inputs(const AvoidanceProblem& problem, PcMethod method, const PcMethodManoeuvreOptions& options);

/// `out` with a failed burn at t and the reason (pc_before and evaluations kept).
PcMethodBurn failed_pc_method_burn(PcMethodBurn out, double t_before_tca_s, const std::string& why);

/// `out` with no burn at t (status not_needed, the 2-D fields those before the burn, the
/// method's Pc after = before) and `message`.
PcMethodBurn unburnt_pc_method_burn(const AvoidanceProblem& problem, PcMethodBurn out, double t_before_tca_s,
                                    const std::string& message);

/// The reason to refuse a burn whose method Pc at the found scale is `pc_after` (re-evaluated,
/// converged `ok`): above max_pc, not converged, or below jump_fraction max_pc (a jump across
/// the threshold within the tolerance: docs/conjunction.md section 9); empty when usable.
std::string refused_pc_after(PcMethod method, double pc_after, bool ok, double max_pc, double pc_below,
                             double dv_norm_mps, const PcMethodManoeuvreOptions& options);

/// The 2-D fields of `b` (miss, Pc, log Pc, violation after) and dv at the found burn; status
/// uncertified with `message`.
void set_found_burn(const AvoidanceProblem& problem, double t_before_tca_s, const Vector3d& dv_rtn_mps,
                    const std::string& message, AvoidanceBurn& b);

/// The method's Pc at dv = 0 into out.pc_before (out.evaluations counted); false when it did
/// not converge.
bool method_pc_before(const AvoidanceProblem& problem, const Conjunction& conjunction, PcMethod method,
                      double t_before_tca_s, const PcMethodManoeuvreOptions& options, PcMethodBurn& out);

/// The free-direction search of pc_method_manoeuvre.hpp at t, for out.pc_before > max_pc
/// (out.method, pc_before and evaluations set): the burn, uncertified, or failed.
PcMethodBurn free_direction_pc_method_burn(const AvoidanceProblem& problem, const Conjunction& conjunction,
                                           double t_before_tca_s, const PcMethodManoeuvreOptions& options,
                                           PcMethodBurn out);

/// ln(Pc / max_pc) with Pc floored at the smallest normal double; NaN unless ok and finite.
double log_pc_ratio(double pc, bool ok, double max_pc);

/// The fixed-axis search of pc_method_constraints.hpp along unit u at t, for out.pc_before >
/// max_pc: the burn, uncertified, or failed.
PcMethodBurn axis_pc_method_burn(const AvoidanceProblem& problem, const Conjunction& conjunction, double t_before_tca_s,
                                 const Vector3d& u, const PcMethodManoeuvreOptions& options, PcMethodBurn out);

/// The burn with the execution error (pc_method_constraints.hpp): the first crossing along
/// the direction of `without` (the plan without the error; both signs of it with an axis).
PcMethodBurn error_pc_method_burn(const AvoidanceProblem& problem, const Conjunction& conjunction,
                                  double t_before_tca_s, const ExecutionError& error, const PcMethodBurn& without,
                                  bool both_signs, const PcMethodManoeuvreOptions& options);

/// One side of a fixed axis: the end of the violating interval found (feasible, g <= 0), or
/// why not.
struct AxisSide {
  RootResult root;
  bool found = false;
};

/// The end of the violating interval on side `sign` (+1, -1) of g(s) = ln(F(s u) / max_pc)
/// (g0 = g(0) > 0) by line_boundary from |s| = s0, with at most as many doublings as reach
/// `escape` [m/s] (and options.max_growth_steps), to options.scale_tolerance (relative).
template <class G>
AxisSide axis_side_of(G&& g, double g0, int sign, double s0, double escape, const PcMethodManoeuvreOptions& options) {
  RootTolerance tol;
  tol.relative_x = options.scale_tolerance;
  const int doublings = std::max(1, static_cast<int>(std::ceil(std::log2(std::max(escape / s0, 2.0)))) + 1);
  AxisSide out;
  out.root = line_boundary(g, g0, sign, s0, tol, std::min(doublings, options.max_growth_steps));
  out.found = out.root.converged() && out.root.f <= 0.0;
  return out;
}

/// "+ end 0.0085 m/s" or "- side: <root status> (at s ... m/s)", for a burn's message.
std::string axis_side_note(const char* name, const AxisSide& side);

/// The frame of a one-conjunction method plan: the method's Pc before the burn (failed when it
/// did not converge), not_needed within max_pc, else `burn(out)`; an exception from the
/// method is a failed plan that names it (bad input is checked before, by the caller).
template <class BurnStep>
PcMethodBurn planned_on_method(const AvoidanceProblem& problem, const Conjunction& conjunction, PcMethod method,
                               double t_before_tca_s, const PcMethodManoeuvreOptions& options, PcMethodBurn out,
                               BurnStep&& burn) {
  try {
    if (!method_pc_before(problem, conjunction, method, t_before_tca_s, options, out))
      return failed_pc_method_burn(out, t_before_tca_s,
                                   std::string(pc_method_name(method)) + " did not converge before the burn");
    if (out.pc_before <= problem.requirement().max_pc)
      return unburnt_pc_method_burn(
          problem, out, t_before_tca_s,
          std::string(pc_method_name(method)) + " Pc " + format_shortest(out.pc_before) + " is within max_pc already");
    return burn(out);
  } catch (const std::exception& e) {
    return failed_pc_method_burn(out, t_before_tca_s,
                                 std::string(pc_method_name(method)) + " planning failed: " + e.what());
  }
}

}  // namespace cavoid::detail
