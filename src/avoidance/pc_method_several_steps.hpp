#pragma once
// The steps shared by the several-conjunction burns sized on Nc2D / Nc3D (pc_method_several.cpp,
// the 2-D plan's direction; pc_method_several_constraints.cpp, the trigger, blackouts, a fixed
// axis and an execution error): F(dv) of pc_method_several.hpp, the per-conjunction outcomes,
// the failed plan, the input checks and the search along the 2-D direction. Private to
// src/avoidance.
#include <string>
#include <vector>

#include "cavoid/avoidance/execution_error.hpp"
#include "cavoid/avoidance/pc_method_several.hpp"

namespace cavoid::detail {

/// F(dv) of pc_method_several.hpp: each conjunction's method Pc after dv (into pc[i]; with
/// the execution error `error` when not none: pc_after_burn_with_error, each conjunction at
/// its own lead t + offset_i under its own problem's map), then the largest or the aggregate;
/// `ok` whether every method converged. Counts one evaluation per conjunction.
class SeveralMethodPc {
 public:
  SeveralMethodPc(const MultiConjunctionPlanner& planner, const std::vector<Conjunction>& conjunctions,
                  const std::vector<PcMethod>& methods, double t, bool aggregate,
                  const PcMethodManoeuvreOptions& options, int* evaluations, const ExecutionError& error = {})
      : planner_(planner),
        conjunctions_(conjunctions),
        methods_(methods),
        t_(t),
        aggregate_(aggregate),
        options_(options),
        evaluations_(evaluations),
        error_(error),
        pc(conjunctions.size(), 0.0) {}

  double operator()(const Vector3d& dv_rtn_mps);

  bool ok = false;

 private:
  const MultiConjunctionPlanner& planner_;
  const std::vector<Conjunction>& conjunctions_;
  const std::vector<PcMethod>& methods_;
  double t_;
  bool aggregate_;
  const PcMethodManoeuvreOptions& options_;
  int* evaluations_;
  ExecutionError error_;

 public:
  std::vector<double> pc;
};

/// The burn's per-conjunction outcomes at dv: the 2-D miss, log Pc and violation, and the
/// method Pc before / after (pc_before, pc_after).
void set_several_outcomes(const MultiConjunctionPlanner& planner, double t, const Vector3d& dv,
                          const std::vector<double>& pc_before, const std::vector<double>& pc_after,
                          MultiAvoidanceBurn& b);

/// `out` failed at t with `why` (no burn: dv = 0, no outcomes).
PcMethodSeveralBurn failed_several_burn(PcMethodSeveralBurn out, double t, const std::string& why);

/// Throws cavoid::invalid_argument for mismatched sizes, a bad method / requirement pair or
/// options, or a burn time outside a problem's range.
void check_several_inputs(const MultiConjunctionPlanner& planner, const std::vector<Conjunction>& conjunctions,
                          const std::vector<PcMethod>& methods, double t, const PcMethodManoeuvreOptions& options);

/// The largest escape margin of the planner's problems [m/s]: the searches' upper end.
double largest_escape_margin(const MultiConjunctionPlanner& planner);

/// The search along the 2-D plan's direction (pc_method_several.hpp) for F(0) > max_pc, f.pc
/// holding the Pc_i before the burn: the burn (uncertified) or failed.
PcMethodSeveralBurn several_direction_burn(const MultiConjunctionPlanner& planner, SeveralMethodPc& f, double t,
                                           double max_pc, const PcMethodManoeuvreOptions& options,
                                           PcMethodSeveralBurn out);

}  // namespace cavoid::detail
