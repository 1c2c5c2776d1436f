#include "output_file.hpp"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include "cavoid/core/errors.hpp"

using namespace cavoid;
namespace fs = std::filesystem;
using Mode = AtomicOutputFile::Mode;

namespace {

/// A fresh, empty directory for one test, removed afterwards.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& name)
      : path_(fs::temp_directory_path() / ("cavoid-output-test-" + name + "-" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& name) const { return path_ / name; }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(path_)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
  /// Names starting ".cavoid-": our temporary files.
  std::vector<std::string> temporaries() const {
    std::vector<std::string> names;
    for (const auto& name : entries())
      if (name.rfind(".cavoid-", 0) == 0) names.push_back(name);
    return names;
  }

 private:
  fs::path path_;
};

std::string read_all(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void write_file(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

struct stat stat_of(const fs::path& path) {
  struct stat st {};
  REQUIRE(::stat(path.c_str(), &st) == 0);
  return st;
}

struct stat lstat_of(const fs::path& path) {
  struct stat st {};
  REQUIRE(::lstat(path.c_str(), &st) == 0);
  return st;
}

mode_t permission_bits(const fs::path& path) { return stat_of(path).st_mode & 07777; }

mode_t process_umask() {
  const mode_t mask = ::umask(022);
  ::umask(mask);
  return mask;
}

bool is_root() { return ::geteuid() == 0; }

/// A character device to write to. As root the real /dev/null and /dev/full could be
/// replaced by a broken implementation (the defect this guards against did exactly that),
/// so root gets private nodes with the same device numbers inside `dir`.
fs::path character_device(const ScratchDir& dir, const char* name, unsigned minor) {
  if (!is_root()) return fs::path("/dev") / name;
  const fs::path node = dir / name;
  REQUIRE(::mknod(node.c_str(), S_IFCHR | 0666, makedev(1, minor)) == 0);
  return node;
}
constexpr unsigned null_minor = 3;  // Linux: /dev/null is char 1:3
constexpr unsigned full_minor = 7;  // Linux: /dev/full is char 1:7

/// Points file descriptor `fd` at `file` for its lifetime (restoring it afterwards).
class RedirectFd {
 public:
  RedirectFd(int fd, int file) : fd_(fd), saved_(::dup(fd)) {
    std::fflush(nullptr);
    ::dup2(file, fd);
  }
  ~RedirectFd() {
    std::fflush(nullptr);
    ::dup2(saved_, fd_);
    ::close(saved_);
  }
  RedirectFd(const RedirectFd&) = delete;
  RedirectFd& operator=(const RedirectFd&) = delete;

 private:
  int fd_;
  int saved_;
};

struct Pipe {
  int read_end = -1;
  int write_end = -1;
  Pipe() {
    int fds[2];
    REQUIRE(::pipe(fds) == 0);
    read_end = fds[0];
    write_end = fds[1];
    ::fcntl(read_end, F_SETFL, O_NONBLOCK);
  }
  ~Pipe() {
    if (read_end >= 0) ::close(read_end);
    if (write_end >= 0) ::close(write_end);
  }
  Pipe(const Pipe&) = delete;
  Pipe& operator=(const Pipe&) = delete;
  /// What can be read now without blocking.
  std::string available() const {
    std::string text;
    char chunk[4096];
    ssize_t got;
    while ((got = ::read(read_end, chunk, sizeof chunk)) > 0) text.append(chunk, static_cast<std::size_t>(got));
    return text;
  }
};

struct sigaction action_of(void (*handler)(int)) {
  struct sigaction action {};
  action.sa_handler = handler;
  sigemptyset(&action.sa_mask);
  return action;
}

/// The current disposition of `signal_number`.
struct sigaction disposition(int signal_number) {
  struct sigaction current {};
  REQUIRE(::sigaction(signal_number, nullptr, &current) == 0);
  return current;
}

/// Sets a disposition, returning the previous one.
struct sigaction disposition(int signal_number, const struct sigaction& action) {
  struct sigaction previous {};
  REQUIRE(::sigaction(signal_number, &action, &previous) == 0);
  return previous;
}

std::string message_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a new file appears only on commit, beside a short temporary name", "[io][output]") {
  ScratchDir dir("new");
  const fs::path target = dir / "out.csv";
  {
    AtomicOutputFile file(target.string());
    CHECK(file.mode() == Mode::replace);
    file.stream() << "partial\n";
    // The temporary is in the target's directory (so rename() is atomic) and short.
    const fs::path temporary(file.temporary_path());
    CHECK(temporary.parent_path() == dir.path());
    CHECK(temporary.filename().string().size() == std::string(".cavoid-XXXXXX").size());
    CHECK(dir.temporaries().size() == 1);
    CHECK_FALSE(fs::exists(target));
  }  // destroyed without commit
  CHECK(dir.entries().empty());
  {
    AtomicOutputFile file(target.string());
    file.stream() << "complete\n";
    file.commit();
  }
  CHECK(read_all(target) == "complete\n");
  CHECK(permission_bits(target) == (0666 & ~process_umask()));
  CHECK(dir.temporaries().empty());
}

TEST_CASE("an exception before commit leaves neither the file nor a temporary", "[io][output]") {
  ScratchDir dir("exception");
  const fs::path target = dir / "out.csv";
  write_file(target, "precious\n");
  CHECK_THROWS_AS(
      [&] {
        AtomicOutputFile file(target.string());
        file.stream() << "half a result\n";
        throw invalid_argument("computation failed");
      }(),
      invalid_argument);
  CHECK(read_all(target) == "precious\n");
  CHECK(dir.entries() == std::vector<std::string>{"out.csv"});
}

TEST_CASE("an existing file is replaced atomically and keeps its mode", "[io][output]") {
  ScratchDir dir("mode");
  for (mode_t mode : {mode_t{0600}, mode_t{0640}, mode_t{0444}}) {
    INFO("mode " << std::oct << mode);
    const fs::path target = dir / "out.csv";
    write_file(target, "old content, longer than the new one\n");
    REQUIRE(::chmod(target.c_str(), mode) == 0);
    const ino_t old_inode = stat_of(target).st_ino;
    if (mode == 0444 && !is_root()) {
      // Read-only to us: refused up front rather than replaced behind the mode's back.
      CHECK_THROWS_AS(AtomicOutputFile(target.string()), io_error);
      REQUIRE(::chmod(target.c_str(), 0600) == 0);
      continue;
    }
    AtomicOutputFile file(target.string());
    file.stream() << "new\n";
    CHECK(read_all(target) == "old content, longer than the new one\n");  // untouched until commit
    file.commit();
    CHECK(read_all(target) == "new\n");
    CHECK(permission_bits(target) == mode);
    CHECK(stat_of(target).st_ino != old_inode);  // a new file renamed in: atomic
    REQUIRE(::chmod(target.c_str(), 0600) == 0);
  }
  CHECK(dir.temporaries().empty());
}

TEST_CASE("an existing file keeps its owner and group (as root)", "[io][output]") {
  if (!is_root()) {
    WARN("not root: cannot give a file to another owner, skipped");
    return;
  }
  ScratchDir dir("owner");
  const fs::path target = dir / "out.csv";
  write_file(target, "old\n");
  constexpr uid_t other_uid = 65534;  // "nobody" on Debian; any id other than ours will do
  constexpr gid_t other_gid = 65534;
  REQUIRE(::chown(target.c_str(), other_uid, other_gid) == 0);
  REQUIRE(::chmod(target.c_str(), 0600) == 0);
  AtomicOutputFile file(target.string());
  file.stream() << "new\n";
  file.commit();
  const struct stat st = stat_of(target);
  CHECK(st.st_uid == other_uid);
  CHECK(st.st_gid == other_gid);
  CHECK((st.st_mode & 07777) == 0600);
  CHECK(read_all(target) == "new\n");
}

TEST_CASE("a symlink stays a link and the file it points to is replaced", "[io][output]") {
  ScratchDir dir("symlink");
  fs::create_directories(dir / "elsewhere");
  const fs::path real = dir / "elsewhere" / "real.csv";
  write_file(real, "old\n");
  REQUIRE(::chmod(real.c_str(), 0600) == 0);
  const fs::path link = dir / "link.csv";
  fs::create_symlink("elsewhere/real.csv", link);  // relative, resolved against the link's directory
  const fs::path link_to_link = dir / "link2.csv";
  fs::create_symlink("link.csv", link_to_link);

  {
    AtomicOutputFile file(link_to_link.string());
    file.stream() << "new\n";
    // The temporary is beside the real file (same file system as the rename needs).
    CHECK(fs::path(file.temporary_path()).parent_path() == dir / "elsewhere");
    file.commit();
  }
  CHECK(fs::is_symlink(link));
  CHECK(fs::is_symlink(link_to_link));
  CHECK(fs::read_symlink(link) == "elsewhere/real.csv");
  CHECK(read_all(real) == "new\n");
  CHECK(permission_bits(real) == 0600);

  SECTION("a dangling link creates its target") {
    const fs::path dangling = dir / "dangling.csv";
    fs::create_symlink("elsewhere/created.csv", dangling);
    AtomicOutputFile file(dangling.string());
    file.stream() << "created\n";
    file.commit();
    CHECK(fs::is_symlink(dangling));
    CHECK(read_all(dir / "elsewhere" / "created.csv") == "created\n");
  }
  CHECK(dir.temporaries().empty());
  CHECK(fs::is_empty(dir / "elsewhere") == false);
}

TEST_CASE("a hard-linked file is written in place so every link sees the result", "[io][output]") {
  ScratchDir dir("hardlink");
  const fs::path first = dir / "a.csv";
  const fs::path second = dir / "b.csv";
  write_file(first, "old content, longer than the new one\n");
  REQUIRE(::chmod(first.c_str(), 0640) == 0);
  fs::create_hard_link(first, second);
  const ino_t inode = stat_of(first).st_ino;
  {
    AtomicOutputFile file(second.string());
    CHECK(file.mode() == Mode::copy_in_place);
    CHECK(file.temporary_path().empty());  // spooled to an unnamed file
    file.stream() << "new\n";
    CHECK(read_all(first) == "old content, longer than the new one\n");
    CHECK(dir.entries() == std::vector<std::string>{"a.csv", "b.csv"});
    file.commit();
  }
  CHECK(read_all(first) == "new\n");  // truncated to the new length
  CHECK(read_all(second) == "new\n");
  CHECK(stat_of(first).st_ino == inode);
  CHECK(stat_of(first).st_nlink == 2);
  CHECK(permission_bits(first) == 0640);
  {
    AtomicOutputFile discarded(first.string());
    discarded.stream() << "never\n";
  }
  CHECK(read_all(second) == "new\n");
}

TEST_CASE("a file name as long as the file system allows works; a longer one fails up front", "[io][output]") {
  ScratchDir dir("long");
  const long name_max = ::pathconf(dir.path().c_str(), _PC_NAME_MAX);
  REQUIRE(name_max >= 254);
  for (std::size_t length : {std::size_t{254}, static_cast<std::size_t>(name_max)}) {
    INFO("name length " << length);
    const fs::path target = dir / std::string(length, 'x');
    AtomicOutputFile file(target.string());
    file.stream() << "long\n";
    file.commit();
    CHECK(read_all(target) == "long\n");
    fs::remove(target);
  }
  const std::string too_long = (dir / std::string(static_cast<std::size_t>(name_max) + 1, 'x')).string();
  const std::string message = message_of([&] { AtomicOutputFile file(too_long); });
  CHECK_THROWS_AS(AtomicOutputFile(too_long), io_error);
  CHECK_THAT(message, Catch::Matchers::Contains(too_long) && Catch::Matchers::Contains("File name too long"));
  CHECK(dir.entries().empty());
}

TEST_CASE("an output that cannot be created fails in the constructor, naming path and reason", "[io][output]") {
  ScratchDir dir("fail-early");
  CHECK_THROWS_AS(AtomicOutputFile(""), invalid_argument);
  CHECK_THAT(message_of([] { AtomicOutputFile file(""); }), Catch::Matchers::Contains("output path is empty"));

  const std::string missing = (dir / "no-such-dir" / "x.csv").string();
  CHECK_THROWS_AS(AtomicOutputFile(missing), io_error);
  CHECK_THAT(message_of([&] { AtomicOutputFile file(missing); }),
             Catch::Matchers::Contains("'" + missing + "'") && Catch::Matchers::Contains("No such file or directory"));

  fs::create_directories(dir / "a-directory");
  write_file(dir / "a-directory" / "keep", "kept\n");
  for (const std::string& directory : {(dir / "a-directory").string(), (dir / "a-directory").string() + "/"}) {
    CHECK_THROWS_AS(AtomicOutputFile(directory), io_error);
    CHECK_THAT(message_of([&] { AtomicOutputFile file(directory); }),
               Catch::Matchers::Contains("'" + directory + "'") && Catch::Matchers::Contains("Is a directory"));
  }
  CHECK(fs::is_directory(dir / "a-directory"));
  CHECK(read_all(dir / "a-directory" / "keep") == "kept\n");

  write_file(dir / "plain", "x");
  const std::string under_a_file = (dir / "plain" / "x.csv").string();
  CHECK_THAT(message_of([&] { AtomicOutputFile file(under_a_file); }), Catch::Matchers::Contains("Not a directory"));

  // A directory nobody may create files in (even root: /proc refuses new entries).
  CHECK_THROWS_AS(AtomicOutputFile("/proc/cavoid-test.csv"), io_error);
  if (!is_root()) {
    fs::create_directories(dir / "locked");
    REQUIRE(::chmod((dir / "locked").c_str(), 0500) == 0);
    CHECK_THAT(message_of([&] { AtomicOutputFile file((dir / "locked" / "x.csv").string()); }),
               Catch::Matchers::Contains("Permission denied"));
    REQUIRE(::chmod((dir / "locked").c_str(), 0700) == 0);
  }
  CHECK(dir.temporaries().empty());
}

TEST_CASE("a character device is written into, never replaced", "[io][output]") {
  ScratchDir dir("device");
  const fs::path null = character_device(dir, "null", null_minor);
  {
    AtomicOutputFile file(null.string());
    CHECK(file.mode() == Mode::spool_to_path);
    CHECK(file.temporary_path().empty());
    file.stream() << "discarded\n";
    file.commit();
  }
  const struct stat st = lstat_of(null);
  CHECK(S_ISCHR(st.st_mode));
  CHECK(st.st_rdev == makedev(1, null_minor));
  CHECK(dir.temporaries().empty());
}

TEST_CASE("a write error on a device (ENOSPC on /dev/full) is an io_error naming the path", "[io][output]") {
  ScratchDir dir("full");
  const fs::path full = character_device(dir, "full", full_minor);
  AtomicOutputFile file(full.string());
  file.stream() << "does not fit\n";
  const std::string message = message_of([&] { file.commit(); });
  CHECK_THROWS_AS(file.commit(), io_error);
  CHECK_THAT(message, Catch::Matchers::Contains("'" + full.string() + "'") &&
                          Catch::Matchers::Contains("No space left on device"));
  CHECK(S_ISCHR(lstat_of(full).st_mode));
}

TEST_CASE("a FIFO is written into on commit and stays a FIFO", "[io][output]") {
  ScratchDir dir("fifo");
  const fs::path fifo = dir / "fifo";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  // A reader first, so the writer's open() on commit does not wait.
  const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK);
  REQUIRE(reader >= 0);
  {
    AtomicOutputFile file(fifo.string());
    file.stream() << "through the fifo\n";
    file.commit();
  }
  char text[64] = {};
  const ssize_t got = ::read(reader, text, sizeof text - 1);
  ::close(reader);
  CHECK(std::string(text, got > 0 ? static_cast<std::size_t>(got) : 0) == "through the fifo\n");
  CHECK(S_ISFIFO(lstat_of(fifo).st_mode));
}

TEST_CASE("standard output is spooled to an unnamed file and written only on commit", "[io][output]") {
  ScratchDir dir("stdout");
  // The spool goes to $TMPDIR: point it here to see that no named file appears.
  const char* old_tmpdir = std::getenv("TMPDIR");
  const std::string saved_tmpdir = old_tmpdir != nullptr ? old_tmpdir : "";
  ::setenv("TMPDIR", dir.path().c_str(), 1);
  const fs::path captured = dir / "captured";
  const int capture = ::open(captured.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  REQUIRE(capture >= 0);
  constexpr std::size_t rows = 100000;  // several times the 64 KiB buffer
  std::string expected;
  for (std::size_t i = 0; i < rows; ++i) expected += std::to_string(i) + ",row\n";
  // A private link to /proc/self/fd/1 stands for /dev/stdout (the same link): a broken
  // implementation can then only replace our link, never the machine's /dev/stdout.
  const fs::path stdout_link = dir / "stdout-link";
  fs::create_symlink("/proc/self/fd/1", stdout_link);
  for (const std::string& alias : {std::string("-"), std::string("/dev/fd/1"), stdout_link.string()}) {
    INFO("output " << alias);
    REQUIRE(::ftruncate(capture, 0) == 0);
    REQUIRE(::lseek(capture, 0, SEEK_SET) == 0);
    RedirectFd redirect(STDOUT_FILENO, capture);
    {
      AtomicOutputFile file(alias);
      CHECK(file.mode() == Mode::spool_to_fd);
      for (std::size_t i = 0; i < rows; ++i) file.stream() << i << ",row\n";
      CHECK(fs::file_size(captured) == 0);
      CHECK(dir.entries() == std::vector<std::string>{"captured", "stdout-link"});
      file.commit();
    }
    CHECK(read_all(captured) == expected);
    {
      AtomicOutputFile discarded(alias);
      discarded.stream() << "never\n";
    }
    CHECK(fs::file_size(captured) == expected.size());
    CHECK(fs::is_symlink(stdout_link));
  }
  ::close(capture);
  if (old_tmpdir != nullptr)
    ::setenv("TMPDIR", saved_tmpdir.c_str(), 1);
  else
    ::unsetenv("TMPDIR");
}

TEST_CASE("/dev/fd/N writes to that descriptor; a closed pipe (EPIPE) is an io_error", "[io][output]") {
  Pipe pipe;
  const std::string alias = "/dev/fd/" + std::to_string(pipe.write_end);
  {
    AtomicOutputFile file(alias);
    CHECK(file.mode() == Mode::spool_to_fd);
    file.stream() << "piped\n";
    CHECK(pipe.available().empty());
    file.commit();
  }
  CHECK(pipe.available() == "piped\n");

  // EPIPE is what a writer sees when SIGPIPE is ignored (with the default it is killed).
  const struct sigaction previous = disposition(SIGPIPE, action_of(SIG_IGN));
  ::close(pipe.read_end);
  pipe.read_end = -1;
  AtomicOutputFile file(alias);
  file.stream() << "nobody reads this\n";
  const std::string message = message_of([&] { file.commit(); });
  disposition(SIGPIPE, previous);
  CHECK_THAT(message, Catch::Matchers::Contains(alias) && Catch::Matchers::Contains("Broken pipe"));
}

TEST_CASE("a terminating signal removes the temporary file and still ends the process by that signal",
          "[io][output][signal]") {
  for (int signal_number : {SIGTERM, SIGINT, SIGHUP, SIGPIPE, SIGXFSZ, SIGABRT}) {
    INFO("signal " << signal_number);
    ScratchDir dir("signal");
    const fs::path target = dir / "out.csv";
    const pid_t child = ::fork();
    REQUIRE(child >= 0);
    if (child == 0) {
      // The child must never return into Catch. Catch's own handlers are replaced by the
      // default disposition, as in a CLI (the class leaves a program's own handlers alone).
      ::signal(signal_number, SIG_DFL);
      const struct rlimit no_core_dump {};  // SIGXFSZ and SIGABRT would dump core
      ::setrlimit(RLIMIT_CORE, &no_core_dump);
      AtomicOutputFile file(target.string());
      file.stream() << "half\n";
      file.stream().flush();
      if (dir.temporaries().size() != 1) ::_exit(90);
      if (signal_number == SIGABRT) std::abort();  // as std::terminate does, without unwinding
      ::raise(signal_number);
      ::_exit(91);  // not reached when the signal terminates us
    }
    int status = 0;
    REQUIRE(::waitpid(child, &status, 0) == child);
    CHECK(WIFSIGNALED(status));
    CHECK((WIFSIGNALED(status) ? WTERMSIG(status) : -WEXITSTATUS(status)) == signal_number);
    CHECK(dir.entries().empty());
  }
}

TEST_CASE("the signal handlers are there only while a temporary exists and respect SIG_IGN", "[io][output][signal]") {
  ScratchDir dir("handlers");
  // Catch installs handlers of its own: start from the dispositions a CLI has.
  struct sigaction catch_term = disposition(SIGTERM, action_of(SIG_DFL));
  struct sigaction catch_hup = disposition(SIGHUP, action_of(SIG_IGN));
  {
    AtomicOutputFile first((dir / "a.csv").string());
    AtomicOutputFile second((dir / "b.csv").string());
    CHECK(disposition(SIGTERM).sa_handler != SIG_DFL);
    CHECK(disposition(SIGHUP).sa_handler == SIG_IGN);  // an ignored signal stays ignored
    second.commit();
    CHECK(disposition(SIGTERM).sa_handler != SIG_DFL);  // `first` still has a temporary
  }
  CHECK(disposition(SIGTERM).sa_handler == SIG_DFL);
  CHECK(disposition(SIGHUP).sa_handler == SIG_IGN);
  disposition(SIGTERM, catch_term);
  disposition(SIGHUP, catch_hup);
  CHECK(dir.entries() == std::vector<std::string>{"b.csv"});
}
