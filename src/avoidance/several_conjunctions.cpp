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
  std::vector<double> tca_s;
  for (std::size_t i = 0; i < n; ++i) {
    try {
      tca_s.push_back(utc_seconds_since_2000(conjunctions[i].tca_utc));
    } catch (const invalid_argument& e) {
      throw invalid_argument(name_of(conjunctions[i], i) + ": TCA: " + e.what());
    }
  }
  // The same manoeuvring object in every conjunction (by its OBJECT_DESIGNATOR).
  const auto designator = [&](const Conjunction& c) {
    return manoeuvring_object == 1 ? c.object1.designator : c.object2.designator;
  };
  for (std::size_t i = 1; i < n; ++i)
    if (designator(conjunctions[i]) != designator(conjunctions[0]))
      throw invalid_argument("several conjunctions need the same manoeuvring object (manoeuvring_object " +
                             std::to_string(manoeuvring_object) + ") in all: " + name_of(conjunctions[0], 0) +
                             " has OBJECT_DESIGNATOR '" + designator(conjunctions[0]) + "' but " +
                             name_of(conjunctions[i], i) + " has '" + designator(conjunctions[i]) + "'");
  if (designator(conjunctions[0]).empty())
    out.warnings.emplace_back(
        "the manoeuvring object has no OBJECT_DESIGNATOR: cannot check that the conjunctions are of the same object");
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

}  // namespace cavoid
