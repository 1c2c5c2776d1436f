#include "cavoid/csv_writer.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

namespace cavoid {

std::string format_shortest(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  if (ec != std::errc()) throw std::runtime_error("cannot format a double");
  return std::string(buffer, end);
}

void CsvWriter::separator() {
  if (row_started_) out_ << ',';
  row_started_ = true;
}

CsvWriter& CsvWriter::field(double value) {
  separator();
  out_ << format_shortest(value);
  return *this;
}

CsvWriter& CsvWriter::field(long long value) {
  separator();
  out_ << value;
  return *this;
}

CsvWriter& CsvWriter::field(const std::string& text) {
  separator();
  if (text.find_first_of(",\"\n") == std::string::npos) {
    out_ << text;
  } else {
    out_ << '"';
    for (char c : text) out_ << (c == '"' ? "\"\"" : std::string(1, c));
    out_ << '"';
  }
  return *this;
}

CsvWriter& CsvWriter::empty() {
  separator();
  return *this;
}

void CsvWriter::end_row() {
  out_ << '\n';
  row_started_ = false;
}

AtomicOutputFile::AtomicOutputFile(std::string path) : path_(std::move(path)) {
  if (path_ == "-") return;
  temporary_path_ = path_ + ".tmp." + std::to_string(::getpid());
  file_.open(temporary_path_, std::ios::out | std::ios::trunc);
  if (!file_) throw std::runtime_error("cannot open '" + temporary_path_ + "' for writing (output '" + path_ + "')");
}

AtomicOutputFile::~AtomicOutputFile() {
  if (path_ != "-" && !committed_) {
    file_.close();
    std::remove(temporary_path_.c_str());
  }
}

std::ostream& AtomicOutputFile::stream() { return path_ == "-" ? static_cast<std::ostream&>(buffer_) : file_; }

void AtomicOutputFile::commit() {
  if (path_ == "-") {
    std::cout << buffer_.str();
    std::cout.flush();
    if (!std::cout) throw std::runtime_error("error while writing to standard output");
    committed_ = true;
    return;
  }
  file_.close();
  if (!file_) throw std::runtime_error("error while writing '" + temporary_path_ + "'");
  if (std::rename(temporary_path_.c_str(), path_.c_str()) != 0)
    throw std::runtime_error("cannot rename '" + temporary_path_ + "' to '" + path_ + "'");
  committed_ = true;
}

}  // namespace cavoid
