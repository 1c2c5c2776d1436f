#include "cavoid/io/output_file.hpp"

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <stdexcept>

namespace cavoid {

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
