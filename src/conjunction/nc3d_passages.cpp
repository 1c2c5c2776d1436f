// The encounter segment's passages for Nc3D's window; see nc3d_passages.hpp.
#include "nc3d_passages.hpp"

#include <Eigen/LU>
#include <algorithm>

namespace cavoid::nc3d_detail {
namespace {

/// md2 at t of the means' relative position in A(t) + R^2 I (the combined position
/// covariance widened by the HBR sphere, so a degenerate A does not hide a passage).
double widened_md2(const EquinoctialGaussian& g1, const EquinoctialGaussian& g2, double hbr_m, double mu, double t) {
  const EquinoctialPropagation p1 = propagate_equinoctial(g1.mean, t, mu);
  const EquinoctialPropagation p2 = propagate_equinoctial(g2.mean, t, mu);
  const Matrix3d a = (p1.jacobian * g1.covariance * p1.jacobian.transpose()).topLeftCorner<3, 3>() +
                     (p2.jacobian * g2.covariance * p2.jacobian.transpose()).topLeftCorner<3, 3>() +
                     hbr_m * hbr_m * Matrix3d::Identity();
  const Vector3d r = p2.state.head<3>() - p1.state.head<3>();
  return r.dot(a.inverse() * r);
}

}  // namespace

std::vector<Passage> scan_passages(const EquinoctialGaussian& g1, const EquinoctialGaussian& g2, double hbr_m,
                                   double mu_m3ps2, double t0, double t1, int points, double md2_reach) {
  std::vector<double> ts(points), md2(points);
  for (int i = 0; i < points; ++i) {
    ts[i] = t0 + (t1 - t0) * i / (points - 1);
    md2[i] = widened_md2(g1, g2, hbr_m, mu_m3ps2, ts[i]);
  }
  const double cut = *std::min_element(md2.begin(), md2.end()) + md2_reach;
  std::vector<Passage> out;
  for (int i = 0; i < points; ++i) {
    if (!(md2[i] <= cut)) continue;
    if (i == 0 || !(md2[i - 1] <= cut)) out.emplace_back();
    Passage& p = out.back();
    p.times_s.push_back(ts[i]);
    if (i == 0 || i == points - 1) p.touches_segment_end = true;
  }
  for (Passage& p : out) {
    p.begin_s = p.times_s.front();
    p.end_s = p.times_s.back();
  }
  return out;
}

}  // namespace cavoid::nc3d_detail
