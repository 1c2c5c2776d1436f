// The multistart direction search of the execution-error planners; see direction_search.hpp.
#include "cavoid/avoidance/direction_search.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <nlopt.hpp>
#include <random>

#include "cavoid/avoidance/execution_error_planner.hpp"
#include "cavoid/core/constants.hpp"

namespace cavoid {

namespace {

/// A uniform double in [0, 1) from the top 53 bits (the same on every standard library).
double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

/// Uniform on the unit sphere (Archimedes: z uniform in [-1, 1], longitude uniform).
Vector3d random_direction(std::mt19937_64& rng) {
  const double z = 2.0 * uniform(rng) - 1.0;
  const double phi = 2.0 * constants::pi * uniform(rng);
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  return Vector3d(r * std::cos(phi), r * std::sin(phi), z);
}

/// The exponential-map chart of the sphere at `seed`: x (2-D, rad) -> cos|x| seed + sin|x| x^.
struct SphereChart {
  Vector3d seed, e1, e2;
  explicit SphereChart(const Vector3d& u) : seed(u.normalized()) {
    const Vector3d helper = std::abs(seed(0)) < 0.9 ? Vector3d::UnitX() : Vector3d::UnitY();
    e1 = seed.cross(helper).normalized();
    e2 = seed.cross(e1);
  }
  Vector3d at(double x0, double x1) const {
    const double r = std::hypot(x0, x1);
    if (r == 0.0) return seed;
    const double sinc = std::sin(r) / r;
    return Vector3d(std::cos(r) * seed + sinc * (x0 * e1 + x1 * e2)).normalized();
  }
};

}  // namespace

std::vector<Vector3d> direction_seeds(const std::optional<Vector3d>& no_error_dv, int random_starts, std::uint64_t seed,
                                      const Vector3d& fallback) {
  std::vector<Vector3d> seeds;
  if (no_error_dv && no_error_dv->norm() > 0.0) {
    seeds.push_back(no_error_dv->normalized());
    seeds.push_back(-no_error_dv->normalized());
  }
  std::mt19937_64 rng(seed);
  for (int k = 0; k < random_starts; ++k) seeds.push_back(random_direction(rng));
  if (seeds.empty()) seeds.push_back(fallback);
  return seeds;
}

DirectionSearchResult minimise_over_directions(const std::function<double(const Vector3d&)>& cost,
                                               const std::vector<Vector3d>& seeds, std::size_t close_seeds,
                                               const ExecutionErrorOptions& options) {
  double best_s = std::numeric_limits<double>::infinity();
  Vector3d best_u = seeds.front();
  for (std::size_t k = 0; k < seeds.size(); ++k) {
    const SphereChart chart(seeds[k]);
    auto f = [&](const std::vector<double>& x) { return cost(chart.at(x[0], x[1])); };
    nlopt::opt opt(nlopt::LN_BOBYQA, 2);
    const double half = constants::pi / 2.0;
    opt.set_lower_bounds({-half, -half});
    opt.set_upper_bounds({half, half});
    opt.set_initial_step(k < close_seeds ? 0.02 : 0.3);  // the no-error optimum is close
    opt.set_xtol_abs(options.direction_tolerance_rad);
    opt.set_ftol_rel(options.cost_relative_tolerance);
    opt.set_maxeval(options.max_evaluations_per_start);
    using Fn = decltype(f);
    opt.set_min_objective(
        [](unsigned, const double* x, double*, void* data) {
          return (*static_cast<Fn*>(data))(std::vector<double>{x[0], x[1]});
        },
        &f);
    std::vector<double> x{0.0, 0.0};
    double value = f(x);
    try {
      opt.optimize(x, value);
    } catch (const nlopt::roundoff_limited&) {
      // The last point is kept: BOBYQA reached rounding in a flat valley.
    } catch (const std::exception&) {
      // A failed local run leaves its start's value: the other starts still count.
    }
    // BOBYQA returns its best point in x; re-evaluate to be sure the cost is that point's.
    const Vector3d u = chart.at(x[0], x[1]);
    const double s = cost(u);
    if (s < best_s) best_s = s, best_u = u;
  }
  return {best_u, best_s};
}

}  // namespace cavoid
