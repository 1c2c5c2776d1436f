// The XML reader reads the whole text of a value and only well-formed documents, and CDM
// input is bounded: size limit, special files refused without
// blocking. With a seeded XML-specific fuzz: read or throw invalid_argument, never crash or hang.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <future>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "cavoid/conjunction/cdm.hpp"
#include "cavoid/core/errors.hpp"

using namespace cavoid;
namespace fs = std::filesystem;

namespace {

const fs::path twin_xml =
    fs::path(CAVOID_CDM_DATA_DIR) / "fixtures/xml/000038771_conj_000030802_20201216_182131_20201215_171306.xml";
const char* const cr_r_element = "<CR_R units=\"m**2\">7.683243528714081449e+00</CR_R>";

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string replaced(std::string text, const std::string& what, const std::string& with) {
  const auto at = text.find(what);
  REQUIRE(at != std::string::npos);
  return text.replace(at, what.size(), with);
}

/// The message of the invalid_argument that parse_cdm throws (empty if it reads).
std::string rejection(const std::string& text, const std::string& name = "t.xml") {
  try {
    (void)parse_cdm(text, name);
  } catch (const cavoid::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("XML: a comment, CDATA or processing instruction inside a value does not truncate it", "[cdm][xml]") {
  const std::string text = slurp(twin_xml);
  const Cdm original = parse_cdm(text, "twin.xml");
  REQUIRE(original.object1.covariance(0, 0) == 7.683243528714081449);
  // "<CR_R>7.683...<!-- -->e+02</CR_R>" was read as 7.68. The whole text is read:
  // the value of each edit below is the concatenation of its text pieces.
  for (const char* edit : {"<CR_R units=\"m**2\">7.683243528714081449<!-- a comment -->e+00</CR_R>",
                           "<CR_R units=\"m**2\">7.683243528714081449<![CDATA[e+00]]></CR_R>",
                           "<CR_R units=\"m**2\">7.683243528714081449<?pi x?>e+00</CR_R>",
                           "<CR_R units=\"m**2\"><![CDATA[7.683]]>243528714081449e+00</CR_R>"}) {
    INFO(edit);
    const Cdm c = parse_cdm(replaced(text, cr_r_element, edit), "edited.xml");
    CHECK(c.object1.covariance(0, 0) == original.object1.covariance(0, 0));
  }
  // And a split exponent really changes the value (the comparison can fail).
  const Cdm scaled = parse_cdm(
      replaced(text, cr_r_element, "<CR_R units=\"m**2\">7.683243528714081449<!-- -->e+02</CR_R>"), "edited.xml");
  CHECK(scaled.object1.covariance(0, 0) == 768.3243528714081449);
}

TEST_CASE("XML: documents that are not well-formed are rejected, naming file and element", "[cdm][xml]") {
  const std::string text = slurp(twin_xml);
  REQUIRE(rejection(text).empty());
  // A NUL character reference (pugixml turns it into a NUL that ended the value).
  CHECK(rejection(replaced(text, cr_r_element, "<CR_R units=\"m**2\">7.68&#0;3243528714081449e+00</CR_R>"))
            .find("character reference &#0;") != std::string::npos);
  CHECK_FALSE(rejection(replaced(text, cr_r_element, "<CR_R units=\"m**2\">7.68&#x1;3e+00</CR_R>")).empty());
  // Content after the root element: a second <cdm>, text, trailing garbage.
  const std::string body = text.substr(text.find("<cdm"));
  CHECK(rejection(text + body).find("second root element") != std::string::npos);
  CHECK(rejection(text + "garbage").find("content after the root") != std::string::npos);
  CHECK(rejection(text + "\n<!-- a trailing comment is fine -->\n").empty());
  // Duplicate attributes (XML 1.0 3.1).
  const std::string dup =
      rejection(replaced(text, cr_r_element, "<CR_R units=\"m**2\" units=\"km**2\">7.6e+00</CR_R>"));
  CHECK(dup.find("t.xml:") == 0);
  CHECK(dup.find("CR_R") != std::string::npos);
  CHECK(dup.find("given twice") != std::string::npos);
  // Text beside child elements.
  CHECK(rejection(replaced(text, "<header>", "<header>stray")).find("beside child elements") != std::string::npos);
}

TEST_CASE("XML: several <cdm> in an <ndm> are refused as in KVN, with their count", "[cdm][xml]") {
  const std::string text = slurp(twin_xml);
  const std::string cdm = text.substr(text.find("<cdm"));
  const std::string ndm = "<?xml version=\"1.0\"?>\n<ndm>\n" + cdm + cdm + "</ndm>\n";
  CHECK(rejection(ndm).find("holds 2 <cdm> messages") != std::string::npos);
  // One <cdm> in an <ndm> reads as the bare message.
  CHECK(parse_cdm("<?xml version=\"1.0\"?>\n<ndm>\n" + cdm + "</ndm>\n", "one.xml") == parse_cdm(text, "t.xml"));
  // KVN: two messages in one file are refused too (the second header repeats keywords).
  const std::string kvn =
      slurp(fs::path(CAVOID_CDM_DATA_DIR) / "cara-pc/000038771_conj_000030802_20201216_182131_20201215_171306.cdm");
  CHECK_FALSE(rejection(kvn + kvn, "two.cdm").empty());
}

namespace {

/// XML-specific mutations of a well-formed CDM: comments, CDATA, PIs and character
/// references inside values, duplicated attributes, swapped or deleted tags, truncation,
/// random bytes, huge values. Seeded.
class XmlMutator {
 public:
  explicit XmlMutator(unsigned seed) : rng_(seed) {}
  std::string mutate(std::string s) {
    const int edits = pick(1, 3);
    for (int e = 0; e < edits; ++e) s = one(std::move(s));
    return s;
  }

 private:
  std::mt19937 rng_;
  int pick(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  std::size_t pos(const std::string& s) {
    return std::uniform_int_distribution<std::size_t>(0, s.empty() ? 0 : s.size() - 1)(rng_);
  }
  /// A position just after a '>' (inside some element's text).
  std::size_t text_pos(const std::string& s) {
    const std::size_t p = s.find('>', pos(s));
    return p == std::string::npos ? s.size() : p + 1;
  }
  std::string one(std::string s) {
    static const char* const inserts[] = {
        "<!-- c -->",   "<![CDATA[1]]>", "<?pi?>", "&#0;",  "&#x41;", "&amp;",        "&lt;",
        "&#1114112;",   "]]>",           "<",      "&",     "<x/>",   "<!DOCTYPE x>", "\xC3\xA9",
        "\xE2\x88\x92", "\x80",          "\"",     "e+300", "-",      "NaN"};
    switch (pick(0, 7)) {
      case 0:
        return s.insert(text_pos(s), inserts[pick(0, static_cast<int>(std::size(inserts)) - 1)]);
      case 1: {  // duplicate an attribute
        const std::size_t a = s.find(" units=\"", pos(s));
        if (a != std::string::npos) s.insert(a, " units=\"m\"");
        return s;
      }
      case 2:  // truncate
        return s.substr(0, pos(s));
      case 3: {  // delete a tag
        const std::size_t a = s.find('<', pos(s));
        const std::size_t b = a == std::string::npos ? a : s.find('>', a);
        if (b != std::string::npos) s.erase(a, b - a + 1);
        return s;
      }
      case 4: {  // duplicate a line
        const std::size_t a = s.rfind('\n', pos(s));
        const std::size_t b = a == std::string::npos ? a : s.find('\n', a + 1);
        if (b != std::string::npos) s.insert(b, s.substr(a, b - a));
        return s;
      }
      case 5:  // trailing content
        return s + (pick(0, 1) ? std::string("<cdm version=\"1.0\"/>") : std::string("x"));
      case 6:  // a long value
        return s.insert(text_pos(s), std::string(static_cast<std::size_t>(pick(1, 5000)), '9'));
      default:  // random bytes
        for (int k = pick(1, 4); k > 0; --k) s.insert(pos(s), 1, static_cast<char>(pick(0, 255)));
        return s;
    }
  }
};

}  // namespace

TEST_CASE("fuzz: mutated XML CDMs read or throw invalid_argument naming the file", "[cdm][xml][fuzz]") {
  std::vector<std::pair<std::string, std::string>> corpus;
  for (const auto& e : fs::directory_iterator(twin_xml.parent_path()))
    if (e.path().extension() == ".xml") corpus.emplace_back(e.path().filename().string(), slurp(e.path()));
  REQUIRE_FALSE(corpus.empty());
  // A few thousand cases: seconds, also under the sanitizers.
  constexpr int cases = 2000;
  XmlMutator mutator(20261216);
  int accepted = 0, rejected = 0;
  for (int i = 0; i < cases; ++i) {
    const auto& [name, original] = corpus[static_cast<std::size_t>(i) % corpus.size()];
    const std::string text = mutator.mutate(original);
    try {
      const Cdm cdm = parse_cdm(text, name);
      const Conjunction c = conjunction_from_cdm(cdm);
      REQUIRE(c.object1.r_m.allFinite());
      ++accepted;
    } catch (const cavoid::invalid_argument& e) {
      const std::string msg = e.what();
      if (msg.rfind(name + ":", 0) != 0) FAIL("case " << i << ": message without the file: " << msg);
      ++rejected;
    } catch (const std::exception& e) {
      FAIL("case " << i << ": " << typeid(e).name() << ": " << e.what() << "\n---\n" << text);
    }
  }
  INFO("accepted " << accepted << ", rejected " << rejected);
  // Most XML mutations break well-formedness or a value; the accepted ones (a comment or CDATA
  // inside a value, an escape in free text, a duplicated line of free text...) must read.
  CHECK(accepted > cases / 100);
  CHECK(rejected > cases / 4);
}

namespace {

/// A scratch directory removed at the end of the test.
struct Scratch {
  fs::path dir;
  Scratch() {
    dir = fs::temp_directory_path() / ("cavoid_input_" + std::to_string(::getpid()));
    fs::create_directories(dir);
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

std::string io_rejection(const std::string& path) {
  try {
    (void)read_cdm_file(path);
  } catch (const cavoid::io_error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("CDM input is bounded: special files refused without blocking, a size limit", "[cdm][input]") {
  Scratch scratch;
  // A FIFO without a writer: open() blocked forever. Run in a thread with a deadline; if it
  // blocks, a writer is attached to release it and the test fails.
  const fs::path fifo = scratch.dir / "fifo.cdm";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  auto reading = std::async(std::launch::async, [&] { return io_rejection(fifo.string()); });
  if (reading.wait_for(std::chrono::seconds(10)) != std::future_status::ready) {
    const int w = ::open(fifo.c_str(), O_WRONLY | O_NONBLOCK);
    if (w >= 0) ::close(w);
    FAIL("read_cdm_file blocked on a FIFO");
  }
  CHECK(reading.get().find("not a regular file") != std::string::npos);
  // A device: refused from its type, nothing read.
  CHECK(io_rejection("/dev/zero").find("not a regular file") != std::string::npos);
  CHECK(io_rejection(scratch.dir.string()).find("a directory") != std::string::npos);
  // A (sparse) file above the limit: refused from its size, before reading.
  const fs::path big = scratch.dir / "big.cdm";
  { std::ofstream(big.string()) << ""; }
  fs::resize_file(big, cdm_max_bytes + 1);
  CHECK(io_rejection(big.string()).find("-byte limit of one CDM") != std::string::npos);
  // In memory too.
  CHECK_THROWS_AS(parse_cdm(std::string(cdm_max_bytes + 1, '\n'), "huge.xml"), cavoid::invalid_argument);
  // A real file still reads.
  CHECK(io_rejection(twin_xml.string()).empty());
}
