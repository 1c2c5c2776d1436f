#pragma once
// The steps shared by the burns sized on Nc2D / Nc3D (pc_method_manoeuvre.cpp, the free
// direction; pc_method_constraints.cpp, a fixed axis, an execution error, the trigger and the
// blackouts): the counted Pc of the method, and the plans that are no burn or a failure.
// Private to src/avoidance.
#include <string>

#include "cavoid/avoidance/execution_error.hpp"
#include "cavoid/avoidance/pc_method_manoeuvre.hpp"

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

}  // namespace cavoid::detail
