#pragma once
/// @file direction_search.hpp
/// The direction search of the execution-error planners (execution_error_planner.hpp, step 2):
/// a cost f(u) over unit burn directions u (RTN at the burn; f(u) the ray's first crossing, the
/// burn's |dv|) minimised over the 2-sphere by NLopt BOBYQA in the exponential-map chart of
/// each seed direction; the best local minimum over the seeds is kept. Shared by the one-FILE
/// planner (ExecutionErrorPlanner) and the several-conjunction one
/// (several_execution_error.hpp). Not a certificate: a multistart local search.

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "cavoid/core/eigen_types.hpp"

namespace cavoid {

struct ExecutionErrorOptions;

/// The seeds: the direction of `no_error_dv` and its opposite (when given and nonzero), then
/// `random_starts` directions uniform on the sphere (std::mt19937_64 seeded with `seed`,
/// 53-bit uniforms); `fallback` alone when that leaves none.
std::vector<Vector3d> direction_seeds(const std::optional<Vector3d>& no_error_dv, int random_starts, std::uint64_t seed,
                                      const Vector3d& fallback);

struct DirectionSearchResult {
  Vector3d u = Vector3d::UnitX();  ///< best direction found
  double s = 0.0;                  ///< its cost f(u)
};

/// min f over the sphere from each seed (BOBYQA in the seed's chart, |x| components <= pi/2,
/// the options' direction tolerance, cost tolerance and evaluation budget): the first
/// `close_seeds` seeds start with a 0.02 rad step (they are near the minimum), the others with
/// 0.3 rad. A local run that throws keeps its start's value.
DirectionSearchResult minimise_over_directions(const std::function<double(const Vector3d&)>& cost,
                                               const std::vector<Vector3d>& seeds, std::size_t close_seeds,
                                               const ExecutionErrorOptions& options);

}  // namespace cavoid
