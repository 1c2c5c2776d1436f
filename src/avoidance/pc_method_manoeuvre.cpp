// A Pc-sized burn under Nc2D / Nc3D; see pc_method_manoeuvre.hpp.
#include "cavoid/avoidance/pc_method_manoeuvre.hpp"

#include <Eigen/SVD>
#include <cmath>
#include <exception>
#include <limits>
#include <vector>

#include "cavoid/conjunction/encounter_geometry.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/core/format.hpp"
#include "pc_method_steps.hpp"

namespace cavoid {

void states_after_burn(const AvoidanceProblem& problem, const Conjunction& conjunction, double t_before_tca_s,
                       const Vector3d& dv_rtn_mps, Vector6d& x1, Vector6d& x2) {
  x1 = inertial_state(conjunction.object1);
  x2 = inertial_state(conjunction.object2);
  problem.check_burn_time(t_before_tca_s);
  const bool first = problem.manoeuvring_object() == 1;
  const ConjunctionObject& k = first ? conjunction.object1 : conjunction.object2;
  const Matrix3d m = rtn_to_inertial(k.r_m, k.v_mps);
  const LinearTransitionModel& model = problem.model();
  const Vector3d dr = m * (model.position_from_impulse(t_before_tca_s) * dv_rtn_mps);
  const Vector3d dvel = m * (model.velocity_from_impulse(t_before_tca_s) * dv_rtn_mps);
  Vector6d& x = first ? x1 : x2;
  x.head<3>() += dr;
  x.tail<3>() += dvel;
}

double pc_after_burn(const AvoidanceProblem& problem, const Conjunction& conjunction, PcMethod method,
                     double t_before_tca_s, const Vector3d& dv_rtn_mps, const PcMethodManoeuvreOptions& options,
                     bool* converged) {
  if (method == PcMethod::pc2d) {
    const Vector2d miss = problem.miss_before_m() + problem.miss_from_impulse(t_before_tca_s) * dv_rtn_mps;
    const Pc2dResult r = problem.pc(miss);
    if (converged) *converged = r.converged;
    return r.pc;
  }
  Vector6d x1, x2;
  states_after_burn(problem, conjunction, t_before_tca_s, dv_rtn_mps, x1, x2);
  return method_pc_of_states(method, x1, covariance_rtn_to_inertial(conjunction.object1), x2,
                             covariance_rtn_to_inertial(conjunction.object2), problem.pc_kernel().hbr_m(), options,
                             converged);
}

double method_pc_of_states(PcMethod method, const Vector6d& x1, const Matrix6d& p1, const Vector6d& x2,
                           const Matrix6d& p2, double hbr_m, const PcMethodManoeuvreOptions& options, bool* converged) {
  if (method == PcMethod::nc2d) {
    const Nc2dResult r = nc2d(x1, p1, x2, p2, hbr_m, options.nc2d);
    if (converged) *converged = r.converged();
    return r.nc;
  }
  if (method != PcMethod::nc3d) throw invalid_argument("method_pc_of_states: the method must be nc2d or nc3d");
  const Nc3dResult r = nc3d(x1, p1, x2, p2, hbr_m, options.nc3d);
  if (converged) *converged = r.converged();
  return r.nc;
}

namespace {

/// A direction of dv and the first scale tried along it [m/s].
struct Candidate {
  Vector3d dir;
  double start = 0.0;
};

/// The 2-D optimum's direction (when the 2-D planner plans a burn) and +- the right singular
/// vector of the largest singular value of the miss map A(t), the sign that increases the miss
/// along the present miss first (pc_method_manoeuvre.hpp).
std::vector<Candidate> candidate_directions(const AvoidanceProblem& problem, const AvoidanceBurn& burn_2d,
                                            double t_before_tca_s, const PcMethodManoeuvreOptions& options) {
  std::vector<Candidate> candidates;
  if (burn_2d.status != PlanStatus::failed && burn_2d.dv_norm_mps > 0.0)
    candidates.push_back({burn_2d.dv_rtn_mps / burn_2d.dv_norm_mps, burn_2d.dv_norm_mps});
  const Matrix23d a = problem.miss_from_impulse(t_before_tca_s);
  Eigen::JacobiSVD<Matrix23d> svd(a, Eigen::ComputeFullV);
  const Vector3d top = svd.matrixV().col(0);
  const double along = problem.miss_before_m().dot(a * top);
  const Vector3d d = along >= 0.0 ? top : Vector3d(-top);
  const double s0 = candidates.empty() ? options.initial_scale_mps : candidates.front().start;
  candidates.push_back({d, s0});
  candidates.push_back({-d, s0});
  return candidates;
}

/// The cheapest feasible scale so far, its dv, and the method's Pc just below it.
struct ScaleSearch {
  double best = std::numeric_limits<double>::infinity();
  Vector3d best_dv = Vector3d::Zero();
  double pc_below = 0.0;
};

/// Along one candidate: the least scale s with a converged Pc(s dir) <= max_pc, by growth to
/// the first feasible scale (or, once a burn is found, only if feasible at the best scale so
/// far), then bisection to scale_tolerance; kept in `search` when cheaper.
void search_candidate(detail::MethodPc& pc_of, const Candidate& c, double max_pc, double escape, double pc_before,
                      const PcMethodManoeuvreOptions& options, ScaleSearch& search) {
  double lo = 0.0, hi = c.start, pc_lo = pc_before;
  bool feasible = false;
  if (std::isfinite(search.best)) {
    hi = search.best;
    const double p = pc_of(hi * c.dir);
    feasible = pc_of.ok && p <= max_pc;
  } else {
    for (int k = 0; k < options.max_growth_steps && hi < escape; ++k) {
      const double p = pc_of(hi * c.dir);
      if (pc_of.ok && p <= max_pc) {
        feasible = true;
        break;
      }
      lo = hi, pc_lo = p;
      hi *= options.growth;
    }
  }
  if (!feasible) return;
  while (hi - lo > options.scale_tolerance * hi) {
    const double mid = 0.5 * (lo + hi);
    const double p = pc_of(mid * c.dir);
    if (pc_of.ok && p <= max_pc)
      hi = mid;
    else
      lo = mid, pc_lo = p;
  }
  if (hi < search.best) search.best = hi, search.best_dv = hi * c.dir, search.pc_below = pc_lo;
}

}  // namespace

namespace detail {

PcMethodBurn free_direction_pc_method_burn(const AvoidanceProblem& problem, const Conjunction& conjunction,
                                           double t_before_tca_s, const PcMethodManoeuvreOptions& options,
                                           PcMethodBurn out) {
  const PcMethod method = out.method;
  const double max_pc = problem.requirement().max_pc;
  const AvoidanceBurn burn_2d = ExactAvoidancePlanner(problem, options.exact).plan_at(t_before_tca_s);
  MethodPc pc_of(problem, conjunction, method, t_before_tca_s, options, &out.evaluations);
  const std::vector<Candidate> candidates = candidate_directions(problem, burn_2d, t_before_tca_s, options);
  const double escape = problem.escape_margin_mps();
  ScaleSearch search;
  for (const Candidate& c : candidates) search_candidate(pc_of, c, max_pc, escape, out.pc_before, options, search);
  if (!std::isfinite(search.best))
    return failed_pc_method_burn(out, t_before_tca_s,
                                 "no burn below the escape margin " + format_shortest(escape) + " m/s brings " +
                                     pc_method_name(method) + " to max_pc " + format_shortest(max_pc) +
                                     " along the candidate directions");
  out.pc_after = pc_of(search.best_dv);
  const std::string refused =
      refused_pc_after(method, out.pc_after, pc_of.ok, max_pc, search.pc_below, search.best, options);
  if (!refused.empty()) return failed_pc_method_burn(out, t_before_tca_s, refused);
  set_found_burn(problem, t_before_tca_s, search.best_dv,
                 std::string(pc_method_name(method)) + " burn by a 1-D search along " +
                     std::to_string(candidates.size()) +
                     " directions (the 2-D optimum's and +- the miss map's strongest): " +
                     "feasible, re-evaluated; not a certified minimum",
                 out.burn);
  return out;
}

}  // namespace detail

PcMethodBurn plan_pc_method_burn(const AvoidanceProblem& problem, const Conjunction& conjunction, PcMethod method,
                                 double t_before_tca_s, const PcMethodManoeuvreOptions& options) {
  detail::check_pc_method_inputs(problem, method, options);
  PcMethodBurn out;
  out.method = method;
  if (method == PcMethod::pc2d) {
    out.burn = ExactAvoidancePlanner(problem, options.exact).plan_at(t_before_tca_s);
    out.pc_before = problem.pc(problem.miss_before_m()).pc;
    out.pc_after = out.burn.pc_after;
    return out;
  }
  problem.check_burn_time(t_before_tca_s);  // bad input throws (not a failed plan)
  return detail::planned_on_method(problem, conjunction, method, t_before_tca_s, options, out, [&](PcMethodBurn& o) {
    return detail::free_direction_pc_method_burn(problem, conjunction, t_before_tca_s, options, o);
  });
}

}  // namespace cavoid
