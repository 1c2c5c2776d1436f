#include "cavoid/numerics/cvode_integrator.hpp"

#include <catch2/catch.hpp>

#include "cavoid/core/errors.hpp"

using namespace cavoid;

namespace {
void oscillator(double, const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> ydot) {
  ydot(0) = y(1);
  ydot(1) = -y(0);
}
}  // namespace

TEST_CASE("CVODE integrates a harmonic oscillator to its tolerance - forwards and backwards", "[cvode]") {
  Eigen::VectorXd y0(2);
  y0 << 1.0, 0.0;
  CvodeIntegrator integrator(oscillator, y0, 0.0);
  integrator.advance_to(10.0);
  CHECK(integrator.time() == 10.0);
  // rtol 1e-12 per step, ~2 periods: global error a few 1e-11.
  CHECK(std::abs(integrator.state()(0) - std::cos(10.0)) < 1e-9);
  CHECK(std::abs(integrator.state()(1) + std::sin(10.0)) < 1e-9);
  CHECK(integrator.steps() > 0);
  CHECK(integrator.rhs_evaluations() >= integrator.steps());
  integrator.reinitialise(0.0, y0);
  integrator.advance_to(-3.0);
  CHECK(std::abs(integrator.state()(0) - std::cos(3.0)) < 1e-9);
}

TEST_CASE("CVODE failures surface as exceptions with CVODE's flag", "[cvode][errors]") {
  Eigen::VectorXd y0(2);
  y0 << 1.0, 0.0;
  CvodeIntegrator failing([](double, const Eigen::Ref<const Eigen::VectorXd>&,
                             Eigen::Ref<Eigen::VectorXd>) { throw std::runtime_error("boom"); },
                          y0, 0.0);
  CHECK_THROWS_WITH(failing.advance_to(1.0), Catch::Matchers::Contains("CV_RHSFUNC_FAIL"));
  CvodeOptions few_steps;
  few_steps.max_steps = 5;
  CvodeIntegrator limited(oscillator, y0, 0.0, few_steps);
  CHECK_THROWS_WITH(limited.advance_to(1000.0), Catch::Matchers::Contains("CV_TOO_MUCH_WORK"));
}

TEST_CASE("CVODE wrapper rejects bad input", "[cvode][errors]") {
  Eigen::VectorXd y0(2);
  y0 << 1.0, std::nan("");
  CHECK_THROWS_AS(CvodeIntegrator(oscillator, y0, 0.0), cavoid::invalid_argument);
  CvodeOptions bad;
  bad.relative_tolerance = 0.0;
  CHECK_THROWS_WITH(CvodeIntegrator(oscillator, Eigen::VectorXd::Ones(2), 0.0, bad),
                    Catch::Matchers::Contains("relative_tolerance = 0"));
}
