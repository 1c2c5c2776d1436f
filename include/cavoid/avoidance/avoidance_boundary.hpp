#pragma once
/// @file avoidance_boundary.hpp
/// The boundary of the violating set S = {m : v(m) > 0} of one conjunction
/// (avoidance_problem.hpp), built once per problem and owned by it: the one boundary root
/// find of every planner (ExactAvoidancePlanner, MultiConjunctionPlanner, the joint
/// restitution search).
///
/// S is star-shaped about 0 (log-concave and centrally symmetric, its maximum at 0), so in
/// whitened coordinates w = L^-1 m (L L^T the encounter-plane covariance for the Pc
/// requirement, L = I for the miss requirement) its boundary is w = rho(alpha) (cos alpha,
/// sin alpha) with rho the unique root of v(L rho u(alpha)) = -margin along each ray, and
/// rho(alpha + pi) = rho(alpha). Points land at v = -margin (Pc = max_pc e^-margin), so the
/// rounding of a burn that reaches them never leaves the requirement violated.
///
/// The table: rho and rho' (by implicit differentiation) at `points` angles over [0, pi)
/// (mirrored to [pi, 2 pi)), and their cubic-Hermite interpolant; radius() is the exact root
/// at any angle from a guess.

#include <string>
#include <vector>

#include "cavoid/core/eigen_types.hpp"

namespace cavoid {

class AvoidanceProblem;

/// Settings of the boundary table.
struct AvoidanceBoundaryOptions {
  /// Boundary angles over [0, pi) (mirrored to [pi, 2 pi)). 96 resolves boundaries whose
  /// whitened radius varies by 1e3 around the curve (checked against 4x in the tests); the
  /// several-conjunction grid's resolution rests on it.
  int points = 96;
  /// Boundary points land at v = -margin (Pc = max_pc e^-margin).
  double margin = 1e-12;

  /// Throws cavoid::invalid_argument: points must be >= 8, margin finite and >= 0.
  void validate() const;
};

class AvoidanceBoundary {
 public:
  AvoidanceBoundary() = default;
  /// The table of `problem` (called by its constructor). Never throws for a failed root find:
  /// failure() then says where, and the table is incomplete.
  AvoidanceBoundary(const AvoidanceProblem& problem, const AvoidanceBoundaryOptions& options);

  const AvoidanceBoundaryOptions& options() const { return options_; }
  double margin() const { return options_.margin; }
  /// True when S is empty (v(0) + margin <= 0: Pc can never exceed the threshold); no table.
  bool empty() const { return empty_; }
  /// Why the table is incomplete (empty when it is complete or S is empty).
  const std::string& failure() const { return failure_; }
  bool complete() const { return !empty_ && failure_.empty(); }

  /// L: m = L w.
  const Matrix2d& whitening() const { return whitening_; }
  /// rho at the table's angles pi j / points, j = 0 .. points - 1 (NaN past a failure).
  const std::vector<double>& radii() const { return rho_; }
  /// The table's boundary points over [0, 2 pi) in the encounter plane [m] (empty unless complete).
  const std::vector<Vector2d>& points_m() const { return points_m_; }

  /// The boundary point at angle alpha and whitened radius rho [m].
  Vector2d point(double alpha, double rho) const;
  /// rho(alpha) from the cubic-Hermite interpolant of the table (complete tables only).
  double radius_interpolated(double alpha) const;
  /// rho(alpha) from the table's linear interpolant: a guess for radius().
  double radius_guess(double alpha) const;
  /// The exact rho(alpha): v(L rho u(alpha)) = -margin to 1e-14 relative in rho, from `guess`
  /// (whitened radius; <= 0 for none): Newton from the guess, else a bracket grown by doubling
  /// and safeguarded Newton. NaN on failure. The one boundary root find; the margin keeps its
  /// points at v <= 0 despite the rounding of v.
  double radius(const AvoidanceProblem& problem, double alpha, double guess) const;
  /// d rho / d alpha at (alpha, rho) by implicit differentiation of v(L rho u) = -margin.
  double radius_slope(const AvoidanceProblem& problem, double alpha, double rho) const;

 private:
  AvoidanceBoundaryOptions options_;
  bool by_pc_ = true;
  bool empty_ = true;
  double min_miss_m_ = 0.0;
  std::string failure_;
  Matrix2d whitening_ = Matrix2d::Identity();
  std::vector<double> rho_, drho_;
  std::vector<Vector2d> points_m_;
};

}  // namespace cavoid
