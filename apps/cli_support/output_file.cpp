#include "output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <climits>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <mutex>
#include <optional>
#include <streambuf>
#include <vector>

#include "cavoid/core/errors.hpp"

namespace cavoid {
namespace {

/// Bytes buffered before a write(2): bounds the memory an output uses, whatever its size.
constexpr std::size_t buffer_bytes = 64 * 1024;

/// Symlink hops followed before giving up with ELOOP (the kernel's own limit is 40).
constexpr int max_symlink_hops = 40;

/// Short on purpose: the temporary name must fit beside a target whose name is NAME_MAX long.
constexpr const char* temporary_name_template = "/.cavoid-XXXXXX";

[[noreturn]] void throw_io(const std::string& what, int error_number) {
  throw io_error(what + ": " + std::strerror(error_number));
}

std::string quoted(const std::string& path) { return "'" + path + "'"; }

/// Writes all of [data, data + size) to fd, resuming after EINTR and short writes.
/// Returns 0 or the errno of the failure (EIO when write makes no progress).
int write_all(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t written = ::write(fd, data, size);
    if (written < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    if (written == 0) return EIO;
    data += written;
    size -= static_cast<std::size_t>(written);
  }
  return 0;
}

/// An output stream buffer on a file descriptor; the first write error is kept (errno) and
/// makes every later write fail, so the stream goes bad and commit() reports the reason.
class FdBuffer : public std::streambuf {
 public:
  FdBuffer() : buffer_(buffer_bytes) { setp(buffer_.data(), buffer_.data() + buffer_.size()); }
  void attach(int fd) { fd_ = fd; }
  int error() const { return error_; }
  /// Writes out what is buffered; false on error (see error()).
  bool drain() {
    if (error_ != 0) return false;
    const std::size_t pending = static_cast<std::size_t>(pptr() - pbase());
    if (pending > 0) error_ = write_all(fd_, pbase(), pending);
    setp(buffer_.data(), buffer_.data() + buffer_.size());
    return error_ == 0;
  }
  std::vector<char>& scratch() { return buffer_; }

 protected:
  int_type overflow(int_type ch) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(ch, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(ch);
      pbump(1);
    }
    return traits_type::not_eof(ch);
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  std::vector<char> buffer_;
  int fd_ = -1;
  int error_ = 0;
};

// ---- Temporary files removed by terminating signals -----------------------------------
// The handler may only make async-signal-safe calls: it reads fixed slots (lock-free
// atomics and plain char arrays), unlink()s, resets the disposition and re-raises.
// Every signal whose default action ends the process and that a running program plausibly
// gets: interrupts, kill, a closed pipe or terminal, limits (SIGXFSZ when the temporary
// outgrows RLIMIT_FSIZE), timers, and SIGABRT (std::terminate on an uncaught exception,
// which does not unwind, so no destructor runs). Fault signals (SIGSEGV...) are left alone.
constexpr int handled_signals[] = {SIGHUP,  SIGINT,  SIGQUIT, SIGTERM, SIGPIPE, SIGALRM,
                                   SIGUSR1, SIGUSR2, SIGXCPU, SIGXFSZ, SIGABRT};
constexpr int handled_signal_count = sizeof handled_signals / sizeof handled_signals[0];

/// How many named temporary files may exist at once in one process.
constexpr int temporary_slot_count = 64;

enum SlotState : int { slot_free = 0, slot_filling = 1, slot_ready = 2 };

struct TemporarySlot {
  std::atomic<int> state{slot_free};
  char path[PATH_MAX];
};

TemporarySlot temporary_slots[temporary_slot_count];
static_assert(std::atomic<int>::is_always_lock_free, "the signal handler needs lock-free atomics");

std::mutex handler_mutex;  // guards the fields below (never taken in the handler)
int handler_users = 0;
bool handler_installed[handled_signal_count] = {};
struct sigaction previous_action[handled_signal_count];

extern "C" void remove_temporaries_and_reraise(int signal_number) {
  for (auto& slot : temporary_slots)
    if (slot.state.load() == slot_ready) ::unlink(slot.path);
  // We only ever replace the default disposition, so the default is what to restore; the
  // signal is blocked while we run and is delivered again as soon as we return.
  struct sigaction default_action {};
  default_action.sa_handler = SIG_DFL;
  sigemptyset(&default_action.sa_mask);
  ::sigaction(signal_number, &default_action, nullptr);
  ::raise(signal_number);
}

sigset_t handled_signal_set() {
  sigset_t set;
  sigemptyset(&set);
  for (int s : handled_signals) sigaddset(&set, s);
  return set;
}

/// Installs the handler (where the disposition is the default) for the first user.
void acquire_handlers() {
  std::lock_guard<std::mutex> lock(handler_mutex);
  if (handler_users++ > 0) return;
  for (int i = 0; i < handled_signal_count; ++i) {
    handler_installed[i] = false;
    if (::sigaction(handled_signals[i], nullptr, &previous_action[i]) != 0) continue;
    // An ignored signal stays ignored, a program's own handler stays in charge.
    if ((previous_action[i].sa_flags & SA_SIGINFO) != 0 || previous_action[i].sa_handler != SIG_DFL) continue;
    struct sigaction action {};
    action.sa_handler = remove_temporaries_and_reraise;
    action.sa_mask = handled_signal_set();
    action.sa_flags = SA_RESTART;
    handler_installed[i] = ::sigaction(handled_signals[i], &action, nullptr) == 0;
  }
}

/// Restores the previous dispositions after the last user (unless someone replaced ours).
void release_handlers() {
  std::lock_guard<std::mutex> lock(handler_mutex);
  if (--handler_users > 0) return;
  for (int i = 0; i < handled_signal_count; ++i) {
    if (!handler_installed[i]) continue;
    struct sigaction current {};
    if (::sigaction(handled_signals[i], nullptr, &current) == 0 && (current.sa_flags & SA_SIGINFO) == 0 &&
        current.sa_handler == remove_temporaries_and_reraise)
      ::sigaction(handled_signals[i], &previous_action[i], nullptr);
    handler_installed[i] = false;
  }
}

/// Blocks the handled signals for its lifetime (so a temporary file cannot be created and
/// left unregistered by a signal arriving in between).
class SignalBlock {
 public:
  SignalBlock() {
    const sigset_t set = handled_signal_set();
    ::pthread_sigmask(SIG_BLOCK, &set, &previous_);
  }
  ~SignalBlock() { ::pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }
  SignalBlock(const SignalBlock&) = delete;
  SignalBlock& operator=(const SignalBlock&) = delete;

 private:
  sigset_t previous_;
};

/// Claims a slot for `path`; -1 if none is free or the path does not fit.
int register_temporary(const std::string& path) {
  if (path.size() >= PATH_MAX) return -1;
  for (int i = 0; i < temporary_slot_count; ++i) {
    int expected = slot_free;
    if (!temporary_slots[i].state.compare_exchange_strong(expected, slot_filling)) continue;
    std::memcpy(temporary_slots[i].path, path.c_str(), path.size() + 1);
    temporary_slots[i].state.store(slot_ready);
    return i;
  }
  return -1;
}

void release_temporary(int slot) {
  if (slot >= 0) temporary_slots[slot].state.store(slot_free);
}

// ---- Paths ---------------------------------------------------------------------------

std::string directory_of(const std::string& path) {
  const auto slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string name_of(const std::string& path) {
  const auto slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

/// "-", /dev/stdout, /dev/stderr, /dev/fd/N and /proc/self/fd/N name an open descriptor:
/// writing goes to that descriptor (as a shell redirection does), never to a reopened file.
std::optional<int> descriptor_alias(const std::string& path) {
  if (path == "-" || path == "/dev/stdout") return 1;
  if (path == "/dev/stderr") return 2;
  if (path == "/dev/stdin") return 0;
  for (const char* prefix : {"/dev/fd/", "/proc/self/fd/"}) {
    const std::size_t n = std::strlen(prefix);
    if (path.size() <= n || path.compare(0, n, prefix) != 0 || path.size() - n > 9) continue;
    int fd = 0;
    for (std::size_t i = n; i < path.size(); ++i) {
      if (path[i] < '0' || path[i] > '9') return std::nullopt;
      fd = fd * 10 + (path[i] - '0');
    }
    return fd;
  }
  return std::nullopt;
}

mode_t current_umask() {
  // /proc avoids the umask(0) + umask(old) dance, which races with other threads.
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "Umask:") {
      unsigned value = 0;
      if (status >> std::oct >> value) return static_cast<mode_t>(value);
      break;
    }
    std::getline(status, key);
  }
  const mode_t mask = ::umask(022);
  ::umask(mask);
  return mask;
}

/// An unnamed file for spooling: O_TMPFILE in `directory`, or (where the file system lacks
/// it) a mkstemp file unlinked at once. -1 with errno on failure.
int open_anonymous(const std::string& directory) {
  int fd = ::open(directory.c_str(), O_TMPFILE | O_RDWR | O_CLOEXEC, 0600);
  if (fd >= 0 || (errno != EOPNOTSUPP && errno != EISDIR && errno != EINVAL)) return fd;
  std::string name = directory + temporary_name_template;
  SignalBlock block;
  fd = ::mkostemp(name.data(), O_CLOEXEC);
  if (fd >= 0) ::unlink(name.c_str());
  return fd;
}

std::string spool_directory() {
  const char* tmpdir = std::getenv("TMPDIR");
  return tmpdir != nullptr && *tmpdir != '\0' ? tmpdir : "/tmp";
}

/// Copies the whole of `spool` (from offset 0) to `out`; 0 or the errno of the failure.
int copy_spool(int spool, int out, std::vector<char>& scratch, off_t* copied) {
  off_t offset = 0;
  for (;;) {
    const ssize_t got = ::pread(spool, scratch.data(), scratch.size(), offset);
    if (got < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    if (got == 0) break;
    if (const int error = write_all(out, scratch.data(), static_cast<std::size_t>(got)); error != 0) return error;
    offset += got;
  }
  if (copied != nullptr) *copied = offset;
  return 0;
}

}  // namespace

struct AtomicOutputFile::State {
  std::string given;      // the path as the caller typed it (for messages)
  std::string target;     // the regular file to replace / write into (symlinks followed)
  std::string temporary;  // Mode::replace only
  std::string spool_in;   // the spool's directory (spooling modes), for messages
  Mode mode = Mode::replace;
  int fd = -1;         // the temporary file or the spool
  int target_fd = -1;  // Mode::copy_in_place: the existing file; Mode::spool_to_fd: the descriptor
  int slot = -1;
  bool holds_handlers = false;
  bool committed = false;
  FdBuffer buffer;
  std::ostream out{&buffer};

  ~State() {
    if (fd >= 0) ::close(fd);
    if (mode == Mode::copy_in_place && target_fd >= 0) ::close(target_fd);
    if (!temporary.empty() && !committed) ::unlink(temporary.c_str());
    release_temporary(slot);
    if (holds_handlers) release_handlers();
  }

  std::string cannot_open() const { return "cannot open output " + quoted(given) + " for writing"; }

  /// `hint`: what the user can change when the spool cannot be created there.
  void open_spool(const std::string& directory, const char* hint) {
    spool_in = directory;
    fd = open_anonymous(directory);
    if (fd < 0)
      throw_io(cannot_open() + " (no temporary file could be created in " + quoted(directory) + hint + ")", errno);
  }

  void open_replacement(const std::string& path) {
    target = path;
    const std::string directory = directory_of(path);
    std::string name = directory + temporary_name_template;
    {
      SignalBlock block;  // no signal between mkstemp and registration
      acquire_handlers();
      holds_handlers = true;
      fd = ::mkostemp(name.data(), O_CLOEXEC);
      if (fd < 0) {
        const int error = errno;
        if (error == ENOENT || error == ENOTDIR) throw_io(cannot_open(), error);
        throw_io(cannot_open() + " (cannot create a file in " + quoted(directory) + ")", error);
      }
      temporary = name;
      slot = register_temporary(temporary);
    }
    if (slot < 0) throw io_error("too many outputs open at once (" + std::to_string(temporary_slot_count) + ")");
  }

  /// Follows symlinks one hop at a time from `current` (the link stays, what it points to is
  /// written): `current` becomes the path to write, `st` its lstat and `exists` false when it
  /// is missing. A descriptor alias (/dev/stdout, /dev/fd/N) on the way is returned instead.
  std::optional<int> follow_links(std::string& current, struct stat& st, bool& exists) const {
    for (int hop = 0;; ++hop) {
      if (const auto alias = descriptor_alias(current)) return alias;
      if (hop == max_symlink_hops) throw_io(cannot_open(), ELOOP);
      if (::lstat(current.c_str(), &st) != 0) {
        // A missing file is created; anything else fails now, before any work: a name longer
        // than the file system allows (ENAMETOOLONG), a file used as a directory (ENOTDIR)...
        if (errno != ENOENT) throw_io(cannot_open(), errno);
        return std::nullopt;
      }
      if (!S_ISLNK(st.st_mode)) {
        exists = true;
        return std::nullopt;
      }
      std::vector<char> link(static_cast<std::size_t>(st.st_size > 0 ? st.st_size : PATH_MAX) + 1);
      const ssize_t length = ::readlink(current.c_str(), link.data(), link.size());
      if (length < 0) throw_io(cannot_open(), errno);
      const std::string destination(link.data(), static_cast<std::size_t>(length));
      current =
          !destination.empty() && destination.front() == '/' ? destination : directory_of(current) + "/" + destination;
    }
  }

  /// An open descriptor given as a path: written from a spool file at commit.
  void open_on_descriptor(int descriptor) {
    const int flags = ::fcntl(descriptor, F_GETFL);
    if (flags < 0) throw_io(cannot_open(), errno);
    if ((flags & O_ACCMODE) == O_RDONLY) throw_io(cannot_open(), EBADF);
    mode = Mode::spool_to_fd;
    target_fd = descriptor;
    open_spool(spool_directory(), "; set TMPDIR to a writable directory");
  }

  /// The mode for what `current` is: a device or FIFO is written into, a file with several
  /// links written in place, anything else replaced by a rename.
  void open_on_path(const std::string& current, const struct stat& st, bool exists) {
    if (name_of(current).empty() || (exists && S_ISDIR(st.st_mode))) throw_io(cannot_open(), EISDIR);
    if (exists && S_ISSOCK(st.st_mode)) throw_io(cannot_open(), ENXIO);  // open(2) would say so at commit
    if (exists && !S_ISREG(st.st_mode)) {
      // A device or FIFO is written into, never replaced.
      if (::access(current.c_str(), W_OK) != 0) throw_io(cannot_open(), errno);
      mode = Mode::spool_to_path;
      target = current;
      open_spool(spool_directory(), "; set TMPDIR to a writable directory");
    } else if (exists && st.st_nlink > 1) {
      // Replacing one name would silently detach it from the other links: write in place.
      mode = Mode::copy_in_place;
      target = current;
      target_fd = ::open(current.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
      if (target_fd < 0) throw_io(cannot_open(), errno);
      open_spool(directory_of(current), "");
    } else {
      if (exists && ::faccessat(AT_FDCWD, current.c_str(), W_OK, AT_EACCESS) != 0) throw_io(cannot_open(), errno);
      mode = Mode::replace;
      open_replacement(current);
    }
  }

  std::string cannot_write() const {
    if (!temporary.empty())
      return "cannot write output " + quoted(given) + " (temporary file " + quoted(temporary) + ")";
    return "cannot write output " + quoted(given) + " (its spool file in " + quoted(spool_in) + ")";
  }

  void flush_or_throw() {
    out.flush();
    if (!buffer.drain() || !out) throw_io(cannot_write(), buffer.error() != 0 ? buffer.error() : EIO);
  }

  void commit_replace() {
    // The target's attributes as they are now (it may have changed during the run).
    struct stat st {};
    mode_t file_mode = 0666 & ~current_umask();
    if (::stat(target.c_str(), &st) == 0 && S_ISREG(st.st_mode)) {
      struct stat mine {};
      if (::fstat(fd, &mine) == 0 && (mine.st_uid != st.st_uid || mine.st_gid != st.st_gid)) {
        // Best effort: root may set both; an owner may still set a group it belongs to.
        // Failing both keeps our own owner and group, which is all an unprivileged user can do.
        if (::fchown(fd, st.st_uid, st.st_gid) != 0) {
          const int group_only = ::fchown(fd, static_cast<uid_t>(-1), st.st_gid);
          static_cast<void>(group_only);
        }
      }
      file_mode = st.st_mode & 07777;
    }
    if (::fchmod(fd, file_mode) != 0) throw_io("cannot set the mode of " + quoted(temporary), errno);
    if (::fsync(fd) != 0) throw_io(cannot_write(), errno);
    const int closing = fd;
    fd = -1;
    if (::close(closing) != 0) throw_io(cannot_write(), errno);
    if (::rename(temporary.c_str(), target.c_str()) != 0)
      throw_io("cannot rename " + quoted(temporary) + " onto output " + quoted(given), errno);
    committed = true;
    release_temporary(slot);  // the name is gone: a signal from now on has nothing to remove
    slot = -1;
    // Make the rename itself durable; a failure here cannot undo it, so it is not reported.
    const int directory = ::open(directory_of(target).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (directory >= 0) {
      ::fsync(directory);
      ::close(directory);
    }
  }

  void commit_copy(int destination, bool truncate) {
    off_t copied = 0;
    if (truncate && ::lseek(destination, 0, SEEK_SET) < 0) throw_io("cannot write output " + quoted(given), errno);
    if (const int error = copy_spool(fd, destination, buffer.scratch(), &copied); error != 0)
      throw_io("cannot write output " + quoted(given), error);
    if (truncate) {
      if (::ftruncate(destination, copied) != 0 || ::fsync(destination) != 0)
        throw_io("cannot write output " + quoted(given), errno);
    }
  }
};

AtomicOutputFile::AtomicOutputFile(std::string path) : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.given = std::move(path);
  if (s.given.empty()) throw invalid_argument("output path is empty");
  std::string current = s.given;
  struct stat st {};
  bool exists = false;
  if (const std::optional<int> fd = s.follow_links(current, st, exists)) {
    s.open_on_descriptor(*fd);
  } else {
    s.open_on_path(current, st, exists);
  }
  s.buffer.attach(s.fd);
}

AtomicOutputFile::~AtomicOutputFile() = default;

std::ostream& AtomicOutputFile::stream() { return state_->out; }

AtomicOutputFile::Mode AtomicOutputFile::mode() const { return state_->mode; }

const std::string& AtomicOutputFile::temporary_path() const { return state_->temporary; }

void AtomicOutputFile::commit() {
  State& s = *state_;
  if (s.committed) return;
  s.flush_or_throw();
  switch (s.mode) {
    case Mode::replace:
      s.commit_replace();
      return;
    case Mode::copy_in_place:
      s.commit_copy(s.target_fd, true);
      break;
    case Mode::spool_to_fd:
      // Whatever the program already wrote through stdio/iostreams goes first.
      if (s.target_fd == 1) {
        std::cout.flush();
        std::fflush(stdout);
      } else if (s.target_fd == 2) {
        std::cerr.flush();
        std::fflush(stderr);
      }
      s.commit_copy(s.target_fd, false);
      break;
    case Mode::spool_to_path: {
      const int destination = ::open(s.target.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
      if (destination < 0) throw_io(s.cannot_open(), errno);
      try {
        s.commit_copy(destination, false);
      } catch (...) {
        ::close(destination);
        throw;
      }
      if (::close(destination) != 0) throw_io("cannot write output " + quoted(s.given), errno);
      break;
    }
  }
  s.committed = true;
}

}  // namespace cavoid
