#include "cavoid/electrostatic/coulomb.hpp"

#include <catch2/catch.hpp>

#include "electrostatic/matchers.hpp"
#include "tolerances.hpp"

using namespace cavoid;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("Eq. (6): mu_I = -0.01 m^3/s^2 is Q_I = 27.81 uC^2 for two 50 kg craft", "[coulomb][paper]") {
  const ChargedPair pair{50, 50};
  const double q_uc2 = pair.charge_product_from_mu(-0.01) * 1e12;
  constexpr double printed_abs_uc2 = 0.005;  // the paper prints 27.81: half a unit of the last digit
  CHECK_THAT(q_uc2, WithinAbs(27.81, printed_abs_uc2));
  CHECK_THAT(pair.mu_from_charge_product(pair.charge_product_from_mu(-0.01)), WithinRel(-0.01, test::closed_form_rel));
}

TEST_CASE("the Debye factor is 1 without plasma and decays with distance", "[coulomb]") {
  CHECK(debye_factor(7.0, constants::no_shielding) == 1.0);
  CHECK(debye_factor(0.0, 50.0) == 1.0);
  CHECK_THAT(debye_factor(50.0, 50.0), WithinRel(2.0 * std::exp(-1.0), test::closed_form_rel));
  CHECK(debye_factor(7.0, 50.0) < 1.0);
}

TEST_CASE("relative acceleration equals the difference of the inertial accelerations (Eqs. 4-5)", "[coulomb]") {
  const ChargedPair pair{40, 70};
  const double q = 3e-11;  // C^2, repulsive
  Eigen::Matrix<double, 12, 1> state;
  state << 1, 2, 3, -4, 5, 0.5, 0, 0, 0, 0, 0, 0;
  for (double debye : {constants::no_shielding, 50.0, 5.0}) {
    const auto d = charged_two_body_derivative<double>(state, q, pair, debye);
    const Vector3d relative = d.segment<3>(9) - d.segment<3>(6);
    const Vector3d r = state.segment<3>(3) - state.segment<3>(0);
    const Vector3d expected = charged_relative_acceleration<double>(r, pair.mu_from_charge_product(q), debye);
    INFO("lambda_d = " << debye << ": |a_rel - a| = " << (relative - expected).norm());
    CHECK((relative - expected).norm() <= test::closed_form_rel * expected.norm());
    // Like charges repel: craft 2 is pushed along r.
    CHECK(relative.dot(r) > 0.0);
    // Momentum: m1 a1 + m2 a2 = 0.
    CHECK((pair.m1_kg * d.segment<3>(6) + pair.m2_kg * d.segment<3>(9)).norm() <=
          test::closed_form_rel * pair.m1_kg * d.segment<3>(6).norm());
  }
}

TEST_CASE("sphere potential and equal charge split", "[coulomb]") {
  const double q = equal_split_charge_c(27.81e-12);
  CHECK_THAT(q * q, WithinRel(27.81e-12, test::closed_form_rel));
  CHECK_THAT(sphere_potential_v(q, 1.0), WithinRel(8.99e9 * q, test::closed_form_rel));
  CHECK_THROWS_MATCHES(sphere_potential_v(q, 0.0), cavoid::invalid_argument, test::MessageContains("radius_m = 0"));
  CHECK_THROWS_AS(ChargedPair({-1, 50}).validate(), cavoid::invalid_argument);
}

TEST_CASE("Eq. (6) neither overflows nor underflows for extreme masses", "[coulomb][errors]") {
  // (m1 + m2) / (m1 m2) once overflowed to nan for 1e300 kg craft.
  const ChargedPair heavy{1e300, 1e300};
  const double q = heavy.charge_product_from_mu(-0.01);
  INFO("Q = " << q);
  CHECK(std::isfinite(q));
  CHECK_THAT(q, WithinRel(0.01 * 0.5e300 / 8.99e9, test::closed_form_rel));
  CHECK_THAT(heavy.mu_from_charge_product(q), WithinRel(-0.01, test::closed_form_rel));
  // A factor outside double range is refused, naming the inputs.
  CHECK_THROWS_MATCHES((ChargedPair{1e-300, 50}.validate()), cavoid::invalid_argument,
                       test::MessageContains("m1_kg = 1e-300"));
}

TEST_CASE("tiny Debye lengths screen the force completely, never read as no shielding", "[coulomb][debye]") {
  // For lambda_d <= 1e-16 m the shielding term once underflowed or cancelled.
  for (double lambda : {1e-17, 1e-100, 1e-310}) {
    INFO("lambda_d = " << lambda);
    CHECK(debye_factor(7.0, lambda) == 0.0);  // not NaN ((1 + inf) * 0) nor 1
    CHECK(debye_factor_minus_one(7.0, lambda) == -1.0);
    CHECK(charged_relative_acceleration<double>(Vector3d(7, 0, 0), -0.01, lambda).norm() == 0.0);
  }
  // The two forms of factor - 1 agree where both are accurate (x = r / lambda around 1).
  for (double x : {0.5, 0.999, 1.0, 1.001, 3.0}) {
    INFO("x = " << x);
    CHECK_THAT(debye_factor_minus_one(x, 1.0), WithinRel(debye_factor(x, 1.0) - 1.0, 1e-14));
  }
  CHECK(debye_factor_minus_one(7.0, constants::no_shielding) == 0.0);
}
