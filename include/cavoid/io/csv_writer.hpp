#pragma once
/// @file csv_writer.hpp
/// Minimal CSV output: numbers printed shortest-round-trip, so no digit is lost.

#include <ostream>
#include <string>

#include "cavoid/core/format.hpp"

namespace cavoid {

class CsvWriter {
 public:
  explicit CsvWriter(std::ostream& out) : out_(out) {}
  CsvWriter& field(double value);
  CsvWriter& field(long long value);
  CsvWriter& field(const std::string& text);
  /// An empty cell (a quantity that does not apply to this row).
  CsvWriter& empty();
  void end_row();

 private:
  void separator();
  std::ostream& out_;
  bool row_started_ = false;
};

}  // namespace cavoid
