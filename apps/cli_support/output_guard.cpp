// Refusing an output path that names one of the inputs; see output_guard.hpp.
#include "output_guard.hpp"

#include <sys/stat.h>

#include "cavoid/core/errors.hpp"

namespace cavoid {

void refuse_output_over_inputs(const std::string& out, const std::vector<std::string>& inputs,
                               const std::string& option) {
  if (out == "-") return;
  struct stat o {};
  if (::stat(out.c_str(), &o) != 0) return;  // does not exist (yet): it cannot be an input
  for (const std::string& in : inputs) {
    struct stat i {};
    if (::stat(in.c_str(), &i) != 0) continue;
    if (i.st_dev == o.st_dev && i.st_ino == o.st_ino)
      throw invalid_argument(option + " '" + out + "' is the input " + in +
                             (out == in ? "" : " (the same file by another name or link)") +
                             ": writing the output would replace it; choose another output file");
  }
}

}  // namespace cavoid
