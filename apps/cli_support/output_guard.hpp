#pragma once
/// @file output_guard.hpp
/// Refusing an output path that is one of the program's inputs, before any work: `--out` equal
/// to an input CDM, a symlink to it or a hard link of it would replace the input with the CSV
/// (AtomicOutputFile replaces the file a symlink points to, and copies into a multiply-linked
/// file in place). Paths are compared by what they name, (st_dev, st_ino) after following
/// symlinks, not by spelling.

#include <string>
#include <vector>

namespace cavoid {

/// Throws cavoid::invalid_argument "<option> '<out>' is the input <input>: ..." when `out`
/// names the same file as one of `inputs`. "-" (standard output) and an output that does not
/// exist yet never do; an input that cannot be stat'ed is left to its reader to report.
void refuse_output_over_inputs(const std::string& out, const std::vector<std::string>& inputs,
                               const std::string& option = "--out");

}  // namespace cavoid
