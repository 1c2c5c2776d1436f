#pragma once
/// @file utc_time.hpp
/// CCSDS UTC dates (the CDM's TCA) as seconds on one time line, for differences between
/// the TCAs of several conjunctions.

#include <string_view>

namespace cavoid {

/// Seconds from 2000-01-01T00:00:00 UTC to `text`, a CCSDS date YYYY-MM-DDThh:mm:ss[.d...][Z]
/// or YYYY-DDDThh:mm:ss[.d...][Z] (day of year). Leap seconds are not counted (every day has
/// 86400 s), so a difference across a leap second is 1 s short. Throws cavoid::invalid_argument
/// naming the text when it is not such a date.
double utc_seconds_since_2000(std::string_view text);

}  // namespace cavoid
