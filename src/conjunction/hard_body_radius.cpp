// Choice of the combined hard-body radius; see hard_body_radius.hpp.
#include "cavoid/conjunction/hard_body_radius.hpp"

#include "cavoid/core/errors.hpp"

namespace cavoid {

HardBodyRadius resolve_hard_body_radius(const Conjunction& c, std::optional<double> user_hbr_m) {
  const std::string where = c.source.empty() ? std::string("conjunction") : c.source;
  HardBodyRadius out;
  if (user_hbr_m) {
    detail::require_positive("hard-body radius hbr_m [m]", *user_hbr_m);
    out.hbr_m = *user_hbr_m;
    out.source = "user";
    return out;
  }
  if (c.object1.hbr_m || c.object2.hbr_m) {
    double sum = 0.0;
    for (const auto* o : {&c.object1, &c.object2}) {
      const int which = o == &c.object1 ? 1 : 2;
      if (o->hbr_m) {
        detail::require_non_negative((where + ": OBJECT" + std::to_string(which) + " HBR [m]").c_str(), *o->hbr_m);
        sum += *o->hbr_m;
      } else {
        out.warnings.push_back(where + ": OBJECT" + std::to_string(which) + " has no HBR; counted as 0 m");
      }
    }
    if (!(sum > 0.0)) detail::throw_invalid(where + ": sum of the objects' HBR [m]", sum, "must be > 0");
    out.hbr_m = sum;
    out.source = "cdm";
    return out;
  }
  if (c.hbr_comment_m) {
    detail::require_positive((where + ": COMMENT HBR [m]").c_str(), *c.hbr_comment_m);
    out.hbr_m = *c.hbr_comment_m;
    out.source = "comment";
    return out;
  }
  throw invalid_argument(where +
                         ": no hard-body radius: the message has no HBR keyword and no `COMMENT HBR` line; "
                         "give one (hbr_m)");
}

}  // namespace cavoid
