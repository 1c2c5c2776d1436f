// Reading CCSDS CDMs, KVN and XML. Both readers turn the message into the same stream of
// tokens (keyword, value, unit, line; or a comment), which one builder checks and stores.

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <pugixml.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "cavoid/conjunction/cdm.hpp"
#include "cavoid/core/errors.hpp"
#include "cdm_keywords.hpp"
#include "cdm_values.hpp"

namespace cavoid {

bool operator==(const CdmEntry& a, const CdmEntry& b) {
  return a.key == b.key && a.value == b.value && a.unit == b.unit;
}

bool operator==(const CdmBlock& a, const CdmBlock& b) { return a.comments == b.comments && a.entries == b.entries; }

const CdmEntry* CdmBlock::find(std::string_view key) const {
  for (const auto& e : entries) {
    if (e.key == key) return &e;
  }
  return nullptr;
}

bool operator==(const CdmObject& a, const CdmObject& b) {
  return a.object == b.object && a.object_designator == b.object_designator && a.catalog_name == b.catalog_name &&
         a.object_name == b.object_name && a.international_designator == b.international_designator &&
         a.ephemeris_name == b.ephemeris_name && a.covariance_method == b.covariance_method &&
         a.maneuverable == b.maneuverable && a.ref_frame == b.ref_frame && a.metadata == b.metadata &&
         a.od_parameters == b.od_parameters && a.additional_parameters == b.additional_parameters &&
         a.hbr_m == b.hbr_m && a.position_km == b.position_km && a.velocity_kmps == b.velocity_kmps &&
         a.state_vector == b.state_vector && a.covariance == b.covariance && a.has_drag_row == b.has_drag_row &&
         a.has_srp_row == b.has_srp_row && a.has_thrust_row == b.has_thrust_row &&
         a.covariance_block == b.covariance_block && a.covariance_extra == b.covariance_extra;
}

bool operator==(const Cdm& a, const Cdm& b) {
  return a.version == b.version && a.creation_date == b.creation_date && a.originator == b.originator &&
         a.message_for == b.message_for && a.message_id == b.message_id && a.header == b.header && a.tca == b.tca &&
         a.miss_distance_m == b.miss_distance_m && a.relative_speed_mps == b.relative_speed_mps &&
         a.relative_position_rtn_m == b.relative_position_rtn_m &&
         a.relative_velocity_rtn_mps == b.relative_velocity_rtn_mps &&
         a.collision_probability == b.collision_probability &&
         a.collision_probability_method == b.collision_probability_method && a.relative == b.relative &&
         a.hbr_comment_m == b.hbr_comment_m && a.object1 == b.object1 && a.object2 == b.object2;
}

namespace {

using cdm_detail::Block;
using cdm_detail::iequal;
using cdm_detail::KeywordSpec;
using cdm_detail::Kind;
using cdm_detail::Reporter;
using cdm_detail::trim;

struct Token {
  int line = 0;
  bool comment = false;
  std::string key;    // empty for a comment
  std::string value;  // comment text for a comment
  std::string unit;
  bool has_unit = false;
};

std::string byte_hex(unsigned char c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02X", static_cast<unsigned>(c));
  return buf;
}

// ---- KVN -----------------------------------------------------------------------------

/// The line endings seen so far (LF, CRLF, CR): mixed ones are accepted with a warning.
struct LineEndings {
  bool lf = false, crlf = false, cr = false;
  int kinds() const { return int(lf) + int(crlf) + int(cr); }
};

/// The line starting at pos (without its ending); pos moves past the ending (LF, CRLF or CR).
std::string_view next_line(std::string_view text, std::size_t& pos, LineEndings& seen) {
  std::size_t end = pos;
  while (end < text.size() && text[end] != '\n' && text[end] != '\r') ++end;
  const std::string_view raw = text.substr(pos, end - pos);
  if (end < text.size()) {
    if (text[end] == '\r' && end + 1 < text.size() && text[end + 1] == '\n') {
      seen.crlf = true;
      pos = end + 2;
    } else {
      (text[end] == '\r' ? seen.cr : seen.lf) = true;
      pos = end + 1;
    }
  } else {
    pos = end;
  }
  return raw;
}

/// Control bytes (other than tab) make the text not a KVN CDM. Non-ASCII bytes are judged by
/// the builder, which knows the keyword's kind: a warning in free text, an error in a number,
/// date, keyword or unit.
void check_kvn_bytes(std::string_view line, int line_no, bool is_comment, Reporter& rep) {
  for (unsigned char c : line) {
    if ((c < 0x20 && c != '\t') || c == 0x7F) {
      // Name the keyword if the line starts with one.
      std::string_view key = is_comment ? std::string_view("COMMENT") : trim(line.substr(0, line.find('=')));
      if (key.size() > 64 || !std::all_of(key.begin(), key.end(), [](char k) {
            return std::isupper(static_cast<unsigned char>(k)) || std::isdigit(static_cast<unsigned char>(k)) ||
                   k == '_';
          })) {
        key = "";
      }
      rep.fail(line_no, key, "binary data (byte " + byte_hex(c) + "): not a KVN CDM");
    }
  }
}

/// A COMMENT line's token: the text after the keyword (an '=' kept, with a warning).
Token kvn_comment(std::string_view line, int line_no, Reporter& rep) {
  Token tok;
  tok.line = line_no;
  tok.comment = true;
  std::string_view rest = trim(line.substr(7));
  if (!rest.empty() && rest[0] == '=') {
    rep.warn(line_no, "COMMENT",
             "written as 'COMMENT = text' (the standard has 'COMMENT text'); the text is kept with its '='");
  }
  tok.value = std::string(rest);
  return tok;
}

/// A `KEYWORD = value [unit]` line's token.
Token kvn_entry(std::string_view line, int line_no, Reporter& rep) {
  Token tok;
  tok.line = line_no;
  const std::size_t eq = line.find('=');
  if (eq == std::string_view::npos) {
    const std::string_view word = line.substr(0, std::min(line.find_first_of(" \t"), line.size()));
    rep.fail(line_no, word.substr(0, 64), "no '=' on this line (expected KEYWORD = value [unit])");
  }
  const std::string_view key = trim(line.substr(0, eq));
  if (key.empty()) rep.fail(line_no, "", "a line starts with '=' (no keyword)");
  tok.key = std::string(key);
  std::string_view rest = trim(line.substr(eq + 1));
  if (!rest.empty() && rest.back() == ']') {
    const std::size_t open = rest.rfind('[');
    if (open == std::string_view::npos) rep.fail(line_no, key, "']' without '[' around the unit");
    tok.unit = std::string(trim(rest.substr(open + 1, rest.size() - open - 2)));
    tok.has_unit = true;
    const std::string_view before = rest.substr(0, open);
    if (!before.empty() && before.back() != ' ' && before.back() != '\t') {
      rep.warn(line_no, key, "no blank between the value and its [unit]");
    }
    rest = trim(before);
  } else if (rest.find('[') != std::string_view::npos) {
    rep.fail(line_no, key, "'[' without a closing ']' (truncated unit?)");
  }
  tok.value = std::string(rest);
  return tok;
}

std::vector<Token> tokenize_kvn(std::string_view text, Reporter& rep) {
  std::vector<Token> tokens;
  int line_no = 0;
  std::size_t pos = 0;
  LineEndings endings;
  while (pos < text.size()) {
    const std::string_view raw = next_line(text, pos, endings);
    ++line_no;
    const std::string_view line = trim(raw);
    if (line.empty()) continue;
    const bool is_comment = line.size() >= 7 && line.substr(0, 7) == "COMMENT" &&
                            (line.size() == 7 || line[7] == ' ' || line[7] == '\t' || line[7] == '=');
    check_kvn_bytes(line, line_no, is_comment, rep);
    tokens.push_back(is_comment ? kvn_comment(line, line_no, rep) : kvn_entry(line, line_no, rep));
  }
  if (endings.kinds() > 1) rep.warn(1, "", "mixed line endings (LF, CRLF, CR): each accepted");
  return tokens;
}

// ---- XML -----------------------------------------------------------------------------

std::string_view trim_space(std::string_view s) {
  std::size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return s.substr(b, e - b);
}

/// Line numbers of byte offsets: 4 bytes per line (the text is at most cdm_max_bytes long).
class LineIndex {
 public:
  explicit LineIndex(std::string_view text) {
    starts_.push_back(0);
    for (std::size_t i = 0; i < text.size(); ++i) {
      if (text[i] == '\n') starts_.push_back(static_cast<std::uint32_t>(i + 1));
    }
  }
  int line_of(std::ptrdiff_t offset) const {
    if (offset < 0) return 0;
    return static_cast<int>(std::upper_bound(starts_.begin(), starts_.end(), static_cast<std::uint32_t>(offset)) -
                            starts_.begin());
  }

 private:
  std::vector<std::uint32_t> starts_;
};

/// The whole text of a leaf element: every PCDATA and CDATA child concatenated (a comment or
/// processing instruction inside a value is not part of it, as in XML's string value of an
/// element). A child element makes it a container, handled by the caller.
std::string element_text(const pugi::xml_node& node) {
  std::string text;
  for (pugi::xml_node c = node.first_child(); c; c = c.next_sibling()) {
    if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) text += c.value();
  }
  return text;
}

/// Duplicate attributes make a document not well-formed (XML 1.0, 3.1 "Unique Att Spec");
/// pugixml does not check it.
void check_unique_attributes(const pugi::xml_node& node, const LineIndex& lines, Reporter& rep) {
  for (pugi::xml_attribute a = node.first_attribute(); a; a = a.next_attribute()) {
    for (pugi::xml_attribute b = a.next_attribute(); b; b = b.next_attribute()) {
      if (std::string_view(a.name()) == b.name()) {
        rep.fail(lines.line_of(node.offset_debug()), std::string_view(node.name()).substr(0, 64),
                 "attribute '" + std::string(std::string_view(a.name()).substr(0, 64)) +
                     "' given twice: not well-formed XML");
      }
    }
  }
}

/// A character reference to a character XML does not allow (XML 1.0, 4.1 "Legal Character":
/// #x9, #xA, #xD, #x20-#xD7FF, #xE000-#xFFFD, #x10000-#x10FFFF). pugixml decodes &#0; to a
/// NUL that would end the value silently.
void check_character_references(std::string_view text, const LineIndex& lines, Reporter& rep) {
  for (std::size_t at = text.find("&#"); at != std::string_view::npos; at = text.find("&#", at + 2)) {
    std::size_t i = at + 2;
    const bool hex = i < text.size() && text[i] == 'x';
    if (hex) ++i;
    unsigned long code = 0;
    bool overflow = false;
    const std::size_t digits_start = i;
    while (i < text.size() && (hex ? std::isxdigit(static_cast<unsigned char>(text[i]))
                                   : std::isdigit(static_cast<unsigned char>(text[i])))) {
      const char ch = text[i];
      const unsigned long d = std::isdigit(static_cast<unsigned char>(ch))
                                  ? static_cast<unsigned long>(ch - '0')
                                  : static_cast<unsigned long>(std::tolower(static_cast<unsigned char>(ch)) - 'a' + 10);
      code = code * (hex ? 16 : 10) + d;
      if (code > 0x10FFFF) overflow = true, code = 0x110000;
      ++i;
    }
    if (i == digits_start || i >= text.size() || text[i] != ';') continue;  // pugixml reports malformed ones
    const bool legal = !overflow && (code == 0x9 || code == 0xA || code == 0xD || (code >= 0x20 && code <= 0xD7FF) ||
                                     (code >= 0xE000 && code <= 0xFFFD) || (code >= 0x10000 && code <= 0x10FFFF));
    if (!legal) {
      rep.fail(lines.line_of(static_cast<std::ptrdiff_t>(at)), "",
               "character reference " + std::string(text.substr(at, std::min<std::size_t>(i + 1 - at, 16))) +
                   " to a character XML does not allow: not well-formed XML");
    }
  }
}

std::string_view local_name(const char* name) {
  std::string_view n(name);
  const std::size_t colon = n.find(':');
  return colon == std::string_view::npos ? n : n.substr(colon + 1);
}

/// A container (an element with element children, or one of the CDM's container names) is
/// walked into; anything else is a leaf holding a value.
bool is_container(const pugi::xml_node& element, std::string_view name) {
  bool has_elements = false;
  for (pugi::xml_node g = element.first_child(); g; g = g.next_sibling()) {
    if (g.type() == pugi::node_element) has_elements = true;
  }
  static constexpr std::array<std::string_view, 15> containers = {"header",
                                                                  "body",
                                                                  "relativeMetadataData",
                                                                  "relativeStateVector",
                                                                  "segment",
                                                                  "metadata",
                                                                  "data",
                                                                  "odParameters",
                                                                  "additionalParameters",
                                                                  "stateVector",
                                                                  "covarianceMatrix",
                                                                  "xyzCovarianceMatrix",
                                                                  "sig3EigVec3CovarianceMatrix",
                                                                  "additionalCovarianceMetadata",
                                                                  "userDefinedParameters"};
  return has_elements || std::find(containers.begin(), containers.end(), name) != containers.end();
}

/// The token of a leaf element: a COMMENT, or a keyword with its value and units attribute.
Token xml_leaf(const pugi::xml_node& element, std::string_view name, int line, Reporter& rep) {
  Token tok;
  tok.line = line;
  const std::string whole = element_text(element);
  const std::string value(trim_space(whole));
  for (unsigned char c : value) {
    if ((c < 0x20 && c != '\t') || c == 0x7F) {
      rep.fail(line, name, "control character " + byte_hex(c) + " in the value");
    }
  }
  if (name == "COMMENT") {
    tok.comment = true;
    tok.value = value;
  } else {
    tok.key = std::string(name);
    tok.value = value;
    if (const pugi::xml_attribute units = element.attribute("units")) {
      tok.unit = std::string(trim_space(units.value()));
      tok.has_unit = true;
    }
  }
  return tok;
}

void walk_xml(const pugi::xml_node& node, const LineIndex& lines, Reporter& rep, std::vector<Token>& tokens,
              int depth) {
  if (depth > 16) rep.fail(lines.line_of(node.offset_debug()), "", "XML nested too deep for a CDM");
  for (pugi::xml_node child = node.first_child(); child; child = child.next_sibling()) {
    if (child.type() == pugi::node_pcdata || child.type() == pugi::node_cdata) {
      // Text beside elements (mixed content): no CDM element holds both.
      if (!trim_space(child.value()).empty())
        rep.fail(lines.line_of(child.offset_debug()), local_name(node.name()).substr(0, 64),
                 "text '" + std::string(trim_space(child.value()).substr(0, 32)) +
                     "' beside child elements: not a CDM element");
      continue;
    }
    if (child.type() != pugi::node_element) continue;
    const int line = lines.line_of(child.offset_debug());
    const std::string_view name = local_name(child.name());
    check_unique_attributes(child, lines, rep);
    if (is_container(child, name)) {
      walk_xml(child, lines, rep, tokens, depth + 1);
      continue;
    }
    tokens.push_back(xml_leaf(child, name, line, rep));
  }
}

/// The document's one root element; refuses a second one and text outside it (XML 1.0, 2.1
/// "document": nothing but a declaration, a DOCTYPE, comments, processing instructions and
/// white space around it). Null when there is none.
pugi::xml_node single_root(const pugi::xml_document& doc, const LineIndex& lines, Reporter& rep) {
  pugi::xml_node root;
  for (pugi::xml_node c = doc.first_child(); c; c = c.next_sibling()) {
    if (c.type() == pugi::node_element) {
      if (root)
        rep.fail(lines.line_of(c.offset_debug()), local_name(c.name()).substr(0, 64),
                 "a second root element after <" + std::string(local_name(root.name()).substr(0, 64)) +
                     ">: not well-formed XML (one message per file)");
      root = c;
    } else if (c.type() == pugi::node_pcdata || c.type() == pugi::node_cdata) {
      if (!trim_space(c.value()).empty())
        rep.fail(lines.line_of(c.offset_debug()), "",
                 std::string(root ? "content after" : "content before") + " the root element: not well-formed XML");
    }
  }
  return root;
}

/// The <cdm> inside an <ndm> root. One message per file, as in KVN (where a second
/// CCSDS_CDM_VERS is a repeated keyword): an <ndm> holding several <cdm> is refused with their
/// count, not read in part.
pugi::xml_node cdm_in_ndm(const pugi::xml_node& ndm, const LineIndex& lines, Reporter& rep) {
  pugi::xml_node cdm;
  int count = 0;
  for (pugi::xml_node c = ndm.first_child(); c; c = c.next_sibling()) {
    if (c.type() == pugi::node_element && local_name(c.name()) == "cdm") {
      ++count;
      if (!cdm) cdm = c;
    }
  }
  if (count > 1)
    rep.fail(lines.line_of(ndm.offset_debug()), "ndm",
             "holds " + std::to_string(count) +
                 " <cdm> messages: cavoid reads one CDM per file (KVN and XML); split them into files");
  return cdm;
}

std::vector<Token> tokenize_xml(std::string_view text, Reporter& rep) {
  const LineIndex lines(text);
  check_character_references(text, lines, rep);
  pugi::xml_document doc;
  // parse_default keeps PCDATA and CDATA (concatenated by element_text); comments and
  // processing instructions are dropped. parse_fragment keeps text at the document level
  // (otherwise silently dropped) so that single_root sees it; it also lets several or no
  // root elements through, which single_root refuses.
  const pugi::xml_parse_result parsed =
      doc.load_buffer(text.data(), text.size(),
                      pugi::parse_default | pugi::parse_declaration | pugi::parse_doctype | pugi::parse_fragment);
  if (!parsed) rep.fail(lines.line_of(parsed.offset), "", std::string("not well-formed XML: ") + parsed.description());
  pugi::xml_node root = single_root(doc, lines, rep);
  if (root) check_unique_attributes(root, lines, rep);
  if (root && local_name(root.name()) == "ndm") root = cdm_in_ndm(root, lines, rep);
  if (!root || local_name(root.name()) != "cdm") {
    rep.fail(lines.line_of(root ? root.offset_debug() : 0), root ? local_name(root.name()).substr(0, 64) : "",
             "the XML root is not <cdm> (CCSDS NDM/XML CDM)");
  }
  std::vector<Token> tokens;
  Token version;
  version.line = lines.line_of(root.offset_debug());
  version.key = "CCSDS_CDM_VERS";
  const pugi::xml_attribute v = root.attribute("version");
  if (!v) rep.fail(version.line, "CCSDS_CDM_VERS", "<cdm> has no version attribute");
  version.value = std::string(trim(v.value()));
  tokens.push_back(std::move(version));
  walk_xml(root, lines, rep, tokens, 0);
  return tokens;
}

// ---- The builder ---------------------------------------------------------------------

constexpr std::array<std::string_view, 6> state_keys = {"X", "Y", "Z", "X_DOT", "Y_DOT", "Z_DOT"};

struct ObjectProgress {
  bool started = false;
  int line = 0;
  std::map<std::string, int, std::less<>> seen;  // keyword -> line
  std::array<int, 6> state_line{};               // 0 = missing
  std::array<std::array<int, 9>, 9> cov_line{};  // [row][col], col <= row; 0 = missing
};

class Builder {
 public:
  Builder(Reporter& rep, int last_line) : rep_(rep), last_line_(last_line) {}

  Cdm build(const std::vector<Token>& tokens) {
    for (const Token& t : tokens) {
      if (t.comment) {
        // The header's comments follow CCSDS_CDM_VERS directly (the standard's place).
        if (current_block_ == &cdm_.header && message_seen_.size() == 1) {
          cdm_.header.comments.push_back(t.value);
          scan_hbr_comment(t);
        } else {
          pending_comments_.push_back(&t);
        }
      } else {
        take(t);
      }
    }
    if (!version_seen_) rep_.fail(last_line_, "CCSDS_CDM_VERS", "missing: not a CDM");
    flush_comments(current_block_ ? current_block_ : &cdm_.header);
    finish();
    if (!nan_keys_.empty()) {
      std::string list;
      for (const auto& k : nan_keys_) list += (list.empty() ? "" : ", ") + k;
      rep_.warn(0, "",
                "NaN where the standard requires a number, in parameters cavoid does not use (kept as text): " + list);
    }
    cdm_.warnings = rep_.take_warnings();
    return std::move(cdm_);
  }

 private:
  Reporter& rep_;
  int last_line_;
  Cdm cdm_;
  bool version_seen_ = false;
  int major_version_ = 1;
  std::map<std::string, int, std::less<>> message_seen_;
  ObjectProgress progress_[2];
  int current_object_ = -1;  // -1 before OBJECT1, 0 in OBJECT1, 1 in OBJECT2
  CdmBlock* current_block_ = nullptr;
  std::vector<const Token*> pending_comments_;
  int hbr_comment_line_ = 0;
  std::vector<std::string> nan_keys_;

  CdmObject& object() { return current_object_ == 0 ? cdm_.object1 : cdm_.object2; }

  CdmBlock* block_of(Block b) {
    switch (b) {
      case Block::header:
        return &cdm_.header;
      case Block::relative:
        return &cdm_.relative;
      case Block::metadata:
        return &object().metadata;
      case Block::od_parameters:
        return &object().od_parameters;
      case Block::additional_parameters:
        return &object().additional_parameters;
      case Block::state_vector:
        return &object().state_vector;
      case Block::covariance:
        return &object().covariance_block;
      case Block::covariance_extra:
        return &object().covariance_extra;
    }
    return &cdm_.header;
  }

  void flush_comments(CdmBlock* block) {
    for (const Token* c : pending_comments_) {
      block->comments.push_back(c->value);
      scan_hbr_comment(*c);
    }
    pending_comments_.clear();
  }

  // CARA's `COMMENT HBR = 10 [m]` (and unitless `COMMENT HBR = 15.0` in its Alfano files).
  void scan_hbr_comment(const Token& c) {
    std::string_view s = trim(c.value);
    if (s.size() < 3 || !iequal(s.substr(0, 3), "HBR")) return;
    s = trim(s.substr(3));
    if (s.empty() || (s[0] != '=' && s[0] != ':')) return;
    s = trim(s.substr(1));
    std::string unit;
    bool has_unit = false;
    if (!s.empty() && s.back() == ']') {
      const std::size_t open = s.rfind('[');
      if (open != std::string_view::npos) {
        unit = std::string(trim(s.substr(open + 1, s.size() - open - 2)));
        has_unit = true;
        s = trim(s.substr(0, open));
      }
    }
    const double hbr = cdm_detail::parse_number(s, c.line, "COMMENT HBR", rep_, false).value_or(0.0);
    if (!(hbr >= 0.0)) rep_.fail(c.line, "COMMENT HBR", "negative hard-body radius " + std::string(s));
    if (has_unit && unit != "m") rep_.fail(c.line, "COMMENT HBR", "unit [" + unit + "], expected [m]");
    if (!has_unit) rep_.warn(c.line, "COMMENT HBR", "no unit: taken as metres");
    if (cdm_.hbr_comment_m) {
      if (*cdm_.hbr_comment_m != hbr) {
        rep_.fail(c.line, "COMMENT HBR",
                  std::string(s) + " disagrees with the HBR comment at line " + std::to_string(hbr_comment_line_));
      }
      return;
    }
    cdm_.hbr_comment_m = hbr;
    hbr_comment_line_ = c.line;
  }

  void check_unit(const Token& t, const KeywordSpec& spec) {
    if (!t.has_unit || spec.unit == "*") return;
    if (spec.unit.empty()) {
      rep_.warn(t.line, t.key, "unit [" + t.unit + "] on a unitless value: ignored");
      return;
    }
    std::string given;
    for (char c : t.unit) {
      if (c != ' ' && c != '\t') given += c;
    }
    if (iequal(given, spec.unit)) return;
    if (t.key.rfind("RELATIVE_VELOCITY_", 0) == 0 && given == "m") {
      rep_.warn(t.line, t.key, "unit [m] for a velocity: taken as [m/s]");
      return;
    }
    rep_.fail(t.line, t.key, "unit [" + t.unit + "], expected [" + std::string(spec.unit) + "]");
  }

  double number(const Token& t) { return *cdm_detail::parse_number(t.value, t.line, t.key, rep_, false); }

  // What every keyword line must satisfy, KVN or XML: a KVN keyword, a value and unit that
  // a KVN line can hold (so that write_cdm_kvn reads back what was read).
  void check_token(const Token& t) {
    const std::string_view shown_key = std::string_view(t.key).substr(0, 64);
    if (t.key.empty()) rep_.fail(t.line, "", "empty keyword");
    for (char c : t.key) {
      if (!(std::isupper(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) || c == '_')) {
        rep_.fail(t.line, shown_key, "malformed keyword (CDM keywords are A-Z, 0-9 and _)");
      }
    }
    for (const std::string* part : {&t.value, &t.unit}) {
      for (unsigned char c : *part) {
        if ((c < 0x20 && c != '\t') || c == 0x7F) {
          rep_.fail(t.line, shown_key, "control byte " + byte_hex(c) + " in the value or unit");
        }
        if (c >= 0x80 && part == &t.unit)
          rep_.fail(t.line, shown_key, "non-ASCII byte " + byte_hex(c) + " in the unit");
        if (c == '[' || c == ']') rep_.fail(t.line, shown_key, "bracket outside '[unit]'");
      }
    }
  }

  /// A non-ASCII byte (CCSDS KVN is ASCII): in free text, a warning (Orekit's CDMExample1,
  /// copied from the standard, has a Unicode minus in INTERNATIONAL_DESIGNATOR); in a
  /// number or a date, an error (the value would not be what it looks like).
  void check_non_ascii(const Token& t, const KeywordSpec* spec) {
    const auto bad =
        std::find_if(t.value.begin(), t.value.end(), [](char c) { return static_cast<unsigned char>(c) >= 0x80; });
    if (bad == t.value.end()) return;
    const std::string what = "non-ASCII byte " + byte_hex(static_cast<unsigned char>(*bad)) + " in the value";
    const std::string_view shown_key = std::string_view(t.key).substr(0, 64);
    if (spec && spec->kind != Kind::text) rep_.fail(t.line, shown_key, what + " (a number or date is ASCII)");
    if (t.key == "OBJECT" || t.key == "REF_FRAME" || t.key == "CCSDS_CDM_VERS")
      rep_.fail(t.line, shown_key, what + " (a value cavoid matches against the standard's names)");
    rep_.warn(t.line, shown_key, what + ": free text, kept as written (CCSDS KVN is ASCII)");
  }

  void take(const Token& t) {
    check_token(t);
    if (!version_seen_) {
      if (t.key != "CCSDS_CDM_VERS") rep_.fail(t.line, t.key, "the first keyword of a CDM must be CCSDS_CDM_VERS");
    }
    const KeywordSpec* spec = cdm_detail::find_keyword(t.key);
    check_non_ascii(t, spec);
    if (!spec) {
      take_unknown(t);
      return;
    }
    if (spec->version2 && major_version_ < 2) {
      rep_.warn(t.line, t.key, "a CDM 2.0 keyword in a version " + cdm_.version + " message: read as 2.0 defines it");
    }
    // Where it may appear.
    const bool message_level = spec->block == Block::header || spec->block == Block::relative;
    if (message_level && current_object_ >= 0) {
      rep_.fail(t.line, t.key,
                std::string("a ") + (spec->block == Block::header ? "header" : "relative-data") +
                    " keyword inside the OBJECT" + std::to_string(current_object_ + 1) + " block");
    }
    if (!message_level && t.key != "OBJECT" && current_object_ < 0) {
      rep_.fail(t.line, t.key, "an object keyword before the first OBJECT = OBJECT1 line");
    }
    if (t.key == "OBJECT") start_object(t);
    // Repeats.
    auto& seen = message_level ? message_seen_ : progress_[current_object_].seen;
    if (const auto it = seen.find(t.key); it != seen.end()) {
      rep_.fail(t.line, t.key, "repeated (first at line " + std::to_string(it->second) + ")");
    }
    seen.emplace(t.key, t.line);
    // The value.
    check_unit(t, *spec);
    if (t.value.empty()) {
      if (spec->kind != Kind::text || t.key == "OBJECT" || t.key == "REF_FRAME" || t.key == "CCSDS_CDM_VERS") {
        rep_.fail(t.line, t.key, "no value");
      }
      rep_.warn(t.line, t.key, "empty value");
    }
    bool nan_kept = false;
    switch (spec->kind) {
      case Kind::date:
        cdm_detail::check_date(t.value, t.line, t.key, rep_);
        break;
      case Kind::number:
        (void)number(t);
        break;
      case Kind::number_or_nan:
        nan_kept = !cdm_detail::parse_number(t.value, t.line, t.key, rep_, true).has_value();
        break;
      case Kind::text:
        break;
    }
    if (nan_kept) nan_keys_.push_back(t.key + " (line " + std::to_string(t.line) + ")");
    CdmBlock* block = block_of(spec->block);
    flush_comments(block);
    current_block_ = block;
    store(t, *spec, *block);
  }

  void take_unknown(const Token& t) {
    CdmBlock* block = current_block_ ? current_block_ : &cdm_.header;
    if (t.key.rfind("USER_DEFINED_", 0) != 0) {
      if (major_version_ < 2) {
        rep_.fail(t.line, t.key, "not a CDM " + cdm_.version + " keyword");
      }
      rep_.warn(t.line, t.key, "not a keyword cavoid knows in CDM 2.0: kept as text, not used");
    }
    auto& seen = current_object_ >= 0 ? progress_[current_object_].seen : message_seen_;
    if (const auto it = seen.find(t.key); it != seen.end()) {
      rep_.fail(t.line, t.key, "repeated (first at line " + std::to_string(it->second) + ")");
    }
    seen.emplace(t.key, t.line);
    flush_comments(block);
    current_block_ = block;
    block->entries.push_back(CdmEntry{t.key, t.value, t.unit, t.line});
  }

  void start_object(const Token& t) {
    int index = -1;
    if (t.value == "OBJECT1") index = 0;
    if (t.value == "OBJECT2") index = 1;
    if (index < 0) rep_.fail(t.line, "OBJECT", "'" + t.value.substr(0, 64) + "': expected OBJECT1 or OBJECT2");
    if (progress_[index].started) {
      rep_.fail(
          t.line, "OBJECT",
          "a second " + t.value + " block (the first starts at line " + std::to_string(progress_[index].line) + ")");
    }
    if (index == 1 && !progress_[0].started) rep_.fail(t.line, "OBJECT", "OBJECT2 before OBJECT1");
    if (index == 0 && progress_[1].started) rep_.fail(t.line, "OBJECT", "OBJECT1 after OBJECT2");
    if (current_object_ >= 0) finish_object(current_object_, t.line);
    current_object_ = index;
    progress_[index].started = true;
    progress_[index].line = t.line;
    object().object = t.value;
    object().object_line = t.line;
  }

  void store(const Token& t, const KeywordSpec& spec, CdmBlock& block) {
    switch (spec.block) {
      case Block::header:
        store_header(t, block);
        return;
      case Block::relative:
        store_relative(t, block);
        return;
      case Block::metadata:
        store_metadata(t, block);
        return;
      case Block::additional_parameters:
        store_additional_parameter(t, block);
        return;
      case Block::state_vector:
        store_state(t);
        return;
      case Block::covariance:
        store_covariance(t);
        return;
      case Block::od_parameters:
      case Block::covariance_extra:
        block.entries.push_back(entry(t));
        return;
    }
  }

  void store_header(const Token& t, CdmBlock& block) {
    const std::string& k = t.key;
    if (k == "CCSDS_CDM_VERS") {
      set_version(t);
    } else if (k == "CREATION_DATE") {
      cdm_.creation_date = t.value;
    } else if (k == "ORIGINATOR") {
      cdm_.originator = t.value;
    } else if (k == "MESSAGE_FOR") {
      cdm_.message_for = t.value;
    } else if (k == "MESSAGE_ID") {
      cdm_.message_id = t.value;
    } else {
      block.entries.push_back(entry(t));
    }
  }

  void store_additional_parameter(const Token& t, CdmBlock& block) {
    if (t.key == "HBR") {
      const double hbr = number(t);
      if (hbr < 0.0) rep_.fail(t.line, t.key, "negative hard-body radius " + t.value);
      object().hbr_m = hbr;
    } else {
      block.entries.push_back(entry(t));
    }
  }

  void store_state(const Token& t) {
    const auto it = std::find(state_keys.begin(), state_keys.end(), t.key);
    const auto i = static_cast<int>(it - state_keys.begin());
    const double x = number(t);
    if (i < 3) {
      object().position_km[i] = x;
    } else {
      object().velocity_kmps[i - 3] = x;
    }
    progress_[current_object_].state_line[i] = t.line;
  }

  void store_covariance(const Token& t) {
    int row = 0, col = 0;
    cdm_detail::parse_covariance_key(t.key, row, col);
    const double c = number(t);
    if (row == col && c < 0.0) rep_.fail(t.line, t.key, "negative variance " + t.value);
    object().covariance(row, col) = c;
    object().covariance(col, row) = c;
    progress_[current_object_].cov_line[row][col] = t.line;
  }

  static CdmEntry entry(const Token& t) { return CdmEntry{t.key, t.value, t.unit, t.line}; }

  void set_version(const Token& t) {
    version_seen_ = true;
    cdm_.version = t.value;
    const std::string_view v = t.value;
    if (v == "1.0" || v == "2.0") {
      major_version_ = v[0] - '0';
      return;
    }
    if (v.size() >= 3 && (v[0] == '1' || v[0] == '2') && v[1] == '.' &&
        std::all_of(v.begin() + 2, v.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); })) {
      major_version_ = v[0] - '0';
      rep_.warn(t.line, t.key, "version " + t.value + ": read as " + std::string(1, v[0]) + ".0");
      return;
    }
    rep_.fail(t.line, t.key, "unsupported version '" + t.value.substr(0, 32) + "' (cavoid reads 1.0 and 2.0)");
  }

  void store_relative(const Token& t, CdmBlock& block) {
    const std::string& k = t.key;
    static constexpr std::array<std::string_view, 3> rtn = {"R", "T", "N"};
    if (k == "TCA") {
      cdm_.tca = t.value;
      cdm_.tca_line = t.line;
    } else if (k == "MISS_DISTANCE") {
      cdm_.miss_distance_m = number(t);
      if (*cdm_.miss_distance_m < 0.0) rep_.fail(t.line, k, "negative distance " + t.value);
    } else if (k == "RELATIVE_SPEED") {
      cdm_.relative_speed_mps = number(t);
      if (*cdm_.relative_speed_mps < 0.0) rep_.fail(t.line, k, "negative speed " + t.value);
    } else if (k.rfind("RELATIVE_POSITION_", 0) == 0 || k.rfind("RELATIVE_VELOCITY_", 0) == 0) {
      const bool position = k[9] == 'P';
      auto& vec = position ? cdm_.relative_position_rtn_m : cdm_.relative_velocity_rtn_mps;
      if (!vec) vec = Vector3d::Zero();
      const auto i = static_cast<int>(std::find(rtn.begin(), rtn.end(), k.substr(k.size() - 1)) - rtn.begin());
      (*vec)[i] = number(t);
    } else if (k == "COLLISION_PROBABILITY") {
      const double pc = number(t);
      if (pc < 0.0 || pc > 1.0) rep_.fail(t.line, k, "probability " + t.value + " outside [0, 1]");
      cdm_.collision_probability = pc;
    } else if (k == "COLLISION_PROBABILITY_METHOD") {
      cdm_.collision_probability_method = t.value;
    } else {
      block.entries.push_back(entry(t));
    }
  }

  void store_metadata(const Token& t, CdmBlock& block) {
    const std::string& k = t.key;
    CdmObject& o = object();
    if (k == "OBJECT") {
      // set in start_object
    } else if (k == "OBJECT_DESIGNATOR") {
      o.object_designator = t.value;
    } else if (k == "CATALOG_NAME") {
      o.catalog_name = t.value;
    } else if (k == "OBJECT_NAME") {
      o.object_name = t.value;
    } else if (k == "INTERNATIONAL_DESIGNATOR") {
      o.international_designator = t.value;
    } else if (k == "EPHEMERIS_NAME") {
      o.ephemeris_name = t.value;
    } else if (k == "COVARIANCE_METHOD") {
      o.covariance_method = t.value;
    } else if (k == "MANEUVERABLE") {
      o.maneuverable = t.value;
    } else if (k == "REF_FRAME") {
      o.ref_frame = t.value;
      o.ref_frame_line = t.line;
    } else {
      block.entries.push_back(entry(t));
    }
  }

  // An object block is complete: state vector and the 6x6 covariance, whole optional rows.
  void finish_object(int index, int line) {
    const ObjectProgress& p = progress_[index];
    const std::string name = "OBJECT" + std::to_string(index + 1);
    const CdmObject& o = index == 0 ? cdm_.object1 : cdm_.object2;
    if (o.ref_frame.empty()) rep_.fail(line, "REF_FRAME", name + " has no REF_FRAME");
    for (std::size_t i = 0; i < state_keys.size(); ++i) {
      if (p.state_line[i] == 0) {
        rep_.fail(line, state_keys[i], name + " has no " + std::string(state_keys[i]) + " (truncated state vector?)");
      }
    }
    for (int row = 0; row < 6; ++row) {
      for (int col = 0; col <= row; ++col) {
        if (p.cov_line[row][col] == 0) {
          const std::string key = cdm_detail::covariance_key(row, col);
          rep_.fail(line, key, name + " has no " + key + " (the 6x6 RTN covariance is obligatory; truncated file?)");
        }
      }
    }
    CdmObject& w = index == 0 ? cdm_.object1 : cdm_.object2;
    for (int row = 6; row < 9; ++row) {
      int present = 0;
      for (int col = 0; col <= row; ++col) present += p.cov_line[row][col] != 0;
      // The DRG row has 7 elements, SRP 8, THR 9; the THR row's DRG/SRP columns only
      // make sense with those rows, so count what is there against what must be.
      if (present == 0) continue;
      for (int col = 0; col <= row; ++col) {
        if (p.cov_line[row][col] == 0) {
          const std::string key = cdm_detail::covariance_key(row, col);
          rep_.fail(line, key,
                    name + " has part of covariance row C" + std::string(cdm_detail::covariance_axes[row]) +
                        " but no " + key);
        }
      }
      (row == 6 ? w.has_drag_row : row == 7 ? w.has_srp_row : w.has_thrust_row) = true;
    }
    static constexpr std::array<std::string_view, 7> obligatory = {
        "OBJECT_DESIGNATOR", "CATALOG_NAME",      "OBJECT_NAME", "INTERNATIONAL_DESIGNATOR",
        "EPHEMERIS_NAME",    "COVARIANCE_METHOD", "MANEUVERABLE"};
    for (std::string_view k : obligatory) {
      if (p.seen.find(k) == p.seen.end()) rep_.warn(p.line, k, name + " lacks this obligatory keyword");
    }
  }

  void finish() {
    if (cdm_.tca.empty()) rep_.fail(last_line_, "TCA", "missing: a CDM must give the time of closest approach");
    static constexpr std::array<std::string_view, 4> obligatory = {"CREATION_DATE", "ORIGINATOR", "MESSAGE_ID",
                                                                   "MISS_DISTANCE"};
    for (std::string_view k : obligatory) {
      if (message_seen_.find(k) == message_seen_.end()) rep_.warn(last_line_, k, "obligatory keyword missing");
    }
    if (!progress_[0].started) rep_.fail(last_line_, "OBJECT", "no OBJECT1 block");
    if (!progress_[1].started) rep_.fail(last_line_, "OBJECT", "no OBJECT2 block (truncated file?)");
    finish_object(current_object_, last_line_);
    for (const auto* vec : {&cdm_.relative_position_rtn_m, &cdm_.relative_velocity_rtn_mps}) {
      if (!*vec) continue;
      const char* base = vec == &cdm_.relative_position_rtn_m ? "RELATIVE_POSITION_" : "RELATIVE_VELOCITY_";
      for (const char* axis : {"R", "T", "N"}) {
        const std::string key = std::string(base) + axis;
        if (message_seen_.find(key) == message_seen_.end()) {
          rep_.fail(last_line_, key, "missing while the other components are given");
        }
      }
    }
  }
};

int count_lines(std::string_view text) {
  int n = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n' || (text[i] == '\r' && (i + 1 == text.size() || text[i + 1] != '\n'))) ++n;
  }
  return n;
}

}  // namespace

Cdm parse_cdm(std::string_view text, const std::string& source_name) {
  Reporter rep(source_name);
  if (text.size() > cdm_max_bytes)
    rep.fail(0, "",
             std::to_string(text.size()) + " bytes, more than the " + std::to_string(cdm_max_bytes) +
                 "-byte limit of one CDM (real CDMs are a few kB)");
  if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") {
    text.remove_prefix(3);
    rep.warn(1, "", "UTF-8 byte-order mark at the start: skipped");
  }
  std::size_t first = 0;
  while (first < text.size() && std::isspace(static_cast<unsigned char>(text[first]))) ++first;
  if (first == text.size()) rep.fail(1, "", "empty file: not a CDM");
  const int last_line = count_lines(text);
  const std::vector<Token> tokens = text[first] == '<' ? tokenize_xml(text, rep) : tokenize_kvn(text, rep);
  Builder builder(rep, last_line);
  Cdm cdm = builder.build(tokens);
  cdm.source = source_name;
  return cdm;
}

Cdm read_cdm_file(const std::string& path) {
  // O_NONBLOCK: open() of a FIFO without a writer would otherwise block forever; the type
  // is checked before anything is read, so the flag never matters for the regular file read.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) throw io_error("cannot open CDM file '" + path + "': " + std::strerror(errno));
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw io_error("cannot read CDM file '" + path + "': " + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw io_error("cannot read CDM file '" + path + "': a directory");
  if (!S_ISREG(st.st_mode))
    throw io_error("cannot read CDM file '" + path +
                   "': not a regular file (a device, FIFO or socket); CDMs are read from regular files only");
  if (st.st_size > static_cast<off_t>(cdm_max_bytes))
    throw io_error("cannot read CDM file '" + path + "': " + std::to_string(st.st_size) + " bytes, more than the " +
                   std::to_string(cdm_max_bytes) + "-byte limit of one CDM (real CDMs are a few kB)");
  // Read at most the limit plus one byte: a file growing while it is read is caught too.
  std::string text(static_cast<std::size_t>(st.st_size), '\0');
  std::size_t have = 0;
  while (true) {
    if (have == text.size()) {
      if (text.size() > cdm_max_bytes) break;
      text.resize(std::min(cdm_max_bytes + 1, std::max<std::size_t>(2 * text.size(), 4096)));
    }
    const ssize_t n = ::read(fd, &text[have], text.size() - have);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw io_error("cannot read CDM file '" + path + "': " + std::strerror(errno));
    }
    if (n == 0) break;
    have += static_cast<std::size_t>(n);
  }
  text.resize(have);
  if (text.size() > cdm_max_bytes)
    throw io_error("cannot read CDM file '" + path + "': more than the " + std::to_string(cdm_max_bytes) +
                   "-byte limit of one CDM (the file grew while it was read)");
  return parse_cdm(text, path);
}

}  // namespace cavoid
