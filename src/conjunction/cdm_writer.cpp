// Writing a CDM as KVN, in the standard's keyword order, so that parse_cdm reads back the
// same record.

#include <charconv>
#include <cmath>
#include <string>

#include "cavoid/conjunction/cdm.hpp"
#include "cavoid/core/errors.hpp"
#include "cdm_keywords.hpp"

namespace cavoid {
namespace {

constexpr std::size_t key_width = 36;

class KvnWriter {
 public:
  void comment(const std::string& text) {
    check_text("COMMENT", text, true);
    out_ += "COMMENT";
    if (!text.empty()) out_ += " " + text;
    out_ += "\n";
  }
  void text(std::string_view key, const std::string& value) {
    if (value.empty()) return;  // empty typed strings are absent keywords
    check_text(key, value, false);
    line(key, value, "");
  }
  void number(std::string_view key, double value, std::string_view unit) {
    if (!std::isfinite(value)) {
      throw invalid_argument("write_cdm_kvn: " + std::string(key) + " is not finite");
    }
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, value);  // shortest exact form
    line(key, std::string(buf, r.ptr), unit);
  }
  void entry(const CdmEntry& e) {
    check_text(e.key, e.key, false);
    check_text(e.key, e.value, false);
    check_text(e.key, e.unit, false);
    line(e.key, e.value, e.unit);
  }
  void block(const CdmBlock& b) {
    for (const auto& c : b.comments) comment(c);
  }
  void entries(const CdmBlock& b) {
    for (const auto& e : b.entries) entry(e);
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;

  void line(std::string_view key, const std::string& value, std::string_view unit) {
    std::string l(key);
    if (l.size() < key_width) l.resize(key_width, ' ');
    l += " = " + value;
    if (!unit.empty()) l += " [" + std::string(unit) + "]";
    out_ += l + "\n";
  }
  static void check_text(std::string_view key, const std::string& value, bool comment) {
    for (unsigned char c : value) {
      // Non-ASCII bytes in free text are written as read (the reader accepts them with a warning).
      if ((c < 0x20 && c != '\t') || c == 0x7F) {
        throw invalid_argument("write_cdm_kvn: " + std::string(key) +
                               " holds a character a KVN line cannot (line break or control)");
      }
    }
    if (!comment && (value.find_first_of("[]") != std::string::npos)) {
      throw invalid_argument("write_cdm_kvn: " + std::string(key) + " = '" + value +
                             "' holds a bracket, which would read back as a unit");
    }
  }
};

void write_object(KvnWriter& w, const CdmObject& o) {
  if (o.object != "OBJECT1" && o.object != "OBJECT2") {
    throw invalid_argument("write_cdm_kvn: OBJECT = '" + o.object + "', expected OBJECT1 or OBJECT2");
  }
  if (o.ref_frame.empty()) throw invalid_argument("write_cdm_kvn: " + o.object + " has no REF_FRAME");
  w.block(o.metadata);
  w.text("OBJECT", o.object);
  w.text("OBJECT_DESIGNATOR", o.object_designator);
  w.text("CATALOG_NAME", o.catalog_name);
  w.text("OBJECT_NAME", o.object_name);
  w.text("INTERNATIONAL_DESIGNATOR", o.international_designator);
  w.text("EPHEMERIS_NAME", o.ephemeris_name);
  w.text("COVARIANCE_METHOD", o.covariance_method);
  w.text("MANEUVERABLE", o.maneuverable);
  w.text("REF_FRAME", o.ref_frame);
  w.entries(o.metadata);

  w.block(o.od_parameters);
  w.entries(o.od_parameters);

  w.block(o.additional_parameters);
  w.entries(o.additional_parameters);
  if (o.hbr_m) w.number("HBR", *o.hbr_m, "m");

  w.block(o.state_vector);
  static constexpr const char* pos[] = {"X", "Y", "Z"};
  static constexpr const char* vel[] = {"X_DOT", "Y_DOT", "Z_DOT"};
  for (int i = 0; i < 3; ++i) w.number(pos[i], o.position_km[i], "km");
  for (int i = 0; i < 3; ++i) w.number(vel[i], o.velocity_kmps[i], "km/s");
  w.entries(o.state_vector);

  w.block(o.covariance_block);
  const bool rows[3] = {o.has_drag_row, o.has_srp_row, o.has_thrust_row};
  for (int row = 0; row < cdm_covariance_max_rows; ++row) {
    if (row >= cdm_covariance_obligatory_rows && !rows[row - cdm_covariance_obligatory_rows]) continue;
    for (int col = 0; col <= row; ++col) {
      w.number(cdm_detail::covariance_key(row, col), o.covariance(row, col), cdm_detail::covariance_unit(row, col));
    }
  }
  w.entries(o.covariance_block);

  w.block(o.covariance_extra);
  w.entries(o.covariance_extra);
}

}  // namespace

std::string write_cdm_kvn(const Cdm& cdm) {
  if (cdm.version.empty()) throw invalid_argument("write_cdm_kvn: CCSDS_CDM_VERS is empty");
  if (cdm.tca.empty()) throw invalid_argument("write_cdm_kvn: TCA is empty");
  KvnWriter w;
  w.text("CCSDS_CDM_VERS", cdm.version);
  w.block(cdm.header);
  w.text("CREATION_DATE", cdm.creation_date);
  w.text("ORIGINATOR", cdm.originator);
  w.text("MESSAGE_FOR", cdm.message_for);
  w.text("MESSAGE_ID", cdm.message_id);
  w.entries(cdm.header);

  w.block(cdm.relative);
  w.text("TCA", cdm.tca);
  if (cdm.miss_distance_m) w.number("MISS_DISTANCE", *cdm.miss_distance_m, "m");
  if (cdm.relative_speed_mps) w.number("RELATIVE_SPEED", *cdm.relative_speed_mps, "m/s");
  static constexpr const char* axes[] = {"R", "T", "N"};
  if (cdm.relative_position_rtn_m) {
    for (int i = 0; i < 3; ++i) {
      w.number(std::string("RELATIVE_POSITION_") + axes[i], (*cdm.relative_position_rtn_m)[i], "m");
    }
  }
  if (cdm.relative_velocity_rtn_mps) {
    for (int i = 0; i < 3; ++i) {
      w.number(std::string("RELATIVE_VELOCITY_") + axes[i], (*cdm.relative_velocity_rtn_mps)[i], "m/s");
    }
  }
  if (cdm.collision_probability) w.number("COLLISION_PROBABILITY", *cdm.collision_probability, "");
  w.text("COLLISION_PROBABILITY_METHOD", cdm.collision_probability_method);
  w.entries(cdm.relative);

  write_object(w, cdm.object1);
  write_object(w, cdm.object2);
  return w.take();
}

}  // namespace cavoid
