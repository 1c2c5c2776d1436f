// Covariance dilution of the 2-D Pc; see pc_dilution.hpp.
#include "cavoid/conjunction/pc_dilution.hpp"

#include <cmath>
#include <vector>

#include "cavoid/conjunction/encounter_geometry.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/numerics/minimise_1d.hpp"

namespace cavoid {

namespace {

/// Grid spacing. Pc(s) = integral over the disk of w(x) exp(-u - q(x) e^{-u} / 2), u = ln s, q the
/// Mahalanobis distance under C and w >= 0 independent of s; at any stationary point of ln Pc,
/// d^2 ln Pc / du^2 = -E[q e^{-u} / 2] + Var[q e^{-u} / 2] >= -1 (the expectation is 1 there), so
/// no maximum is narrower than the small-disk one (curvature -1). At 4 points per decade
/// (h = 0.576 in u) such a peak falls by at most h^2 / 8 = 0.041 in ln Pc between nodes: each
/// peak is a local maximum of the grid, and each is refined.
constexpr double grid_points_per_decade = 4.0;
/// The search's Pc evaluations: 1e-9 relative (pc_2d's default is 1e-12) is far below the
/// variation the search resolves; the maximum found is evaluated once more at the default.
constexpr double search_relative_tolerance = 1e-9;
/// Golden-section tolerance on u = ln s: at the peak ln Pc is flat to second order, so 1e-4 in u
/// places s to 1e-4 relative and Pc_max to (1e-4)^2 / 2 = 5e-9 relative; noise of 1e-9 in Pc
/// limits the location to ~sqrt(2e-9) = 4.5e-5 anyway.
constexpr double search_tolerance_log_scale = 1e-4;

struct Peak {
  double log_scale = 0.0;
  double log_pc = -INFINITY;
};

class LogPcOfScale {
 public:
  LogPcOfScale(const Vector2d& miss_m, const Matrix2d& covariance_m2, double hbr_m)
      : miss_(miss_m), covariance_(covariance_m2), hbr_(hbr_m) {
    search_.relative_tolerance = search_relative_tolerance;
  }
  double operator()(double log_scale) const {
    return pc_2d(miss_, std::exp(log_scale) * covariance_, hbr_, search_).log_pc;
  }
  double exact(double log_scale) const { return pc_2d(miss_, std::exp(log_scale) * covariance_, hbr_).log_pc; }

 private:
  Vector2d miss_;
  Matrix2d covariance_;
  double hbr_;
  Pc2dOptions search_;
};

std::vector<double> log_scale_grid(const PcDilutionOptions& options) {
  const double lo = std::log(options.scale_min), hi = std::log(options.scale_max);
  const int n = static_cast<int>(std::ceil((hi - lo) / std::log(10.0) * grid_points_per_decade));
  std::vector<double> grid(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) grid[static_cast<std::size_t>(i)] = lo + (hi - lo) * i / n;
  return grid;
}

/// The local maximum of the grid at interior node i, refined by golden section on its two
/// neighbouring intervals (the grid value when the search does not improve on it).
Peak refine(const LogPcOfScale& log_pc, const std::vector<double>& grid, const std::vector<double>& values,
            std::size_t i) {
  MinimiseTolerance tol;
  tol.absolute_x = search_tolerance_log_scale;
  const MinimiseResult r = golden_section_minimise([&](double u) { return -log_pc(u); }, grid[i - 1], grid[i + 1], tol);
  if (std::isfinite(r.f) && -r.f >= values[i]) return {r.x, -r.f};
  return {grid[i], values[i]};
}

}  // namespace

PcDilution pc_dilution(const Vector2d& miss_m, const Matrix2d& covariance_m2, double hbr_m,
                       const PcDilutionOptions& options) {
  if (!(options.scale_min > 0.0 && options.scale_min < 1.0))
    detail::throw_invalid("dilution scale_min", options.scale_min, "must be in (0, 1)");
  if (!(options.scale_max > 1.0 && std::isfinite(options.scale_max)))
    detail::throw_invalid("dilution scale_max", options.scale_max, "must be finite and > 1");
  const LogPcOfScale log_pc(miss_m, covariance_m2, hbr_m);
  PcDilution out;
  out.pc_at_one = pc_2d(miss_m, covariance_m2, hbr_m).pc;
  if (miss_m.norm() < hbr_m) {
    // The miss inside the disk: Pc(s) -> 1 as s -> 0, the supremum of any probability, so the
    // maximum over the range is at its small end (no search; the grid would spend most of its
    // time on the sharply peaked integrands of tiny covariances).
    out.at_range_end = true;
    out.scale_at_max = options.scale_min;
    out.pc_max = std::fmax(pc_2d(miss_m, options.scale_min * covariance_m2, hbr_m).pc, out.pc_at_one);
    out.diluted = true;
    return out;
  }
  const std::vector<double> grid = log_scale_grid(options);
  std::vector<double> values(grid.size());
  for (std::size_t i = 0; i < grid.size(); ++i) values[i] = log_pc(grid[i]);
  const std::size_t last = grid.size() - 1;
  // The ends count as maxima where the grid rises towards them; every interior local maximum is
  // refined (a second peak, if the disk's mixture of distances makes one, is not lost).
  Peak best;
  if (values[0] >= values[1]) best = {grid[0], values[0]};
  if (values[last] > best.log_pc && values[last] >= values[last - 1]) best = {grid[last], values[last]};
  out.at_range_end = std::isfinite(best.log_pc);
  for (std::size_t i = 1; i < last; ++i) {
    if (!(values[i] >= values[i - 1] && values[i] > values[i + 1])) continue;
    const Peak p = refine(log_pc, grid, values, i);
    if (p.log_pc > best.log_pc) best = p, out.at_range_end = false;
  }
  // The maximum at pc_2d's default accuracy; s = 1 (the Pc as given) where it is not below it.
  const double log_pc_max = std::isfinite(best.log_pc) ? log_pc.exact(best.log_scale) : -INFINITY;
  if (!(log_pc_max > std::log(out.pc_at_one))) {
    best = {0.0, std::log(out.pc_at_one)};
    out.at_range_end = false;
  }
  out.scale_at_max = std::exp(best.log_scale);
  out.pc_max = std::fmax(std::exp(log_pc_max), out.pc_at_one);
  out.diluted = out.scale_at_max < 1.0;
  return out;
}

PcDilution pc_dilution(const Conjunction& conjunction, double hbr_m, const PcDilutionOptions& options) {
  const EncounterGeometry g = encounter_geometry(conjunction);
  return pc_dilution(g.miss_m, g.covariance_m2, hbr_m, options);
}

}  // namespace cavoid
