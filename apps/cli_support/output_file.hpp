#pragma once
/// @file output_file.hpp
/// An output that appears only when complete, whatever kind of thing the path names. Private
/// to the CLIs (the cavoid_cli support library, not installed): it installs process-wide
/// signal handlers, which a library must not do behind its caller.
///
/// | target (after following symlinks)            | while writing                                  | on commit() |
/// |----------------------------------------------|------------------------------------------------|----------------------------------------------|
/// | new or existing regular file, one link       | temporary `.cavoid-XXXXXX` (mkstemp) beside it | gets the old
/// file's mode (owner/group when permitted; a new file 0666 & ~umask), fsync, rename() onto it: atomic | | regular file
/// with several hard links         | anonymous temporary file in its directory      | content copied into the existing
/// file in place (every link sees it; NOT atomic) | | "-", /dev/stdout, /dev/stderr, /dev/fd/N, /proc/self/fd/N |
/// anonymous temporary file in $TMPDIR or /tmp | copied to that open file descriptor | | anything else that is not a
/// regular file (character device, FIFO...) | anonymous temporary file in $TMPDIR or /tmp | the path is opened for
/// writing and the content copied to it; the node is never replaced |
///
/// A symlink stays a symlink: the file it points to is replaced (a dangling link creates its
/// target). The constructor fails before any work is done when the output cannot be written:
/// an empty path is a cavoid::invalid_argument; a missing directory, a directory as target,
/// a file name longer than the file system allows, no permission are cavoid::io_error naming
/// the path as given and the reason. Any write error (ENOSPC on /dev/full, EPIPE when SIGPIPE
/// is ignored, a short write) is a cavoid::io_error from commit().
///
/// Nothing is left behind on any exit path: the destructor without commit() removes the
/// temporary file, and while one exists the terminating signals (SIGINT, SIGTERM, SIGHUP,
/// SIGQUIT, SIGPIPE, SIGALRM, SIGUSR1/2, SIGXCPU, SIGXFSZ, SIGABRT), where their disposition
/// is the default, remove it and then end the process by the same signal, so the exit status
/// stays the signal's. A signal the program ignores or handles itself is left alone; the
/// handlers are restored when no temporary file is left. Only SIGKILL or a crash can leave a
/// `.cavoid-XXXXXX` file. Spooled outputs have no name, so they never leave anything.
/// SIGPIPE keeps its default: writing to a closed pipe ends the process (as for any Unix
/// filter); a program that ignores SIGPIPE gets an io_error (EPIPE) instead.
/// A FIFO is opened at commit(), which waits for a reader as any writer does.
/// Memory use does not depend on how much is written: output goes through a fixed buffer.

#include <memory>
#include <ostream>
#include <string>

namespace cavoid {

class AtomicOutputFile {
 public:
  /// How the output reaches its target (see the table above).
  enum class Mode {
    replace,        ///< regular file: temporary beside it, renamed onto it
    copy_in_place,  ///< hard-linked regular file: spooled, copied into it
    spool_to_fd,    ///< "-" and /dev/fd/N aliases: spooled, copied to the open descriptor
    spool_to_path,  ///< device, FIFO, other non-regular file: spooled, copied into it
  };

  /// `path` "-" means standard output. Throws cavoid::invalid_argument for an empty path,
  /// cavoid::io_error when the output cannot be created or written.
  explicit AtomicOutputFile(std::string path);
  /// Discards the output if commit() was not called (or failed): nothing reaches the target.
  ~AtomicOutputFile();
  AtomicOutputFile(const AtomicOutputFile&) = delete;
  AtomicOutputFile& operator=(const AtomicOutputFile&) = delete;

  /// Where to write the content.
  std::ostream& stream();
  /// Delivers the content to the target; throws cavoid::io_error naming the path and the
  /// reason on any I/O failure (the target is then unchanged, except in copy_in_place and
  /// spool modes where a write may have failed part-way).
  void commit();

  Mode mode() const;
  /// The named temporary file (Mode::replace) or "" when there is none.
  const std::string& temporary_path() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace cavoid
