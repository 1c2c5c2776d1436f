#include "cavoid/io/csv_writer.hpp"

#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cavoid/core/errors.hpp"
#include "output_file.hpp"

using namespace cavoid;
namespace fs = std::filesystem;

TEST_CASE("numbers are printed shortest-round-trip", "[csv]") {
  for (double v : {0.1, 1.0 / 3.0, 6.02214076e23, -2.2250738585072014e-308, 259200.0})
    CHECK(std::stod(format_shortest(v)) == v);
  CHECK(format_shortest(0.1) == "0.1");
  CHECK(format_shortest(std::numeric_limits<double>::infinity()) == "inf");
}

TEST_CASE("fields are separated and quoted where needed", "[csv]") {
  std::ostringstream out;
  CsvWriter csv(out);
  csv.field("a").field(1.5).empty().field(7LL).field("x,\"y\"");
  csv.end_row();
  CHECK(out.str() == "a,1.5,,7,\"x,\"\"y\"\"\"\n");
}

TEST_CASE("an output file appears only when committed", "[csv]") {
  const fs::path dir = fs::temp_directory_path() / "cavoid-csv-test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path target = dir / "out.csv";
  {
    AtomicOutputFile file(target.string());
    file.stream() << "partial\n";
  }  // destroyed without commit, as when an exception unwinds
  CHECK_FALSE(fs::exists(target));
  CHECK(fs::is_empty(dir));
  {
    AtomicOutputFile file(target.string());
    file.stream() << "complete\n";
    file.commit();
  }
  std::ifstream in(target);
  std::string line;
  std::getline(in, line);
  CHECK(line == "complete");
  CHECK_THROWS_AS(AtomicOutputFile((dir / "no-such-dir" / "x.csv").string()), cavoid::io_error);
  fs::remove_all(dir);
}
