// Covariance dilution of the 2-D Pc; see pc_dilution.hpp.
#include "cavoid/conjunction/pc_dilution.hpp"

#include <cmath>
#include <vector>

#include "cavoid/conjunction/encounter_geometry.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/numerics/minimise_1d.hpp"

namespace cavoid {

PcDilution pc_dilution(const Vector2d& miss_m, const Matrix2d& covariance_m2, double hbr_m,
                       const PcDilutionOptions& options) {
  if (!(options.scale_min > 0.0 && options.scale_min < 1.0))
    detail::throw_invalid("dilution scale_min", options.scale_min, "must be in (0, 1)");
  if (!(options.scale_max > 1.0 && std::isfinite(options.scale_max)))
    detail::throw_invalid("dilution scale_max", options.scale_max, "must be finite and > 1");
  auto log_pc = [&](double log_scale) { return pc_2d(miss_m, std::exp(log_scale) * covariance_m2, hbr_m).log_pc; };
  PcDilution out;
  out.pc_at_one = pc_2d(miss_m, covariance_m2, hbr_m).pc;
  const double lo = std::log(options.scale_min), hi = std::log(options.scale_max);
  const int n = static_cast<int>(std::ceil((hi - lo) / std::log(10.0) * 20.0));
  std::vector<double> grid(static_cast<std::size_t>(n) + 1);
  int best = 0;
  double best_value = -INFINITY;
  for (int i = 0; i <= n; ++i) {
    grid[static_cast<std::size_t>(i)] = lo + (hi - lo) * i / n;
    const double v = log_pc(grid[static_cast<std::size_t>(i)]);
    if (v > best_value) best_value = v, best = i;
  }
  out.at_range_end = best == 0 || best == n;
  double log_scale = grid[static_cast<std::size_t>(best)];
  if (!out.at_range_end) {
    MinimiseTolerance tol;
    tol.absolute_x = 1e-10;
    const MinimiseResult r =
        golden_section_minimise([&](double x) { return -log_pc(x); }, grid[static_cast<std::size_t>(best - 1)],
                                grid[static_cast<std::size_t>(best + 1)], tol);
    if (std::isfinite(r.f) && -r.f >= best_value) {
      log_scale = r.x;
      best_value = -r.f;
    }
  }
  out.scale_at_max = std::exp(log_scale);
  out.pc_max = std::exp(best_value);
  out.diluted = out.scale_at_max < 1.0;
  return out;
}

PcDilution pc_dilution(const Conjunction& conjunction, double hbr_m, const PcDilutionOptions& options) {
  const EncounterGeometry g = encounter_geometry(conjunction);
  return pc_dilution(g.miss_m, g.covariance_m2, hbr_m, options);
}

}  // namespace cavoid
