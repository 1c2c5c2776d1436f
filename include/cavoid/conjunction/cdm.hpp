#pragma once
/// @file cdm.hpp
/// CCSDS Conjunction Data Messages (CDM, CCSDS 508.0-B-1 "version 1.0", and the version 2.0
/// draft): a full-fidelity record of one message, its KVN and XML readers, a KVN writer, and
/// the conversion to the inertial, SI `Conjunction` that the Pc code consumes.
///
/// The readers treat their input as untrusted: every failure is a cavoid::invalid_argument
/// whose message starts `<source>:<line>: <KEY>`; nothing else escapes (an unreadable file is
/// a cavoid::io_error). What the standard does not allow but real files contain is accepted
/// with a note in Cdm::warnings; docs/cdm.md lists both.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cavoid/conjunction/conjunction.hpp"
#include "cavoid/core/eigen_types.hpp"

namespace cavoid {

/// One keyword = value [unit] line that cavoid keeps but does not interpret (OD parameters,
/// most additional parameters, CDM 2.0 screening data...). Numeric keywords were checked
/// to hold a finite number in the standard's unit (or the literal NaN where real files put
/// it in OD parameters, with a warning).
struct CdmEntry {
  std::string key;
  /// The value as written, blanks around it removed.
  std::string value;
  /// The unit as written between brackets, without them ("" if none was given).
  std::string unit;
  /// Line of the source where it was read (0 if built in code). Not compared by ==.
  int line = 0;
};
bool operator==(const CdmEntry& a, const CdmEntry& b);
inline bool operator!=(const CdmEntry& a, const CdmEntry& b) { return !(a == b); }

/// A group of keywords of the message (a "block" of the standard): its COMMENT lines and
/// the keywords cavoid does not give a typed field, in the order read.
struct CdmBlock {
  std::vector<std::string> comments;
  std::vector<CdmEntry> entries;
  /// The entry with this key, or nullptr.
  const CdmEntry* find(std::string_view key) const;
};
bool operator==(const CdmBlock& a, const CdmBlock& b);

/// Covariance rows of the CDM's RTN covariance: R, T, N, RDOT, TDOT, NDOT (obligatory),
/// then DRG, SRP, THR (optional; kept, not used for Pc).
inline constexpr int cdm_covariance_obligatory_rows = 6;
inline constexpr int cdm_covariance_max_rows = 9;
using CdmCovariance = Eigen::Matrix<double, cdm_covariance_max_rows, cdm_covariance_max_rows>;

/// One object's segment (OBJECT1 or OBJECT2): metadata, OD parameters, additional
/// parameters, state vector and covariance.
struct CdmObject {
  /// "OBJECT1" or "OBJECT2".
  std::string object;
  std::string object_designator;
  std::string catalog_name;
  std::string object_name;
  std::string international_designator;
  std::string ephemeris_name;
  std::string covariance_method;
  std::string maneuverable;
  /// REF_FRAME as written (checked by conjunction_from_cdm, not by the reader).
  std::string ref_frame;
  /// Metadata comments and the other metadata keywords (GRAVITY_MODEL, ..., CDM 2.0 ones).
  CdmBlock metadata;
  /// OD parameters (TIME_LASTOB_START ... WEIGHTED_RMS): all kept as entries.
  CdmBlock od_parameters;
  /// Additional parameters (AREA_PC, CD_AREA_OVER_MASS, SEDR, ...), except HBR.
  CdmBlock additional_parameters;
  /// CDM 2.0 HBR keyword of the additional parameters [m].
  std::optional<double> hbr_m;
  /// State vector at TCA in REF_FRAME, in the message's units: [km], [km/s].
  Vector3d position_km = Vector3d::Zero();
  Vector3d velocity_kmps = Vector3d::Zero();
  CdmBlock state_vector;
  /// Symmetric RTN covariance [m**2, m**2/s, m**2/s**2, m**3/kg, ...]. The 6x6 block is
  /// always present; row/column 7 (DRG), 8 (SRP), 9 (THR) only where the flags say so,
  /// zero otherwise.
  CdmCovariance covariance = CdmCovariance::Zero();
  bool has_drag_row = false;
  bool has_srp_row = false;
  bool has_thrust_row = false;
  CdmBlock covariance_block;
  /// CDM 2.0 keywords after the RTN covariance (XYZ or sigma/eigenvector covariance,
  /// additional covariance metadata): kept, not interpreted.
  CdmBlock covariance_extra;
  /// Lines where OBJECT and REF_FRAME were read (0 if built in code). Not compared by ==.
  int object_line = 0;
  int ref_frame_line = 0;

  Matrix6d covariance_rtn_6x6() const { return covariance.topLeftCorner<6, 6>(); }
};
bool operator==(const CdmObject& a, const CdmObject& b);

/// One CDM, as written (units of the message, not SI).
struct Cdm {
  /// Where it came from (file path or the name given to parse_cdm). Not compared by ==.
  std::string source;
  /// CCSDS_CDM_VERS as written: "1.0" or "2.0" (other 1.x/2.x accepted with a warning).
  std::string version;
  std::string creation_date;
  std::string originator;
  std::string message_for;
  std::string message_id;
  /// Header comments and other header keywords (CDM 2.0 CLASSIFICATION...).
  CdmBlock header;
  /// TCA as written (UTC; calendar 2023-06-13T00:19:23.000 or day-of-year 2023-164T00:19:23.000).
  std::string tca;
  /// Relative data at TCA as the message gives them [m], [m/s], object 2 relative to
  /// object 1 in object 1's RTN frame.
  std::optional<double> miss_distance_m;
  std::optional<double> relative_speed_mps;
  std::optional<Vector3d> relative_position_rtn_m;
  std::optional<Vector3d> relative_velocity_rtn_mps;
  std::optional<double> collision_probability;
  std::string collision_probability_method;
  /// Relative-metadata comments and the other relative keywords (screening data...).
  CdmBlock relative;
  CdmObject object1, object2;
  /// Combined hard-body radius [m] from a `COMMENT HBR = 10 [m]` line anywhere in the
  /// message (CARA's style; a unitless value is taken as metres with a warning). Derived
  /// from the comments, which are kept as they are.
  std::optional<double> hbr_comment_m;
  /// What was accepted although the standard does not allow it (not compared by ==).
  std::vector<std::string> warnings;
  /// Line of TCA (0 if built in code). Not compared by ==.
  int tca_line = 0;
};
/// Content equality: every value, unit and comment; not source, line numbers or warnings.
bool operator==(const Cdm& a, const Cdm& b);
inline bool operator!=(const Cdm& a, const Cdm& b) { return !(a == b); }

/// The largest CDM read, in bytes: 16 MiB, some thousand times a real message (a few kB, the
/// largest CDM 2.0 with every optional block well under 100 kB), so that a device, a runaway
/// file or a hostile one cannot exhaust memory: reading costs at most a few times this.
inline constexpr std::size_t cdm_max_bytes = std::size_t{16} << 20;

/// Parses a CDM held in memory, KVN or XML (detected from the first non-blank character).
/// `source_name` is used in messages. Throws cavoid::invalid_argument naming source, line
/// and keyword for what is really wrong (see docs/cdm.md), and for a text longer than
/// cdm_max_bytes.
Cdm parse_cdm(std::string_view text, const std::string& source_name);

/// Reads and parses a CDM file. cavoid::io_error if it cannot be read, is not a regular file
/// (a directory, FIFO, socket or device such as /dev/zero: refused from its type, checked
/// before reading and without blocking in open()), or is longer than cdm_max_bytes.
Cdm read_cdm_file(const std::string& path);

/// The conjunction in SI units and an inertial frame: km -> m, km/s -> m/s; REF_FRAME
/// EME2000, GCRF or ICRF taken as inertial; ITRF (any ITRF realisation) made inertial in
/// velocity, v + omega_E x r with omega_E = 7.292115e-5 rad/s about z (the Pc geometry is
/// invariant under the common rotation, not under the frame's spin). Both objects must be
/// in the same frame. HBR from the CDM 2.0 HBR keywords and from `COMMENT HBR = ...` lines.
/// Warnings of the message are carried over, plus one if MISS_DISTANCE or RELATIVE_SPEED
/// disagree with the states. Throws cavoid::invalid_argument for another frame.
Conjunction conjunction_from_cdm(const Cdm& cdm);

/// read_cdm_file then conjunction_from_cdm.
Conjunction read_conjunction(const std::string& path);

/// Writes a KVN CDM: parse_cdm(write_cdm_kvn(x)) == x (numbers printed in the shortest
/// form that reads back exactly). Comments and kept entries are written at the start /
/// end of their block. Throws cavoid::invalid_argument if a number is not finite or a
/// string would not read back (line break, empty OBJECT...).
std::string write_cdm_kvn(const Cdm& cdm);

/// Sets MISS_DISTANCE, RELATIVE_SPEED and RELATIVE_POSITION/VELOCITY_R/T/N from the two
/// state vectors (object 2 relative to object 1, in object 1's RTN frame built from its
/// inertial state, as conjunction_from_cdm makes it): for writing a predicted message
/// after changing a state. Throws what conjunction_from_cdm throws.
void recompute_relative_state(Cdm& cdm);

/// Earth's rotation rate used for ITRF states [rad/s] (IERS / WGS-84 value).
inline constexpr double earth_rotation_rate_radps = 7.292115e-5;

}  // namespace cavoid
