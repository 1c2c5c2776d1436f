#pragma once
/// @file csv_writer.hpp
/// Minimal CSV output: numbers printed shortest-round-trip, so no digit is lost.

#include <ostream>
#include <string>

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

/// Shortest decimal text that reads back as exactly `value` ("nan", "inf", "-inf" for non-finite).
std::string format_shortest(double value);

}  // namespace cavoid
