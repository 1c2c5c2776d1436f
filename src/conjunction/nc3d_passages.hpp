#pragma once
// Internal to nc3d.cpp: the passages of the mean relative position through the combined
// position uncertainty within the encounter segment (Alfano cases 1 and 2).
#include <vector>

#include "cavoid/conjunction/collision_rate.hpp"

namespace cavoid::nc3d_detail {

/// A stretch [begin_s, end_s] of the encounter segment (times from TCA) where the
/// widened Mahalanobis distance of the mean relative position comes within reach of its
/// smallest value, with the scan times inside it.
struct Passage {
  double begin_s = 0.0, end_s = 0.0;
  std::vector<double> times_s;
  bool touches_segment_end = false;
};

/// Scans md2(t) = r_u^T (A + R^2 I)^-1 r_u of the mean relative position r_u(t) and the
/// combined position covariance A(t) (both linearised at the objects' means) at `points`
/// times across [t0, t1], and returns the runs of scan points with md2 <= min md2 +
/// md2_reach, each flagged when it contains the first or last scan point.
std::vector<Passage> scan_passages(const EquinoctialGaussian& g1, const EquinoctialGaussian& g2, double hbr_m,
                                   double mu_m3ps2, double t0, double t1, int points, double md2_reach);

}  // namespace cavoid::nc3d_detail
