// The exact least burn along a fixed thrust axis; see fixed_axis_burn.hpp.
#include "cavoid/avoidance/fixed_axis_burn.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

#include "cavoid/core/errors.hpp"

namespace cavoid {

Vector3d normalised_thrust_axis(const Vector3d& axis) {
  // norm() over- or underflows for components beyond ~1e154 or below ~1e-154: stableNorm()
  // (scaled) there, norm() elsewhere (so that ordinary axes keep their bits).
  const double n = axis.norm();
  const double length = std::isfinite(n) && n > 0.0 ? n : axis.stableNorm();
  if (!axis.allFinite() || !(length > 0.0) || !std::isfinite(length))
    throw invalid_argument("thrust axis (" + format_shortest(axis(0)) + ", " + format_shortest(axis(1)) + ", " +
                           format_shortest(axis(2)) + ") is invalid: must be finite and not zero");
  return axis / length;
}

Vector3d parse_thrust_axis(const std::string& text) {
  if (text == "radial") return Vector3d::UnitX();
  if (text == "intrack") return Vector3d::UnitY();
  if (text == "crosstrack") return Vector3d::UnitZ();
  Vector3d v;
  std::size_t pos = 0;
  for (int i = 0; i < 3; ++i) {
    const std::size_t end = i < 2 ? text.find(',', pos) : text.size();
    const std::string part = end == std::string::npos ? std::string() : text.substr(pos, end - pos);
    std::size_t used = 0;
    double x = 0.0;
    bool ok = !part.empty() && part.find_first_of("xXpPnNiI") == std::string::npos;  // no hex, nan, inf
    if (ok) {
      try {
        x = std::stod(part, &used);
      } catch (const std::exception&) {
        ok = false;
      }
    }
    if (!ok || used != part.size() || (i == 2 && text.find(',', pos) != std::string::npos))
      throw invalid_argument("thrust axis '" + text +
                             "' is invalid: must be radial, intrack, crosstrack or three decimal numbers R,T,N");
    v(i) = x;
    pos = end + 1;
  }
  if (!v.allFinite() || v.isZero(0.0))
    throw invalid_argument("thrust axis '" + text + "' is invalid: the vector must be finite and not zero");
  return normalised_thrust_axis(v);
}

AvoidanceBurn unburnt_avoidance_burn(const AvoidanceProblem& problem, double t) {
  AvoidanceBurn b;
  b.status = PlanStatus::not_needed;
  b.t_before_tca_s = t;
  b.miss_after_m = problem.miss_before_m();
  const Pc2dResult pc = problem.pc(b.miss_after_m);
  b.pc_after = pc.pc;
  b.log_pc_after = pc.log_pc;
  b.violation_after = problem.violation(b.miss_after_m);
  b.message = "the requirement already holds: no burn";
  return b;
}

FixedAxisPlanner::FixedAxisPlanner(const AvoidanceProblem& problem, const Vector3d& axis,
                                   const FixedAxisOptions& options)
    : FixedAxisPlanner(std::make_shared<const AvoidanceProblem>(problem), axis, options) {}

FixedAxisPlanner::FixedAxisPlanner(std::shared_ptr<const AvoidanceProblem> problem, const Vector3d& axis,
                                   const FixedAxisOptions& options)
    : problem_(std::move(problem)), axis_(normalised_thrust_axis(axis)), options_(options) {
  if (!problem_) throw invalid_argument("FixedAxisPlanner: problem is null");
  if (options_.max_doublings < 1 || options_.max_doublings > 1000)
    detail::throw_invalid("FixedAxisOptions::max_doublings", options_.max_doublings, "must be in 1..1000");
}

namespace {

/// The ends s_plus > 0 > s_minus of {s : v(m0 + s a) > 0} along the axis (a = A axis, the miss
/// per m/s along it), bracketed from the encounter's length scale [m] (the miss, the
/// covariance's size and the HBR) over |a|: the s that moves the miss by that much.
std::pair<RootResult, RootResult> violating_interval_ends(const AvoidanceProblem& p, const Vector2d& m0,
                                                          const Vector2d& a, double v0,
                                                          const FixedAxisOptions& options) {
  const Matrix2d& cov = p.geometry().covariance_m2;
  const double scale_m = std::max({m0.norm(), std::sqrt(std::abs(cov.trace())), 1.0});
  const double s0 = scale_m / a.norm();
  const auto g = [&](double s) { return p.violation(m0 + s * a); };
  const RootResult plus = detail::line_boundary(g, v0, +1, s0, options.root, options.max_doublings);
  const RootResult minus = detail::line_boundary(g, v0, -1, s0, options.root, options.max_doublings);
  return {plus, minus};
}

/// The burn at the nearer converged end: dv, miss, Pc, violation, status and message. Exact
/// when both ends were found (the nearer is the minimum); with one only, the other side was not
/// bracketed within 2^max_doublings of the scale: the minimum if that side's end is farther,
/// which is all that can be said (uncertified).
void burn_at_nearer_end(FixedAxisBurn& out, const AvoidanceProblem& p, const Vector3d& axis, const Vector2d& m0,
                        const Vector2d& a, const RootResult& plus, const RootResult& minus) {
  const bool take_plus = plus.converged() && (!minus.converged() || plus.x <= -minus.x);
  out.s_mps = take_plus ? plus.x : minus.x;
  out.dv_rtn_mps = (out.s_mps * axis).array() + 0.0;  // + 0: no -0 components in the output
  out.dv_norm_mps = std::abs(out.s_mps);
  out.miss_after_m = m0 + out.s_mps * a;
  const Pc2dResult pc = p.pc(out.miss_after_m);
  out.pc_after = pc.pc;
  out.log_pc_after = pc.log_pc;
  out.violation_after = p.violation(out.miss_after_m);
  out.status = plus.converged() && minus.converged() ? PlanStatus::ok : PlanStatus::uncertified;
  std::ostringstream msg;
  msg << "fixed axis: the nearer end of the violating interval (" << format_shortest(out.s_minus_mps) << ", "
      << format_shortest(out.s_plus_mps) << ") m/s along the axis";
  if (out.status != PlanStatus::ok) msg << "; one end was not bracketed";
  out.message = msg.str();
}

/// The physical limit of every planner (exact_avoidance.cpp): a burn at or beyond the escape
/// margin of the reference orbit may leave Earth orbit, far outside the linear model.
FixedAxisBurn beyond_escape_margin(double t, double dv_norm_mps, const AvoidanceProblem& p) {
  FixedAxisBurn out;
  out.t_before_tca_s = t;
  out.status = PlanStatus::failed;
  std::ostringstream why;
  why << "the burn along the thrust axis needs dv = " << dv_norm_mps << " m/s, at or beyond the escape margin "
      << p.escape_margin_mps() << " m/s of the orbit ((sqrt 2 - 1) n a): no burn within the model meets the "
      << "requirement at this time (burn earlier, or check the HBR and requirement)";
  out.message = why.str();
  return out;
}

}  // namespace

FixedAxisBurn FixedAxisPlanner::plan_at(double t) const {
  const AvoidanceProblem& p = *problem_;
  const Matrix23d a_full = p.miss_from_impulse(t);  // validates t
  FixedAxisBurn out;
  out.t_before_tca_s = t;
  const Vector2d m0 = p.miss_before_m();
  try {
    const double v0 = p.violation(m0);
    if (!(v0 > 0.0)) {
      static_cast<AvoidanceBurn&>(out) = unburnt_avoidance_burn(p, t);
      out.s_minus_mps = out.s_plus_mps = std::numeric_limits<double>::quiet_NaN();
      return out;
    }
    const Vector2d a = a_full * axis_;
    const double a_scale = Eigen::JacobiSVD<Matrix23d>(a_full).singularValues()(0);
    if (!(a.norm() > options_.null_axis_fraction * a_scale)) {
      out.status = PlanStatus::failed;
      out.message =
          "a burn along the thrust axis does not move the encounter-plane miss at this burn time "
          "(the axis is in the null space of the linear map)";
      return out;
    }
    const auto [plus, minus] = violating_interval_ends(p, m0, a, v0, options_);
    out.s_plus_mps = plus.converged() ? plus.x : std::numeric_limits<double>::quiet_NaN();
    out.s_minus_mps = minus.converged() ? minus.x : std::numeric_limits<double>::quiet_NaN();
    if (!plus.converged() && !minus.converged()) {
      out.status = PlanStatus::failed;
      out.message = std::string("no end of the violating interval along the axis was found (") +
                    root_status_name(plus.status) + ", " + root_status_name(minus.status) + ")";
      return out;
    }
    burn_at_nearer_end(out, p, axis_, m0, a, plus, minus);
    if (!(out.dv_norm_mps < p.escape_margin_mps())) return beyond_escape_margin(t, out.dv_norm_mps, p);
  } catch (const convergence_error& e) {
    out = FixedAxisBurn{};
    out.t_before_tca_s = t;
    out.status = PlanStatus::failed;
    out.message = e.what();
  }
  return out;
}

}  // namespace cavoid
