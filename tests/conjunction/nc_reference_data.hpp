#pragma once
// CARA's curvilinear collision expectations for the repository's 22 validation conjunctions,
// read at run time from data/cdm (repository data; see data/cdm/*/README.md):
//  * cara-pc/expected.csv: 11 real CDMs, HBR_m, Nc2D (Pc2D_Hall), Nc3D (Pc3D_Hall);
//  * alfano-2009/cara_pc3d_monte_carlo.csv: Alfano's cases 1-11 (12 has no CDM), HBR,
//    CARA_Pc3D and CARA's 1e8-trial Monte Carlo 95 % bounds.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace cavoid::test {

struct NcReferenceCase {
  std::string label;  ///< file name of the CDM
  std::string path;   ///< full path of the CDM
  double hbr_m = 0.0;
  double nc3d = 0.0;
  /// CARA's Nc2D (real CDMs only; NaN for the Alfano cases, which have none).
  double nc2d = 0.0;
  bool has_nc2d = false;
  /// CARA's Monte Carlo 95 % interval (Alfano cases only; 0 for the real CDMs).
  double mc_lo95 = 0.0, mc_hi95 = 0.0;
};

inline std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> cells;
  std::istringstream s(line);
  std::string c;
  while (std::getline(s, c, ',')) cells.push_back(c);
  return cells;
}

inline std::vector<NcReferenceCase> nc_reference_cases(const std::filesystem::path& data_dir) {
  std::vector<NcReferenceCase> out;
  {
    std::ifstream in(data_dir / "cara-pc" / "expected.csv");
    std::string line;
    std::getline(in, line);
    const auto header = split_csv_line(line);
    auto col = [&](const std::string& name) {
      for (std::size_t i = 0; i < header.size(); ++i)
        if (header[i] == name) return i;
      return header.size();
    };
    const std::size_t file = col("file"), hbr = col("HBR_m"), nc2 = col("Nc2D"), nc3 = col("Nc3D");
    while (std::getline(in, line)) {
      const auto cells = split_csv_line(line);
      if (cells.size() < header.size() - 1) continue;
      NcReferenceCase c;
      c.label = cells.at(file);
      c.path = (data_dir / "cara-pc" / c.label).string();
      c.hbr_m = std::stod(cells.at(hbr));
      c.nc2d = std::stod(cells.at(nc2));
      c.has_nc2d = true;
      c.nc3d = std::stod(cells.at(nc3));
      out.push_back(c);
    }
  }
  {
    std::ifstream in(data_dir / "alfano-2009" / "cara_pc3d_monte_carlo.csv");
    std::string line;
    std::getline(in, line);
    const auto header = split_csv_line(line);
    auto col = [&](const std::string& name) {
      for (std::size_t i = 0; i < header.size(); ++i)
        if (header[i] == name) return i;
      return header.size();
    };
    const std::size_t id = col("Case"), hbr = col("HBR"), nc3 = col("CARA_Pc3D");
    const std::size_t lo = col("CARA_PcMCLo95"), hi = col("CARA_PcMCHi95");
    while (std::getline(in, line)) {
      const auto cells = split_csv_line(line);
      if (cells.size() < header.size()) continue;
      const int k = std::stoi(cells.at(id));
      if (k > 11) continue;  // case 12 has no CDM in the repository
      NcReferenceCase c;
      char name[64];
      std::snprintf(name, sizeof name, "AlfanoTestCase%02d.cdm", k);
      c.label = name;
      c.path = (data_dir / "alfano-2009" / name).string();
      c.hbr_m = std::stod(cells.at(hbr));
      c.nc3d = std::stod(cells.at(nc3));
      c.mc_lo95 = std::stod(cells.at(lo));
      c.mc_hi95 = std::stod(cells.at(hi));
      out.push_back(c);
    }
  }
  return out;
}

}  // namespace cavoid::test
