#include "cavoid/conjunction/cdm.hpp"

#include <catch2/catch.hpp>
#include <filesystem>
#include <string>
#include <vector>

#include "cavoid/core/errors.hpp"

using namespace cavoid;
namespace fs = std::filesystem;

namespace {

std::vector<fs::path> shared_cdm_files() {
  std::vector<fs::path> files;
  const fs::path root(CAVOID_SHARED_CDM_DIR);
  if (!fs::is_directory(root)) return files;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.is_regular_file() && e.path().extension() == ".cdm") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

TEST_CASE("every CDM in the shared data reads", "[cdm]") {
  const auto files = shared_cdm_files();
  if (files.empty()) {
    WARN("no CDMs in " << CAVOID_SHARED_CDM_DIR << ": skipped");
    return;
  }
  CHECK(files.size() == 22);
  for (const auto& f : files) {
    INFO(f.string());
    const Cdm cdm = read_cdm_file(f.string());
    const Conjunction c = conjunction_from_cdm(cdm);
    for (const auto& w : c.warnings) UNSCOPED_INFO(w);
    CHECK(c.ref_frame == "EME2000");
    const double miss = (c.object2.r_m - c.object1.r_m).norm();
    CHECK(miss == Approx(*cdm.miss_distance_m).margin(0.5));
  }
}
