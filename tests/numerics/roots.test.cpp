#include "cavoid/numerics/roots.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "cavoid/numerics/minimise_1d.hpp"

using namespace cavoid;

namespace {
/// Four ulps of the root: the finders' default relative tolerance.
constexpr double root_tolerance = RootTolerance::four_ulps;
const double sqrt2 = std::sqrt(2.0);
}  // namespace

TEST_CASE("bracketed root finders find sqrt 2 to four ulps", "[numerics][roots]") {
  auto f = [](double x) { return x * x - 2.0; };
  auto fd = [](double x) { return std::pair<double, double>{x * x - 2.0, 2.0 * x}; };
  for (const RootResult& r : {bisect(f, 0.0, 3.0), illinois(f, 3.0, 0.0), safeguarded_newton(fd, 0.0, 3.0, 3.0)}) {
    INFO("status " << root_status_name(r.status) << ", x = " << r.x << ", iterations " << r.iterations);
    CHECK(r.converged());
    CHECK_THAT(r.x, Catch::Matchers::WithinRel(sqrt2, 2 * root_tolerance));
  }
  CHECK(safeguarded_newton(fd, 0.0, 3.0, 3.0).iterations < bisect(f, 0.0, 3.0).iterations);
  CHECK(illinois(f, 0.0, 3.0).iterations < bisect(f, 0.0, 3.0).iterations);
}

TEST_CASE("root finders report, not hide, an unbracketed or non-finite problem", "[numerics][roots]") {
  auto f = [](double x) { return x * x + 1.0; };
  CHECK(bisect(f, -1.0, 1.0).status == RootStatus::not_bracketed);
  CHECK(illinois(f, -1.0, 1.0).status == RootStatus::not_bracketed);
  auto pole = [](double x) { return x == 0.5 ? NAN : x - 0.5; };
  CHECK(bisect(pole, 0.0, 1.0).status == RootStatus::non_finite);
  RootTolerance short_budget;
  short_budget.max_iterations = 3;
  CHECK(bisect([](double x) { return x - 0.3; }, 0.0, 1.0, short_budget).status == RootStatus::max_iterations);
}

TEST_CASE("Newton falls back to bisection where its step leaves the bracket", "[numerics][roots]") {
  // atan has a root at 0 where Newton from |x| > 1.39 diverges.
  auto fd = [](double x) { return std::pair<double, double>{std::atan(x), 1.0 / (1.0 + x * x)}; };
  RootTolerance tol;
  tol.absolute_x = 1e-300;
  const auto r = safeguarded_newton(fd, -10.0, 20.0, 20.0, tol);
  CHECK(r.converged());
  CHECK(std::abs(r.x) < 1e-15);
}

TEST_CASE("golden section finds a smooth minimum to sqrt(eps)", "[numerics][minimise]") {
  const auto r = golden_section_minimise([](double x) { return (x - 1.3) * (x - 1.3) + 2.0; }, 0.0, 5.0);
  CHECK(r.converged());
  CHECK_THAT(r.x, Catch::Matchers::WithinRel(1.3, 4 * MinimiseTolerance::sqrt_eps));
  CHECK(golden_section_minimise([](double) { return NAN; }, 0.0, 1.0).status == MinimiseStatus::non_finite);
}
