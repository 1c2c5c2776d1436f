// CCSDS OEM 2.0 KVN writer; see oem.hpp.
#include "cavoid/io/oem.hpp"

#include <cmath>
#include <cstdio>

#include "cavoid/conjunction/utc_time.hpp"
#include "cavoid/core/errors.hpp"

namespace cavoid {
namespace {

void check_line(const std::string& what, const std::string& s) {
  if (s.find_first_of("\r\n") != std::string::npos) throw invalid_argument("OEM " + what + " contains a line break");
}

/// Civil date from days since 1970-01-01 (Howard Hinnant's days_from_civil inverse).
void civil_from_days(long z, long& y, unsigned& m, unsigned& d) {
  z += 719468;
  const long era = (z >= 0 ? z : z - 146096) / 146097;
  const unsigned doe = static_cast<unsigned>(z - era * 146097);
  const unsigned yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  y = static_cast<long>(yoe) + era * 400;
  const unsigned doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const unsigned mp = (5 * doy + 2) / 153;
  d = doy - (153 * mp + 2) / 5 + 1;
  m = mp < 10 ? mp + 3 : mp - 9;
  y += m <= 2;
}

}  // namespace

std::string format_utc_since_2000(double seconds) {
  detail::require_finite("UTC seconds since 2000", seconds);
  // Microseconds, rounded once, so that 59.9999996 s does not print as 60.000000.
  const long long us = std::llround(seconds * 1e6);
  const long long per_day = 86400LL * 1000000LL;
  long long day = us / per_day, rem = us % per_day;
  if (rem < 0) rem += per_day, --day;
  long y;
  unsigned m, d;
  civil_from_days(static_cast<long>(day) + 10957, y, m, d);  // 2000-01-01 is day 10957 of 1970
  const long long sec = rem / 1000000, micro = rem % 1000000;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%04ld-%02u-%02uT%02lld:%02lld:%02lld.%06lld", y, m, d, sec / 3600, (sec / 60) % 60,
                sec % 60, micro);
  return buf;
}

void write_oem_kvn(std::ostream& out, const OemHeader& h, const std::vector<EphemerisPoint>& points) {
  if (points.empty()) throw invalid_argument("OEM: the ephemeris is empty");
  for (const auto* s : {&h.originator, &h.object_name, &h.object_id, &h.ref_frame, &h.tca_utc, &h.creation_date})
    check_line("header field", *s);
  for (const auto& c : h.comments) check_line("COMMENT", c);
  const double tca = utc_seconds_since_2000(h.tca_utc);
  out << "CCSDS_OEM_VERS = 2.0\n";
  out << "CREATION_DATE = " << h.creation_date << "\n";
  out << "ORIGINATOR = " << h.originator << "\n\n";
  out << "META_START\n";
  for (const auto& c : h.comments) out << "COMMENT " << c << "\n";
  out << "OBJECT_NAME = " << (h.object_name.empty() ? "UNKNOWN" : h.object_name) << "\n";
  out << "OBJECT_ID = " << (h.object_id.empty() ? "UNKNOWN" : h.object_id) << "\n";
  out << "CENTER_NAME = EARTH\n";
  out << "REF_FRAME = " << h.ref_frame << "\n";
  out << "TIME_SYSTEM = UTC\n";
  out << "START_TIME = " << format_utc_since_2000(tca + points.front().t_from_tca_s) << "\n";
  out << "STOP_TIME = " << format_utc_since_2000(tca + points.back().t_from_tca_s) << "\n";
  out << "META_STOP\n\n";
  char buf[256];
  for (const auto& p : points) {
    for (int i = 0; i < 3; ++i) {
      detail::require_finite("OEM position [m]", p.state.r_m(i));
      detail::require_finite("OEM velocity [m/s]", p.state.v_mps(i));
    }
    const Vector3d r = p.state.r_m / 1000.0, v = p.state.v_mps / 1000.0;
    std::snprintf(buf, sizeof buf, "%s %.9f %.9f %.9f %.12f %.12f %.12f\n",
                  format_utc_since_2000(tca + p.t_from_tca_s).c_str(), r(0), r(1), r(2), v(0), v(1), v(2));
    out << buf;
  }
}

}  // namespace cavoid
