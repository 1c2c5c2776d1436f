// The CDM files of a batch as a stream: arguments, directories walked in name order, list files.

#include "cavoid/conjunction/cdm_inputs.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <utility>

#include "cavoid/core/errors.hpp"

namespace cavoid {

namespace fs = std::filesystem;

namespace {

std::string_view skip_blanks(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\r' || s[i] == '\n' || s[i] == '\f' || s[i] == '\v'))
    ++i;
  return s.substr(i);
}

bool starts_with(std::string_view s, std::string_view prefix) { return s.substr(0, prefix.size()) == prefix; }

/// *.cdm -> 2, *.xml or *.txt -> 1, anything else -> 0 (extension in any case).
int candidate_kind(const std::string& name) {
  const std::size_t dot = name.rfind('.');
  if (dot == std::string::npos || name.size() - dot != 4) return 0;
  std::string ext = name.substr(dot + 1);
  for (char& c : ext) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  if (ext == "cdm") return 2;
  if (ext == "xml" || ext == "txt") return 1;
  return 0;
}

std::string trimmed_line(std::string line) {
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.pop_back();
  std::size_t b = 0;
  while (b < line.size() && (line[b] == ' ' || line[b] == '\t')) ++b;
  return line.substr(b);
}

}  // namespace

bool looks_like_cdm(std::string_view head) {
  if (starts_with(head, "\xEF\xBB\xBF")) head.remove_prefix(3);
  head = skip_blanks(head);
  if (starts_with(head, "CCSDS_CDM_VERS") || starts_with(head, "COMMENT")) return true;
  // XML: skip <?...?>, <!--...-->, <!DOCTYPE ...> before the first element.
  while (starts_with(head, "<")) {
    if (starts_with(head, "<?")) {
      const std::size_t end = head.find("?>");
      if (end == std::string_view::npos) return false;
      head = skip_blanks(head.substr(end + 2));
    } else if (starts_with(head, "<!--")) {
      const std::size_t end = head.find("-->");
      if (end == std::string_view::npos) return false;
      head = skip_blanks(head.substr(end + 3));
    } else if (starts_with(head, "<!")) {
      const std::size_t end = head.find('>');
      if (end == std::string_view::npos) return false;
      head = skip_blanks(head.substr(end + 1));
    } else {
      std::string_view name = head.substr(1);
      const std::size_t stop = name.find_first_of(" \t\r\n/>");
      name = name.substr(0, stop);
      const std::size_t colon = name.find(':');
      if (colon != std::string_view::npos) name = name.substr(colon + 1);
      return name == "cdm" || name == "ndm";
    }
  }
  return false;
}

struct CdmInputStream::State {
  std::vector<std::string> arguments;
  std::vector<std::string> list_files;
  std::istream* standard_input = nullptr;
  std::size_t next_argument = 0, next_list = 0, yielded = 0;
  /// The list being read (a file, or standard input).
  std::unique_ptr<std::ifstream> list_file;
  std::istream* list = nullptr;
  std::string list_name;
  /// Directories being walked: each level's sorted entries and the next one to visit.
  struct Level {
    std::vector<std::pair<std::string, bool>> entries;  // (path, is_directory)
    std::size_t next = 0;
  };
  std::vector<Level> walk;

  /// Expands `path`: a directory starts a walk (std::nullopt), anything else is an input.
  std::optional<CdmInput> expand(const std::string& path) {
    std::error_code ec;
    if (fs::is_directory(fs::path(path), ec)) {
      std::optional<CdmInput> failure = push_directory(path);
      if (failure) return failure;
      return std::nullopt;
    }
    return CdmInput{path, false, ""};
  }

  /// Lists a directory into a new walk level; an error is returned as the directory's input.
  std::optional<CdmInput> push_directory(const std::string& path) {
    Level level;
    std::error_code ec;
    fs::directory_iterator it(fs::path(path), ec);
    for (; !ec && it != fs::directory_iterator(); it.increment(ec)) {
      const fs::directory_entry& e = *it;
      std::error_code type_ec;
      const bool is_link = e.is_symlink(type_ec);
      const bool is_dir = !is_link && e.is_directory(type_ec);
      const std::string name = e.path().filename().string();
      if (is_dir) {
        level.entries.emplace_back(e.path().string(), true);
      } else if (candidate_kind(name) != 0 && e.is_regular_file(type_ec)) {
        level.entries.emplace_back(e.path().string(), false);
      }
    }
    if (ec) return CdmInput{path, false, "cannot list directory '" + path + "': " + ec.message()};
    std::sort(level.entries.begin(), level.entries.end());
    walk.push_back(std::move(level));
    return std::nullopt;
  }

  /// The next file of the walk, descending into subdirectories; std::nullopt when it ended.
  std::optional<CdmInput> next_in_walk() {
    while (!walk.empty()) {
      Level& level = walk.back();
      if (level.next == level.entries.size()) {
        walk.pop_back();
        continue;
      }
      const auto [path, is_dir] = level.entries[level.next++];
      if (is_dir) {
        if (auto failure = push_directory(path)) return failure;
        continue;
      }
      const std::string name = fs::path(path).filename().string();
      return CdmInput{path, candidate_kind(name) == 1, ""};
    }
    return std::nullopt;
  }

  /// The next path line of the current list, or std::nullopt at its end.
  std::optional<std::string> next_line() {
    std::string line;
    while (list && std::getline(*list, line)) {
      line = trimmed_line(std::move(line));
      if (!line.empty()) return line;
    }
    return std::nullopt;
  }

  std::optional<CdmInput> next() {
    while (true) {
      if (auto in = next_in_walk()) return in;
      if (next_argument < arguments.size()) {
        if (auto in = expand(arguments[next_argument++])) return in;
        continue;
      }
      if (list) {
        if (auto line = next_line()) {
          if (auto in = expand(*line)) return in;
          continue;
        }
        const bool failed = list->bad();
        list = nullptr;
        list_file.reset();
        if (failed) return CdmInput{list_name, false, "cannot read the list of files '" + list_name + "'"};
        continue;
      }
      if (next_list < list_files.size()) {
        list_name = list_files[next_list++];
        if (list_name == "-") {
          if (!standard_input)
            return CdmInput{list_name, false, "a list of files on standard input ('-') is not available here"};
          list = standard_input;
        } else {
          std::error_code ec;
          if (fs::is_directory(fs::path(list_name), ec))
            return CdmInput{list_name, false, "cannot read the list of files '" + list_name + "': a directory"};
          list_file = std::make_unique<std::ifstream>(list_name);
          if (!*list_file) {
            const int err = errno;
            list_file.reset();
            return CdmInput{list_name, false,
                            "cannot open the list of files '" + list_name + "': " + std::strerror(err)};
          }
          list = list_file.get();
        }
        continue;
      }
      return std::nullopt;
    }
  }
};

CdmInputStream::CdmInputStream(std::vector<std::string> arguments, std::vector<std::string> list_files,
                               std::istream* standard_input)
    : state_(std::make_unique<State>()) {
  state_->arguments = std::move(arguments);
  state_->list_files = std::move(list_files);
  state_->standard_input = standard_input;
}

CdmInputStream::~CdmInputStream() = default;
CdmInputStream::CdmInputStream(CdmInputStream&&) noexcept = default;
CdmInputStream& CdmInputStream::operator=(CdmInputStream&&) noexcept = default;

std::optional<CdmInput> CdmInputStream::next() {
  std::optional<CdmInput> in = state_->next();
  if (in) ++state_->yielded;
  return in;
}

std::size_t CdmInputStream::count() const { return state_->yielded; }

std::optional<std::string> read_file_head(const std::string& path, std::size_t bytes) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) return std::nullopt;
  std::string head(bytes, '\0');
  std::size_t have = 0;
  while (have < head.size()) {
    const ssize_t n = ::read(fd, &head[have], head.size() - have);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    have += static_cast<std::size_t>(n);
  }
  ::close(fd);
  head.resize(have);
  return head;
}

bool is_cdm_candidate(const CdmInput& input) {
  if (!input.sniff) return true;
  const std::optional<std::string> head = read_file_head(input.path);
  return !head || looks_like_cdm(*head);
}

std::vector<std::string> collect_cdm_paths(CdmInputStream& inputs) {
  std::vector<std::string> paths;
  while (const std::optional<CdmInput> input = inputs.next()) {
    if (!input->error.empty()) throw io_error(input->error);
    if (is_cdm_candidate(*input)) paths.push_back(input->path);
  }
  return paths;
}

}  // namespace cavoid
