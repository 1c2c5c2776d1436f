#pragma once
/// @file burn_window.hpp
/// A window of burn times, measured in seconds BEFORE the time of closest approach (TCA).

#include <string>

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

}  // namespace cavoid
