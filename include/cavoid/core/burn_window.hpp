#pragma once
/// @file burn_window.hpp
/// A window of burn times, measured in seconds BEFORE the time of closest approach (TCA).

#include <algorithm>
#include <cmath>
#include <string>

#include "cavoid/core/constants.hpp"
#include "cavoid/core/errors.hpp"

namespace cavoid {

/// Burn times t in [t_min_before_tca_s, t_max_before_tca_s] seconds before TCA, with
/// 0 < t_min <= t_max: t_min is the burn closest to TCA, t_max the earliest burn.
/// Equal ends mean a fixed burn time.
struct BurnWindow {
  double t_min_before_tca_s = 0.0;
  double t_max_before_tca_s = 0.0;

  /// A fixed burn time t [s before TCA].
  static BurnWindow at(double t_before_tca_s) { return {t_before_tca_s, t_before_tca_s}; }

  bool is_fixed() const { return t_min_before_tca_s == t_max_before_tca_s; }
  double length_s() const { return t_max_before_tca_s - t_min_before_tca_s; }
  bool contains(double t_before_tca_s) const {
    return t_before_tca_s >= t_min_before_tca_s && t_before_tca_s <= t_max_before_tca_s;
  }

  /// Throws cavoid::invalid_argument unless both ends are finite, > 0 and ordered. `what`
  /// names the window in the message (e.g. "burn window", "--from-h/--to-h").
  void validate(const std::string& what = "burn window") const {
    detail::require_positive((what + ": t_min_before_tca_s").c_str(), t_min_before_tca_s);
    detail::require_positive((what + ": t_max_before_tca_s").c_str(), t_max_before_tca_s);
    if (t_min_before_tca_s > t_max_before_tca_s)
      throw invalid_argument(what + " is empty: t_min_before_tca_s = " + detail::format_value(t_min_before_tca_s) +
                             " > t_max_before_tca_s = " + detail::format_value(t_max_before_tca_s));
  }
};

/// The burn-time grid of a best-time scan over a non-fixed window: count + 1 times from
/// t_min to t_max in equal steps of at most min(step_s, period_s / 32) (the cost varies on
/// the scale of an orbit).
struct BurnTimeScan {
  BurnWindow window;
  long count = 1;
  double time_s(long i) const {
    return window.t_min_before_tca_s + window.length_s() * static_cast<double>(i) / static_cast<double>(count);
  }
};

/// Throws cavoid::invalid_argument, before any work, when the scan would have more than 1e7
/// points (the sweeps' row limit), naming --step-s.
inline BurnTimeScan burn_time_scan(const BurnWindow& window, double step_s, double period_s) {
  const double h = std::min(step_s, period_s / 32.0);
  constexpr double max_grid_points = static_cast<double>(constants::max_rows);
  const double wanted = std::ceil(window.length_s() / h);
  if (!(wanted <= max_grid_points))
    throw invalid_argument("step_s = " + detail::format_value(step_s) + " s over a window of " +
                           detail::format_value(window.length_s()) + " s implies " + detail::format_value(wanted) +
                           " burn times to scan, more than the limit of " + std::to_string(constants::max_rows) + " rows");
  return {window, std::max(1L, static_cast<long>(wanted))};
}

}  // namespace cavoid
