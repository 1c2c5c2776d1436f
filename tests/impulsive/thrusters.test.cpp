#include "cavoid/impulsive/thrusters.hpp"

#include <catch2/catch.hpp>

#include "tolerances.hpp"

using namespace cavoid;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
/// I_sp x 9.81 in double against the decimal product: rounding of one multiplication.
constexpr double eq2_rounding_rel = 1e-12;
/// Table 2 prints the MEMS exhaust velocity as 110 m/s for 11.2 s x 9.81 = 109.872 m/s.
constexpr double mems_printed_110_rel = 2e-3;
/// The 0.00034 g quoted for Electric at 3000 s is ours (docs), rounded to 2 digits.
constexpr double electric_at_max_isp_abs_g = 0.000005;

/// Memo Table 3: propellant [g] for dv = 0.01 m/s and m_f = 1000 g (Eq. 9), as printed.
struct Table3Row {
  const char* thruster;
  double printed_g;
  double half_last_digit_g;  // the printed precision
};
const Table3Row table3[] = {
    {"electric", 0.002, 0.0005},         {"bipropellant", 0.0022, 0.00005}, {"solid", 0.0034, 0.00005},
    {"monopropellant", 0.0043, 0.00005}, {"cold-gas", 0.014, 0.0005},       {"mems", 0.091, 0.0005},
};
double table3_propellant_g(double exhaust_velocity_mps) {
  return 1e3 * propellant_from_final_mass_kg(0.01, exhaust_velocity_mps, 1.0);
}
}  // namespace

TEST_CASE("Table 2 exhaust velocities follow from Eq. (2) with g0 = 9.81", "[thrusters]") {
  CHECK_THAT(find_thruster("cold-gas").exhaust_velocity_min_mps(), WithinRel(441.45, eq2_rounding_rel));
  CHECK_THAT(find_thruster("cold-gas").exhaust_velocity_max_mps(), WithinRel(716.13, eq2_rounding_rel));
  CHECK_THAT(find_thruster("electric").exhaust_velocity_max_mps(), WithinRel(29430.0, eq2_rounding_rel));
  CHECK_THAT(find_thruster("mems").exhaust_velocity_max_mps(), WithinRel(110.0, mems_printed_110_rel));
}

TEST_CASE("Table 3 is reproduced at each thruster's maximum I_sp - except Electric", "[thrusters][paper]") {
  for (const auto& row : table3) {
    const Thruster& t = find_thruster(row.thruster);
    const double at_max_isp = table3_propellant_g(t.exhaust_velocity_max_mps());
    INFO(row.thruster << ": printed " << row.printed_g << " g, at max I_sp " << at_max_isp << " g");
    if (std::string(row.thruster) == "electric") {
      // The memo's 0.002 g is the *minimum* I_sp (500 s): at 3000 s it is 0.00034 g.
      CHECK_THAT(at_max_isp, WithinAbs(0.00034, electric_at_max_isp_abs_g));
      CHECK_THAT(table3_propellant_g(t.exhaust_velocity_min_mps()), WithinAbs(row.printed_g, row.half_last_digit_g));
    } else {
      CHECK_THAT(at_max_isp, WithinAbs(row.printed_g, row.half_last_digit_g));
    }
  }
}

TEST_CASE("unknown thrusters are rejected with the list of known ones", "[thrusters][errors]") {
  CHECK_THROWS_WITH(find_thruster("warp"),
                    Catch::Matchers::Contains("'warp'") && Catch::Matchers::Contains("cold-gas"));
  CHECK(thruster_catalogue().size() == 6);
}
