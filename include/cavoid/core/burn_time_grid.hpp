#pragma once
/// @file burn_time_grid.hpp
/// The one grid of burn times of every sweep.

#include <cmath>
#include <cstddef>
#include <string>

#include "cavoid/core/burn_window.hpp"
#include "cavoid/core/constants.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/core/format.hpp"

namespace cavoid {

/// The burn times of every sweep (cavoid-sweep, cavoid-cdm plan and tradespace, the library's
/// sweeps): from window.t_max_before_tca_s (the earliest burn) down to t_min_before_tca_s in
/// steps of step_s, and t_min always last, so both ends of the window are on the grid; the
/// last step is shorter when step_s does not divide the window. A time within 1e-12 step_s
/// of t_min counts as t_min (a step dividing the window exactly ends on t_min, not on a
/// rounding of it beside t_min). A fixed window is one time.
class BurnTimeGrid {
 public:
  /// Throws cavoid::invalid_argument, before any work: a bad window or step_s (finite, > 0),
  /// a step too small to separate burn times near t_max in double precision (8 ulps), or more
  /// than constants::max_rows times. Messages name window and step_s (the API's names).
  BurnTimeGrid(const BurnWindow& window, double step_s) : window_(window), step_s_(step_s) {
    window.validate("window");
    detail::require_positive("step_s [s]", step_s);
    const double from = window.t_max_before_tca_s;
    if (!window.is_fixed() && step_s < 8.0 * 2.220446049250313e-16 * from)
      throw invalid_argument("step_s = " + format_shortest(step_s) +
                             " s is too small to separate burn times near t_max_before_tca_s = " + format_shortest(from) +
                             " s in double precision (consecutive times would be equal)");
    const double n = count(window, step_s);
    if (!(n <= static_cast<double>(constants::max_rows)))
      throw invalid_argument("step_s = " + format_shortest(step_s) + " s over the window (" + format_shortest(from) +
                             " s to " + format_shortest(window.t_min_before_tca_s) + " s) implies " +
                             format_shortest(n) + " burn times, more than the limit of " +
                             std::to_string(constants::max_rows) + " rows");
    size_ = static_cast<std::size_t>(n);
  }

  /// The number of times the grid of a valid window and step has (exact below 2^53; no
  /// limit applied): for the limit checks of the CLIs, which count several grids.
  static double count(const BurnWindow& window, double step_s) {
    if (window.is_fixed()) return 1.0;
    const double steps = std::floor(window.length_s() / step_s);
    if (!(steps < 9.0e15)) return steps + 2.0;
    // Times from - i step strictly above t_min (by more than 1e-12 step), then t_min.
    auto above_end = [&](double i) {
      return window.t_max_before_tca_s - i * step_s - window.t_min_before_tca_s > 1e-12 * step_s;
    };
    double above = steps + 1.0;
    while (above > 0.0 && !above_end(above - 1.0)) above -= 1.0;
    while (above_end(above)) above += 1.0;
    return above + 1.0;
  }

  const BurnWindow& window() const { return window_; }
  double step_s() const { return step_s_; }
  /// Number of burn times (>= 1).
  std::size_t size() const { return size_; }
  /// Burn time k [s before TCA]: k = 0 is t_max (the earliest burn), k = size() - 1 is t_min.
  double time_s(std::size_t k) const {
    return k + 1 < size_ ? window_.t_max_before_tca_s - static_cast<double>(k) * step_s_ : window_.t_min_before_tca_s;
  }
  /// Calls at(t) for every time, the earliest first.
  template <class At>
  void for_each(At&& at) const {
    for (std::size_t k = 0; k < size_; ++k) at(time_s(k));
  }

 private:
  BurnWindow window_;
  double step_s_;
  std::size_t size_ = 1;
};

}  // namespace cavoid
