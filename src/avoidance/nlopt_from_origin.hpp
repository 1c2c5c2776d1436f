#pragma once
// Private to src/avoidance: the local refinements' common NLopt call (model_return.cpp,
// pc_restitution.cpp). NLopt is a private dependency, so this header is not installed.
#include <exception>
#include <nlopt.hpp>
#include <vector>

namespace cavoid::detail {

/// Minimises with `opt` (its objective set, in offsets from a start point) from z = 0 and
/// returns z; `total` is the same objective, evaluated at the start and where NLopt stops on an
/// exception (roundoff_limited and friends: NLopt keeps its best point in z). z = 0 when the
/// end point is not at least as good as the start.
template <class Total>
std::vector<double> minimise_from_origin(nlopt::opt& opt, const Total& total) {
  std::vector<double> z(opt.get_dimension(), 0.0);
  const double start = total(z.data());
  double f = start;
  try {
    opt.optimize(z, f);
  } catch (const std::exception&) {
    f = total(z.data());
  }
  if (!(f <= start)) z.assign(z.size(), 0.0);
  return z;
}

}  // namespace cavoid::detail
