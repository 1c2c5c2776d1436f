// The appended columns of `cavoid-cdm pc`; see pc_methods_csv.hpp.
#include "cavoid/io/pc_methods_csv.hpp"

#include <cmath>

namespace cavoid {
namespace {
void optional_field(CsvWriter& csv, const std::optional<double>& v) {
  if (v && std::isfinite(*v)) {
    csv.field(*v);
  } else {
    csv.field(std::string());
  }
}
}  // namespace

void write_pc_methods_header(CsvWriter& csv, bool monte_carlo) {
  for (const char* c : {"pc_method", "pc_recommended", "nc2d", "nc3d", "usage_violations", "pc_max_dilution",
                        "dilution_scale_at_max", "diluted"})
    csv.field(std::string(c));
  if (monte_carlo)
    for (const char* c : {"pc_mc", "pc_mc_lo95", "pc_mc_hi95", "mc_hits", "mc_trials"}) csv.field(std::string(c));
}

void write_pc_methods_fields(CsvWriter& csv, const PcMethodsRow& row, bool monte_carlo) {
  csv.field(std::string(pc_method_name(row.recommendation.method))).field(row.recommendation.pc);
  optional_field(csv, row.nc2d);
  optional_field(csv, row.nc3d);
  csv.field(row.usage.flag_list());
  csv.field(row.dilution.pc_max).field(row.dilution.scale_at_max);
  csv.field(std::string(row.dilution.diluted ? "true" : "false"));
  if (monte_carlo && row.monte_carlo) {
    const PcMonteCarloResult& m = *row.monte_carlo;
    csv.field(m.pc).field(m.lower95).field(m.upper95);
    csv.field(static_cast<long long>(m.hits)).field(static_cast<long long>(m.trials));
  }
}

}  // namespace cavoid
