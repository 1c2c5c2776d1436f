#pragma once
/// @file output_file.hpp
/// An output that appears only when complete: a file is written to a temporary file beside
/// the target and renamed into place on commit() (removed if never committed); standard
/// output is buffered in memory and written on commit(), so a run that fails half-way
/// prints nothing.

#include <fstream>
#include <ostream>
#include <sstream>
#include <string>

namespace cavoid {

class AtomicOutputFile {
 public:
  /// `path` "-" means standard output (nothing to commit).
  explicit AtomicOutputFile(std::string path);
  ~AtomicOutputFile();
  AtomicOutputFile(const AtomicOutputFile&) = delete;
  AtomicOutputFile& operator=(const AtomicOutputFile&) = delete;

  std::ostream& stream();
  /// Renames the temporary file onto the target (or writes the buffer to standard
  /// output); throws std::runtime_error on any I/O failure.
  void commit();

 private:
  std::string path_;
  std::string temporary_path_;
  std::ofstream file_;
  std::ostringstream buffer_;  // for "-"
  bool committed_ = false;
};

}  // namespace cavoid
