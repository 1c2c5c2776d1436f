#pragma once
/// @file cdm_inputs.hpp
/// The CDM files of a batch, as a stream: paths given one by one, directories walked
/// recursively, and list files of paths (one per line, "-" for standard input) for millions of
/// files beyond the argument limit. Nothing is collected: `next()` yields one path at a time,
/// so memory does not grow with the number of files (a directory's own entry names are held
/// while it is walked).
///
/// Order: the arguments in the order given; a directory's entries in byte order of their
/// names (files and subdirectories interleaved, a subdirectory walked where it sorts), so
/// that the order does not depend on the file system. Then the list files, each line in order
/// (a line naming a directory is walked as an argument is). Blank lines are skipped; a
/// trailing CR (a list written on Windows) and surrounding blanks are removed.
///
/// In a directory, the candidates are the regular files (or symlinks to them) named *.cdm,
/// *.xml or *.txt (any case of the extension); symlinks to directories are not followed (no
/// loops). *.cdm files are always taken; *.xml and *.txt files only when their content starts
/// like a CDM (looks_like_cdm), which the reader of the batch decides (CdmInput::sniff), so
/// that a README.txt beside the messages is skipped, not an error. A path given as an
/// argument or in a list is always taken, whatever its name.

#include <cstddef>
#include <istream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace cavoid {

/// One input of a batch.
struct CdmInput {
  std::string path;
  /// Found in a directory as *.xml or *.txt: read only if its content looks like a CDM.
  bool sniff = false;
  /// Set when the input could not be listed (an unreadable directory, a list file that cannot
  /// be opened): the batch reports it as this file's failure (a cavoid::io_error message).
  std::string error;
};

/// Whether `head` (the first bytes of a file, a few hundred suffice) starts like a CCSDS CDM:
/// after an optional UTF-8 byte-order mark and blanks, KVN's first keyword CCSDS_CDM_VERS (or a
/// COMMENT line before it), or XML whose first element (after declarations, comments and
/// processing instructions) is <cdm> or <ndm>, with or without a namespace prefix.
bool looks_like_cdm(std::string_view head);

class CdmInputStream {
 public:
  /// `arguments`: files or directories; `list_files`: files of paths, "-" for `standard_input`
  /// (read when reached; nullptr refuses "-"). Nothing is read before next().
  CdmInputStream(std::vector<std::string> arguments, std::vector<std::string> list_files,
                 std::istream* standard_input = nullptr);
  ~CdmInputStream();
  CdmInputStream(CdmInputStream&&) noexcept;
  CdmInputStream& operator=(CdmInputStream&&) noexcept;

  /// The next input, or std::nullopt at the end. Never throws for a missing or unreadable
  /// path (its CdmInput says so, or the reader will); throws std::bad_alloc only.
  std::optional<CdmInput> next();

  /// Inputs yielded so far.
  std::size_t count() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

/// Bytes read to decide whether a directory's *.xml or *.txt is a CDM.
inline constexpr std::size_t cdm_sniff_bytes = 1024;

/// The first `bytes` bytes of the file at `path` (fewer if it is shorter); std::nullopt when it
/// cannot be opened or read (the reader then reports why, as for any other file).
std::optional<std::string> read_file_head(const std::string& path, std::size_t bytes = cdm_sniff_bytes);

/// Whether `input` is to be read: always, unless it was found in a directory as *.xml or *.txt
/// (`sniff`) and its first bytes do not look like a CDM. A head that cannot be read counts as a
/// CDM, so that the reader reports the error.
bool is_cdm_candidate(const CdmInput& input);

/// Every CDM path of `inputs`, for a computation that needs them all at once (a plan over
/// several conjunctions): candidates that are not CDMs skipped, and a listing error (an
/// unreadable directory or list file) thrown as cavoid::io_error with its message.
std::vector<std::string> collect_cdm_paths(CdmInputStream& inputs);

}  // namespace cavoid
