#include "cavoid/impulsive/propellant.hpp"

#include <catch2/catch.hpp>

#include "tolerances.hpp"

using namespace cavoid;

namespace {
/// expm1 keeps the full relative precision: a few ulps of the result.
constexpr double expm1_rel = 1e-15;
/// The mass of the rocket-equation checks [kg] (any positive value).
constexpr double final_mass_kg = 123.0;
}  // namespace

TEST_CASE("the two forms of the rocket equation agree: m_0 = m_f + m_p (Eq. 8)", "[propellant]") {
  for (double dv : {1e-6, 0.01, 1.0, 100.0, 3000.0}) {
    for (double ve : {110.0, 2982.24, 29430.0}) {
      const double m_f = final_mass_kg;
      const double m_p = propellant_from_final_mass_kg(dv, ve, m_f);
      CHECK_THAT(propellant_from_initial_mass_kg(dv, ve, m_f + m_p), test::IsClose(m_p, test::closed_form_rel));
      // Eq. (7): dv = v_e ln(m_0 / m_f)
      CHECK_THAT(ve * std::log1p(m_p / m_f), test::IsClose(dv, test::closed_form_rel));
    }
  }
}

TEST_CASE("tiny impulses keep every digit (expm1)", "[propellant]") {
  // m_p ~ m dv / v_e for dv << v_e; the naive exp(x) - 1 would lose ~10 digits here.
  const double m_p = propellant_from_initial_mass_kg(1e-6, 3000.0, 1.0);
  // Two terms of the series of 1 - exp(-x), x = dv / v_e: the next term, x^3 / 6 ~ 6e-33, is below 1 ulp.
  CHECK_THAT(m_p, Catch::Matchers::WithinRel(1e-6 / 3000.0 * (1 - 0.5e-6 / 3000.0), expm1_rel));
}

TEST_CASE("the rocket equation rejects bad input", "[propellant][errors]") {
  using Catch::Matchers::Contains;
  CHECK_THROWS_WITH(propellant_from_final_mass_kg(-1, 300, 1), Contains("dv_mps = -1"));
  CHECK_THROWS_WITH(propellant_from_final_mass_kg(1, 0, 1), Contains("exhaust_velocity_mps = 0"));
  CHECK_THROWS_WITH(propellant_from_initial_mass_kg(1, 300, std::nan("")), Contains("initial_mass_kg = nan"));
}
