// Several conjunctions of one object on one time line; see several_conjunctions.hpp.
#include "cavoid/avoidance/several_conjunctions.hpp"

#include <algorithm>

#include "cavoid/conjunction/utc_time.hpp"
#include "cavoid/core/errors.hpp"

namespace cavoid {

namespace {

std::string name_of(const Conjunction& c, std::size_t i) {
  return c.source.empty() ? "conjunction " + std::to_string(i + 1) : c.source;
}

/// The TCA of every conjunction [s since J2000 UTC], an unparsable one refused by name.
std::vector<double> tca_seconds(const std::vector<Conjunction>& conjunctions) {
  std::vector<double> tca_s;
  for (std::size_t i = 0; i < conjunctions.size(); ++i) {
    try {
      tca_s.push_back(utc_seconds_since_2000(conjunctions[i].tca_utc));
    } catch (const invalid_argument& e) {
      throw invalid_argument(name_of(conjunctions[i], i) + ": TCA: " + e.what());
    }
  }
  return tca_s;
}

/// The same manoeuvring object in every conjunction: by its OBJECT_DESIGNATOR, or where that
/// is empty by its OBJECT_NAME; with neither, refused (without the check, different primaries with
/// empty designators were planned as one object). Adds a warning when matched by name.
void check_same_object(const std::vector<Conjunction>& conjunctions, int manoeuvring_object,
                       std::vector<std::string>& warnings) {
  const auto object = [&](const Conjunction& c) -> const ConjunctionObject& {
    return manoeuvring_object == 1 ? c.object1 : c.object2;
  };
  const bool by_designator = !object(conjunctions[0]).designator.empty();
  const auto identity = [&](const Conjunction& c) { return by_designator ? object(c).designator : object(c).name; };
  const char* key = by_designator ? "OBJECT_DESIGNATOR" : "OBJECT_NAME (OBJECT_DESIGNATOR is empty)";
  for (std::size_t i = 0; i < conjunctions.size(); ++i) {
    if (identity(conjunctions[i]).empty())
      throw invalid_argument("several conjunctions need the same manoeuvring object (manoeuvring_object " +
                             std::to_string(manoeuvring_object) + "): " + name_of(conjunctions[i], i) +
                             " gives it neither an OBJECT_DESIGNATOR nor an OBJECT_NAME" +
                             (by_designator ? " matching the others" : "") + ", so it cannot be checked");
    if (identity(conjunctions[i]) != identity(conjunctions[0]))
      throw invalid_argument("several conjunctions need the same manoeuvring object (manoeuvring_object " +
                             std::to_string(manoeuvring_object) + ") in all: " + name_of(conjunctions[0], 0) + " has " +
                             key + " '" + identity(conjunctions[0]).substr(0, 64) + "' but " +
                             name_of(conjunctions[i], i) + " has '" + identity(conjunctions[i]).substr(0, 64) + "'");
  }
  if (!by_designator)
    warnings.emplace_back(
        "the manoeuvring object has no OBJECT_DESIGNATOR: the conjunctions are matched by OBJECT_NAME");
}

/// TCAs within one span the CW model can bridge (several_conjunctions_max_tca_span_s).
void check_tca_span(const std::vector<Conjunction>& conjunctions, const std::vector<double>& tca_s) {
  const auto [lo, hi] = std::minmax_element(tca_s.begin(), tca_s.end());
  const auto i_lo = static_cast<std::size_t>(lo - tca_s.begin()), i_hi = static_cast<std::size_t>(hi - tca_s.begin());
  if (!(*hi - *lo <= several_conjunctions_max_tca_span_s))
    throw invalid_argument("several conjunctions: the TCAs of " + name_of(conjunctions[i_lo], i_lo) + " and " +
                           name_of(conjunctions[i_hi], i_hi) + " are " + detail::format_value((*hi - *lo) / 86400.0) +
                           " days apart, more than the 10-day span one burn is planned over");
}

}  // namespace

SeveralConjunctions several_conjunctions(const std::vector<Conjunction>& conjunctions, const std::vector<double>& hbr_m,
                                         const AvoidanceRequirement& requirement, int manoeuvring_object) {
  const std::size_t n = conjunctions.size();
  if (n == 0) throw invalid_argument("several conjunctions: none given");
  if (hbr_m.size() != n)
    throw invalid_argument("several conjunctions: " + std::to_string(n) + " conjunctions but " +
                           std::to_string(hbr_m.size()) + " hard-body radii");
  if (manoeuvring_object != 1 && manoeuvring_object != 2)
    detail::throw_invalid("manoeuvring_object", manoeuvring_object, "must be 1 or 2");
  SeveralConjunctions out;
  const std::vector<double> tca_s = tca_seconds(conjunctions);
  check_same_object(conjunctions, manoeuvring_object, out.warnings);
  check_tca_span(conjunctions, tca_s);
  const double first = *std::min_element(tca_s.begin(), tca_s.end());
  for (double t : tca_s) out.tca_offsets_s.push_back(t - first);
  out.problems.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    try {
      out.problems.emplace_back(conjunctions[i], hbr_m[i], requirement, manoeuvring_object);
    } catch (const invalid_argument& e) {
      throw invalid_argument(name_of(conjunctions[i], i) + ": " + e.what());
    }
  }
  return out;
}

SeveralConjunctions several_conjunctions(const std::vector<Conjunction>& conjunctions, const std::vector<double>& hbr_m,
                                         const AvoidanceRequirement& requirement, int manoeuvring_object,
                                         Dynamics dynamics, double t_max) {
  SeveralConjunctions out = several_conjunctions(conjunctions, hbr_m, requirement, manoeuvring_object);
  if (dynamics == Dynamics::cw) return out;
  detail::require_positive("t_max_before_first_tca_s", t_max);
  for (std::size_t i = 0; i < out.problems.size(); ++i) {
    try {
      out.problems[i] = AvoidanceProblem(
          conjunctions[i], hbr_m[i], requirement, manoeuvring_object,
          make_transition_model(dynamics, conjunctions[i], manoeuvring_object, t_max + out.tca_offsets_s[i]));
    } catch (const invalid_argument& e) {
      throw invalid_argument(name_of(conjunctions[i], i) + ": " + e.what());
    }
  }
  return out;
}

}  // namespace cavoid
