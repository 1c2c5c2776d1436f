#pragma once
/// @file oem.hpp
/// CCSDS Orbit Ephemeris Message 2.0 (CCSDS 502.0-B-2), KVN: one segment, EME2000 (or the
/// frame given), UTC, positions [km] and velocities [km/s] with 12 significant digits after
/// the point of the km (micrometres), as screening services take it.

#include <ostream>
#include <string>
#include <vector>

#include "cavoid/avoidance/manoeuvred_ephemeris.hpp"

namespace cavoid {

struct OemHeader {
  std::string originator = "cavoid";
  std::string object_name;
  std::string object_id;
  std::string ref_frame = "EME2000";
  /// The CDM's TCA (UTC, ISO or day-of-year form): epochs are TCA + t_from_tca_s.
  std::string tca_utc;
  /// COMMENT lines of the metadata (the burn, the dynamics...).
  std::vector<std::string> comments;
  /// CREATION_DATE (UTC, ISO); the writer does not read the clock.
  std::string creation_date = "2000-01-01T00:00:00";
};

/// Seconds from 2000-01-01T00:00:00 UTC as YYYY-MM-DDThh:mm:ss.ssssss (no leap seconds, as
/// utc_seconds_since_2000).
std::string format_utc_since_2000(double seconds);

/// Writes the OEM. Throws cavoid::invalid_argument for an empty ephemeris, a non-finite state,
/// or a header string with a line break.
void write_oem_kvn(std::ostream& out, const OemHeader& header, const std::vector<EphemerisPoint>& points);

}  // namespace cavoid
