// The collision rate of Nc3D tabulated against time, for checking its quadratures outside
// the library (bench/nc3d_cara_quadrature.py: a Lebedev sphere rule and a CARA-style
// refined trapezoid). Not a test.
//   cavoid-bench-nc-rate-table CDM HBR_M N [T0_S T1_S]
// Header lines (starting with '#'): nc, the window, Coppola's bounds and the encounter
// segment [s from TCA], and whether the frame was turned. Then N rows, times evenly spaced
// over [T0, T1] (default Nc3D's window): t [s], cavoid's rate [1/s], the linearised relative
// mean (r_u [m], v_u [m/s], inertial, after the frame turn) and its 6x6 covariance
// (column-major [m^2, m^2/s, m^2/s^2]), as used by collision_rate().
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "../src/conjunction/orbit_pair_inputs.hpp"
#include "cavoid/conjunction/cdm.hpp"
#include "cavoid/conjunction/collision_rate.hpp"
#include "cavoid/conjunction/nc3d.hpp"
#include "cavoid/core/errors.hpp"

using namespace cavoid;

namespace {

void print_row(double t, const LinearisedEncounter& lin, double rate) {
  std::printf("%.17g %.17g", t, rate);
  for (int k = 0; k < 6; ++k) std::printf(" %.17g", lin.relative_mean(k));
  for (int k = 0; k < 36; ++k) std::printf(" %.17g", lin.relative_covariance(k));
  std::printf("\n");
}

}  // namespace

int run(int argc, char** argv) {
  if (argc != 4 && argc != 6) {
    std::fprintf(stderr, "usage: cavoid-bench-nc-rate-table CDM HBR_M N [T0_S T1_S]\n");
    return 2;
  }
  const double hbr = std::atof(argv[2]);
  const int n = std::atoi(argv[3]);
  if (!(hbr > 0.0) || n < 2) {
    std::fprintf(stderr, "cavoid-bench-nc-rate-table: HBR_M '%s' must be a number > 0 and N '%s' an integer >= 2\n",
                 argv[2], argv[3]);
    return 2;
  }
  const Conjunction c = read_conjunction(argv[1]);
  Vector6d x1, x2;
  x1 << c.object1.r_m, c.object1.v_mps;
  x2 << c.object2.r_m, c.object2.v_mps;
  Matrix6d p1 = covariance_rtn_to_inertial(c.object1), p2 = covariance_rtn_to_inertial(c.object2);
  const Nc3dOptions o;
  const Nc3dResult r = nc3d(x1, p1, x2, p2, hbr, o);
  const double lo = argc == 6 ? std::atof(argv[4]) : r.t_begin_s;
  const double hi = argc == 6 ? std::atof(argv[5]) : r.t_end_s;
  std::printf("# nc %.10e window %.9g %.9g rot %d coppola %.9g %.9g\n", r.nc, lo, hi, r.frame_rotated ? 1 : 0,
              r.coppola.tau0_s, r.coppola.tau1_s);
  std::printf("# segment %.9g %.9g\n", r.segment_begin_s, r.segment_end_s);
  detail::rotate_off_retrograde(x1, p1, x2, p2);
  const auto g1 = equinoctial_gaussian(x1, p1, o.mu_m3ps2);
  const auto g2 = equinoctial_gaussian(x2, p2, o.mu_m3ps2);
  if (!g1 || !g2) {
    std::fprintf(stderr, "cavoid-bench-nc-rate-table: unbound orbit\n");
    return 4;
  }
  for (int i = 0; i < n; ++i) {
    const double t = lo + (hi - lo) * i / (n - 1);
    const LinearisedEncounter lin = linearise_encounter(t, *g1, *g2, hbr, o.mu_m3ps2, o.overlap);
    const double rate =
        lin.converged ? collision_rate(lin.relative_mean, lin.relative_covariance, hbr, o.rate).rate_per_s : 0.0;
    print_row(t, lin, rate);
  }
  return 0;
}

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const cavoid::invalid_argument& e) {
    std::fprintf(stderr, "cavoid-bench-nc-rate-table: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cavoid-bench-nc-rate-table: %s\n", e.what());
    return 1;
  }
}
