#pragma once
/// @file several_conjunctions.hpp
/// Several conjunctions of one manoeuvring object on one time line: the problems and TCA
/// offsets a MultiConjunctionPlanner needs, from the conjunctions themselves (e.g. several
/// CDMs of one primary against different secondaries).

#include <string>
#include <vector>

#include "cavoid/avoidance/avoidance_problem.hpp"
#include "cavoid/avoidance/dynamics.hpp"
#include "cavoid/conjunction/conjunction.hpp"

namespace cavoid {

/// Largest span between the TCAs of conjunctions planned with one burn [s]: 10 days. The
/// CW burn-to-TCA lever holds for lead times of hours to a few days (docs/conjunction.md,
/// section 3), and screening issues CDMs for conjunctions up to 7 days ahead; TCAs 1000 years
/// apart were accepted before this limit.
inline constexpr double several_conjunctions_max_tca_span_s = 10.0 * 86400.0;

struct SeveralConjunctions {
  /// One problem per conjunction, in the order given.
  std::vector<AvoidanceProblem> problems;
  /// TCA_i - earliest TCA [s] (>= 0, one of them 0), from the conjunctions' tca_utc strings
  /// on one UTC time line (utc_seconds_since_2000, no leap seconds).
  std::vector<double> tca_offsets_s;
  /// E.g. that the manoeuvring object has no designator, so sameness could not be checked.
  std::vector<std::string> warnings;
};

/// The problems of `conjunctions` (hbr_m[i] for conjunction i) for a burn of
/// `manoeuvring_object` (1 or 2), and their TCA offsets. Throws cavoid::invalid_argument,
/// naming the conjunction by its `source` (else its position): an empty list, mismatched
/// sizes, a TCA that does not parse, a bad problem (AvoidanceProblem), or a manoeuvring
/// object whose designator differs between conjunctions (the burn must be of one object;
/// with empty designators its OBJECT_NAME is compared, and with neither it is refused), or
/// TCAs more than several_conjunctions_max_tca_span_s apart.
SeveralConjunctions several_conjunctions(const std::vector<Conjunction>& conjunctions, const std::vector<double>& hbr_m,
                                         const AvoidanceRequirement& requirement, int manoeuvring_object);

/// The same with each problem's linear map from `dynamics` (dynamics.hpp), each from its own
/// CDM's TCA state (the manoeuvring object's states in the CDMs are not assumed to lie on one
/// trajectory), for burns up to t_max_before_first_tca_s before the earliest TCA (conjunction
/// i's model then covers t_max + offset_i). Dynamics::cw gives the problems above exactly.
SeveralConjunctions several_conjunctions(const std::vector<Conjunction>& conjunctions, const std::vector<double>& hbr_m,
                                         const AvoidanceRequirement& requirement, int manoeuvring_object,
                                         Dynamics dynamics, double t_max_before_first_tca_s);

}  // namespace cavoid
