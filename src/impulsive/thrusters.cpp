#include "cavoid/impulsive/thrusters.hpp"

#include "cavoid/core/errors.hpp"

namespace cavoid {

const std::vector<Thruster>& thruster_catalogue() {
  // Memo Table 2. MEMS has a single value, I_sp = 11.2 s (v_e = 110 m/s in the table,
  // 109.872 m/s with g_0 = 9.81).
  static const std::vector<Thruster> catalogue{
      {"cold-gas", "Cold Gas", 45.0, 73.0},
      {"solid", "Solid", 290.0, 304.0},
      {"mems", "MEMS", 11.2, 11.2},
      {"monopropellant", "Liquid Monopropellant", 200.0, 235.0},
      {"bipropellant", "Liquid Bipropellant", 274.0, 467.0},
      {"electric", "Electric", 500.0, 3000.0},
  };
  return catalogue;
}

std::string thruster_names() {
  std::string names;
  for (const auto& t : thruster_catalogue()) names += (names.empty() ? "" : ", ") + t.name;
  return names;
}

const Thruster& find_thruster(const std::string& name) {
  for (const auto& t : thruster_catalogue())
    if (t.name == name) return t;
  throw invalid_argument("unknown thruster '" + name + "'; known thrusters: " + thruster_names());
}

}  // namespace cavoid
