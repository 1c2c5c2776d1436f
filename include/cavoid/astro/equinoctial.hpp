#pragma once
/// @file equinoctial.hpp
/// Prograde equinoctial orbital elements E = (n, af, ag, chi, psi, lambda_M) of a bound
/// two-body orbit (Broucke & Cefola 1972; the set and the retrograde factor fr = +1 of
/// Vallado & Alfano, AAS 15-537, 2015, which Hall's 3-D Nc uses, JSR 58(3), 2021):
///   n        mean motion sqrt(mu / a^3) [rad/s]
///   af, ag   eccentricity vector on the equinoctial axes f, g (e cos(w + W), e sin(w + W))
///   chi, psi tan(i/2) sin(W), tan(i/2) cos(W)
///   lambda_M mean longitude M + w + W [rad]
/// Two-body motion changes only lambda_M = lambda_M0 + n t, which is why a Gaussian in E
/// stays Gaussian in time (Hall 2021, Sec. III) and the Cartesian PDF becomes curved.
///
/// Re-derived (not copied): the axes from the orbit normal w_hat = (2 chi, -2 psi,
/// 1 - chi^2 - psi^2) / (1 + chi^2 + psi^2), f and g from the same Rodrigues form; the
/// position in the (f, g) plane from the eccentric longitude F, lambda_M = F + ag cos F -
/// af sin F (the generalised Kepler equation), r = a (1 - af cos F - ag sin F), with
/// beta = 1 / (1 + sqrt(1 - af^2 - ag^2)):
///   X = a [(1 - ag^2 beta) cos F + af ag beta sin F - af]
///   Y = a [(1 - af^2 beta) sin F + af ag beta cos F - ag]
/// and the velocity from dF/dt = n a / r. The state is templated on the scalar so that the
/// Jacobian dX/dE is exact to rounding by the complex step, dX/dE_k = Im X(E + i h e_k) / h.
///
/// Singular for e >= 1 and for i = 180 deg (chi, psi infinite); callers rotate the frame
/// for near-retrograde orbits (conjunction/nc3d.hpp does).

#include <Eigen/Geometry>
#include <cmath>
#include <complex>
#include <optional>

#include "cavoid/core/constants.hpp"
#include "cavoid/core/eigen_types.hpp"

namespace cavoid {

/// Elements in the order (n [rad/s], af, ag, chi, psi, lambda_M [rad]).
using EquinoctialElements = Vector6d;

namespace detail {

inline double real_part(double x) { return x; }
inline double real_part(const std::complex<double>& x) { return x.real(); }

}  // namespace detail

/// Elements of the orbit through (r [m], v [m/s]) for mu [m^3/s^2] > 0, lambda_M in
/// [0, 2 pi). Empty for an unbound orbit (a <= 0 or e >= 1) or an orbit within 1e-10 of
/// i = 180 deg (1 + w_hat_z <= 1e-10), where the prograde set is undefined.
inline std::optional<EquinoctialElements> equinoctial_from_cartesian(const Vector3d& r_m, const Vector3d& v_mps,
                                                                     double mu_m3ps2) {
  const double r = r_m.norm();
  const double v2 = v_mps.squaredNorm();
  const double a = mu_m3ps2 * r / (2.0 * mu_m3ps2 - v2 * r);  // vis-viva
  if (!(a > 0.0) || !std::isfinite(a)) return std::nullopt;
  const Vector3d h = r_m.cross(v_mps);
  const Vector3d e_vec = ((v2 - mu_m3ps2 / r) * r_m - r_m.dot(v_mps) * v_mps) / mu_m3ps2;
  if (!(e_vec.squaredNorm() < 1.0)) return std::nullopt;
  const Vector3d w = h / h.norm();
  if (!(1.0 + w.z() > 1e-10)) return std::nullopt;
  const double chi = w.x() / (1.0 + w.z());
  const double psi = -w.y() / (1.0 + w.z());
  const double c = 1.0 + chi * chi + psi * psi;
  const Vector3d f(1.0 - chi * chi + psi * psi, 2.0 * chi * psi, -2.0 * chi);
  const Vector3d g(2.0 * chi * psi, 1.0 + chi * chi - psi * psi, 2.0 * psi);
  const double af = f.dot(e_vec) / c, ag = g.dot(e_vec) / c;
  if (!(af * af + ag * ag < 1.0)) return std::nullopt;
  const double x = f.dot(r_m) / c, y = g.dot(r_m) / c;
  const double s = std::sqrt(1.0 - af * af - ag * ag);
  const double beta = 1.0 / (1.0 + s);
  // Inverting X(F), Y(F) above for cos F and sin F.
  const double sin_f = ag + ((1.0 - ag * ag * beta) * y - af * ag * beta * x) / (a * s);
  const double cos_f = af + ((1.0 - af * af * beta) * x - af * ag * beta * y) / (a * s);
  const double big_f = std::atan2(sin_f, cos_f);
  double lambda = big_f + ag * cos_f - af * sin_f;
  lambda = std::fmod(lambda, 2.0 * constants::pi);
  if (lambda < 0.0) lambda += 2.0 * constants::pi;
  EquinoctialElements e;
  e << std::sqrt(mu_m3ps2 / (a * a * a)), af, ag, chi, psi, lambda;
  return e;
}

/// Position [m] and velocity [m/s] (stacked) of elements E for mu [m^3/s^2]. Scalar may be
/// double or std::complex<double> (complex step). The caller guarantees a bound orbit
/// (n > 0, af^2 + ag^2 < 1).
template <class Scalar>
Vector6<Scalar> cartesian_from_equinoctial(const Vector6<Scalar>& e, double mu_m3ps2) {
  using std::cos;
  using std::pow;
  using std::sin;
  using std::sqrt;
  const Scalar n = e(0), af = e(1), ag = e(2), chi = e(3), psi = e(4), lambda = e(5);
  const Scalar a = pow(Scalar(mu_m3ps2) / (n * n), 1.0 / 3.0);
  // Generalised Kepler equation lambda = F + ag cos F - af sin F by Newton from F = lambda
  // (the slope r / a >= 1 - e > 0; the iteration converges quickly for the eccentricities
  // of Earth orbits met in conjunctions). Two more steps after the real part settles bring
  // the complex-step part to convergence too (Newton is quadratic for both).
  Scalar big_f = lambda;
  int settled = 0;
  for (int it = 0; it < 60 && settled < 2; ++it) {
    const Scalar residual = big_f + ag * cos(big_f) - af * sin(big_f) - lambda;
    const Scalar slope = Scalar(1.0) - ag * sin(big_f) - af * cos(big_f);
    const Scalar step = residual / slope;
    big_f -= step;
    if (std::abs(detail::real_part(step)) <= 1e-15 * (1.0 + std::abs(detail::real_part(big_f)))) ++settled;
  }
  const Scalar cf = cos(big_f), sf = sin(big_f);
  const Scalar s = sqrt(Scalar(1.0) - af * af - ag * ag);
  const Scalar beta = Scalar(1.0) / (Scalar(1.0) + s);
  const Scalar x = a * ((Scalar(1.0) - ag * ag * beta) * cf + af * ag * beta * sf - af);
  const Scalar y = a * ((Scalar(1.0) - af * af * beta) * sf + af * ag * beta * cf - ag);
  const Scalar r = a * (Scalar(1.0) - af * cf - ag * sf);
  const Scalar k = n * a * a / r;
  const Scalar xd = k * (af * ag * beta * cf - (Scalar(1.0) - ag * ag * beta) * sf);
  const Scalar yd = k * ((Scalar(1.0) - af * af * beta) * cf - af * ag * beta * sf);
  const Scalar c = Scalar(1.0) + chi * chi + psi * psi;
  const Vector3<Scalar> f(Scalar(1.0) - chi * chi + psi * psi, Scalar(2.0) * chi * psi, Scalar(-2.0) * chi);
  const Vector3<Scalar> g(Scalar(2.0) * chi * psi, Scalar(1.0) + chi * chi - psi * psi, Scalar(2.0) * psi);
  Vector6<Scalar> state;
  state.template head<3>() = (x * f + y * g) / c;
  state.template tail<3>() = (xd * f + yd * g) / c;
  return state;
}

/// Two-body state t seconds after the epoch of elements e0 (lambda_M advanced by n t), and
/// the Jacobian dX(t) / dE0 [6x6] by the complex step (exact to rounding: no differencing).
struct EquinoctialPropagation {
  Vector6d state;
  Matrix6d jacobian;
};

inline EquinoctialPropagation propagate_equinoctial(const EquinoctialElements& e0, double t_s, double mu_m3ps2) {
  using Complex = std::complex<double>;
  // Any h far below the elements' scales works: the complex step has no cancellation.
  constexpr double h = 1e-30;
  EquinoctialPropagation out;
  EquinoctialElements et = e0;
  et(5) += e0(0) * t_s;
  out.state = cartesian_from_equinoctial<double>(et, mu_m3ps2);
  for (int k = 0; k < 6; ++k) {
    Vector6<Complex> ec = e0.cast<Complex>();
    ec(k) += Complex(0.0, h);
    ec(5) += ec(0) * t_s;
    const Vector6<Complex> x = cartesian_from_equinoctial<Complex>(ec, mu_m3ps2);
    for (int i = 0; i < 6; ++i) out.jacobian(i, k) = x(i).imag() / h;
  }
  return out;
}

}  // namespace cavoid
