// Point-mass + J2 gravity, its gradient, and CVODE propagation; see gravity.hpp.
#include "cavoid/astro/gravity.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "cavoid/core/errors.hpp"

namespace cavoid {

void GravityModel::validate() const {
  detail::require_positive("mu_m3ps2", mu_m3ps2);
  detail::require_non_negative("J2", j2);
  detail::require_positive("equatorial radius [m]", radius_m);
}

namespace {

inline void acceleration(const GravityModel& g, const double* r, double* a) {
  const double x = r[0], y = r[1], z = r[2];
  const double r2 = x * x + y * y + z * z, rn = std::sqrt(r2);
  const double mu_r3 = g.mu_m3ps2 / (r2 * rn);
  const double k = -1.5 * g.j2 * g.mu_m3ps2 * g.radius_m * g.radius_m / (r2 * r2 * rn);  // -(3/2) J2 mu R^2 / r^5
  const double s = 5.0 * z * z / r2;
  a[0] = -mu_r3 * x + k * x * (1.0 - s);
  a[1] = -mu_r3 * y + k * y * (1.0 - s);
  a[2] = -mu_r3 * z + k * z * (3.0 - s);
}

inline Matrix3d gradient(const GravityModel& g, const double* rp) {
  const Vector3d r(rp[0], rp[1], rp[2]);
  const double r2 = r.squaredNorm(), rn = std::sqrt(r2), z = r(2);
  Matrix3d grad = -g.mu_m3ps2 / (r2 * rn) * (Matrix3d::Identity() - 3.0 * r * r.transpose() / r2);
  if (g.j2 != 0.0) {
    // a_J2 = k r^-5 w, w_i = r_i (c_i - 5 z^2 / r^2), c = (1, 1, 3).
    const double k = -1.5 * g.j2 * g.mu_m3ps2 * g.radius_m * g.radius_m;
    const double r5 = r2 * r2 * rn, r7 = r5 * r2, q = z * z / r2;
    const Vector3d c(1.0, 1.0, 3.0);
    Vector3d w;
    for (int i = 0; i < 3; ++i) w(i) = r(i) * (c(i) - 5.0 * q);
    // d q / d r_j = 2 z delta_jz / r^2 - 2 z^2 r_j / r^4.
    Vector3d dq = -2.0 * z * z / (r2 * r2) * r;
    dq(2) += 2.0 * z / r2;
    Matrix3d dw = Matrix3d::Zero();
    for (int i = 0; i < 3; ++i) dw(i, i) = c(i) - 5.0 * q;
    dw -= 5.0 * r * dq.transpose();
    grad += k * (-5.0 / r7 * w * r.transpose() + dw / r5);
  }
  return grad;
}

void check_state(const KeplerState& s) {
  for (int i = 0; i < 3; ++i) {
    detail::require_finite("position component [m]", s.r_m(i));
    detail::require_finite("velocity component [m/s]", s.v_mps(i));
  }
  if (!(s.r_m.norm() > 0.0)) throw invalid_argument("position is the origin: gravity is undefined there");
}

/// Units of the scaled integrations.
struct Scale {
  double length, time, speed, accel;
  Scale(const GravityModel& g, double l) : length(l), time(std::sqrt(l * l * l / g.mu_m3ps2)) {
    speed = length / time;
    accel = length / (time * time);
  }
};

CvodeOptions cvode_options(const PropagationOptions& o) {
  CvodeOptions c;
  c.relative_tolerance = o.relative_tolerance;
  c.absolute_tolerance = o.absolute_tolerance;
  return c;
}

}  // namespace

Vector3d gravity_acceleration(const GravityModel& g, const Vector3d& r_m) {
  Vector3d a;
  acceleration(g, r_m.data(), a.data());
  return a;
}

Matrix3d gravity_gradient(const GravityModel& g, const Vector3d& r_m) { return gradient(g, r_m.data()); }

void gravity_variational_rhs(const GravityModel& g, const double* y, double* dy) {
  dy[0] = y[3], dy[1] = y[4], dy[2] = y[5];
  acceleration(g, y, dy + 3);
  const Matrix3d grad = gradient(g, y);
  // Phi' = [0 I; G 0] Phi, Phi column-major in y[6..41].
  Eigen::Map<const Matrix6d> phi(y + 6);
  Eigen::Map<Matrix6d> dphi(dy + 6);
  dphi.topRows<3>() = phi.bottomRows<3>();
  dphi.bottomRows<3>() = grad * phi.topRows<3>();
}

KeplerState propagate_gravity(const GravityModel& g, const KeplerState& initial, double dt_s,
                              const PropagationOptions& options) {
  g.validate();
  check_state(initial);
  detail::require_finite("dt_s", dt_s);
  if (dt_s == 0.0) return initial;
  // Scaled units (length L = |r0|, time T = sqrt(L^3 / mu)): every component O(1), so one
  // absolute tolerance means the same for positions and velocities.
  const Scale sc(g, initial.r_m.norm());
  Eigen::VectorXd y0(6);
  y0 << initial.r_m / sc.length, initial.v_mps / sc.speed;
  CvodeIntegrator ode(
      [&g, sc](double, const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> dy) {
        dy.head<3>() = y.tail<3>();
        double a[3];
        const Vector3d r = sc.length * y.head<3>();
        acceleration(g, r.data(), a);
        dy.tail<3>() = Vector3d(a[0], a[1], a[2]) / sc.accel;
      },
      y0, 0.0, cvode_options(options));
  ode.advance_to(dt_s / sc.time);
  const auto y = ode.state();
  return {sc.length * y.head<3>(), sc.speed * y.tail<3>()};
}

namespace {

void check_reference_inputs(const GravityModel& g, const KeplerState& at_zero, double t_back_s, double t_forward_s,
                            double node_step_s) {
  g.validate();
  check_state(at_zero);
  detail::require_non_negative("t_back_s", t_back_s);
  detail::require_non_negative("t_forward_s", t_forward_s);
  if (!(t_back_s + t_forward_s <= ReferenceTrajectory::max_span_s)) {
    throw invalid_argument(
        "reference trajectory span t_back_s + t_forward_s = " + detail::format_value(t_back_s + t_forward_s) +
        " s is beyond the " + detail::format_value(ReferenceTrajectory::max_span_s / 86400.0) + " days cavoid stores");
  }
  detail::require_positive("node_step_s", node_step_s);
}

/// The state and variational equations (42 ODEs) in scaled units: the state and
/// Phi~ = S^-1 Phi S, S = diag(L, L/T), all O(1) to O(n t), so that the absolute tolerance does
/// not swamp Phi's small velocity-per-position entries (~1e-6 1/s in SI).
auto scaled_variational_rhs(const GravityModel* gp, const Scale& sc) {
  return [gp, sc](double, const Eigen::Ref<const Eigen::VectorXd>& y, Eigen::Ref<Eigen::VectorXd> dy) {
    const Vector3d r = sc.length * y.head<3>();
    double a[3];
    acceleration(*gp, r.data(), a);
    dy.head<3>() = y.segment<3>(3);
    dy.segment<3>(3) = Vector3d(a[0], a[1], a[2]) / sc.accel;
    const Matrix3d grad = gradient(*gp, r.data()) * (sc.time * sc.time);
    Eigen::Map<const Matrix6d> phi(y.data() + 6);
    Eigen::Map<Matrix6d> dphi(dy.data() + 6);
    dphi.topRows<3>() = phi.bottomRows<3>();
    dphi.bottomRows<3>() = grad * phi.topRows<3>();
  };
}

/// A scaled node (state and Phi~) back in SI.
Eigen::Matrix<double, 42, 1> node_in_si(const Scale& sc, const Eigen::Ref<const Eigen::VectorXd>& y) {
  Eigen::Matrix<double, 42, 1> out;
  out.head<3>() = sc.length * y.head<3>();
  out.segment<3>(3) = sc.speed * y.segment<3>(3);
  Eigen::Map<const Matrix6d> phi_scaled(y.data() + 6);
  Matrix6d phi = phi_scaled;
  phi.topRightCorner<3, 3>() *= sc.time;
  phi.bottomLeftCorner<3, 3>() /= sc.time;
  Eigen::Map<Matrix6d>(out.data() + 6) = phi;
  return out;
}

}  // namespace

ReferenceTrajectory::ReferenceTrajectory(const GravityModel& g, const KeplerState& at_zero, double t_back_s,
                                         double t_forward_s, double node_step_s, const PropagationOptions& options)
    : gravity_(g),
      at_zero_(at_zero),
      t_back_(t_back_s),
      t_forward_(t_forward_s),
      step_(node_step_s),
      options_(options) {
  check_reference_inputs(g, at_zero, t_back_s, t_forward_s, node_step_s);
  n_back_ = static_cast<int>(std::ceil(t_back_s / node_step_s));
  const int n_forward = static_cast<int>(std::ceil(t_forward_s / node_step_s));
  y_.assign(n_back_ + n_forward + 1, Eigen::Matrix<double, 42, 1>::Zero());
  dy_ = y_;
  // Integrated in scaled units, stored in SI with y' = f(y) for the Hermite interpolant.
  const Scale sc(g, at_zero.r_m.norm());
  Eigen::VectorXd y0(42);
  y0.head<3>() = at_zero.r_m / sc.length;
  y0.segment<3>(3) = at_zero.v_mps / sc.speed;
  Eigen::Map<Matrix6d>(y0.data() + 6).setIdentity();
  const auto rhs = scaled_variational_rhs(&gravity_, sc);
  const auto store = [&](int k, const Eigen::Ref<const Eigen::VectorXd>& y) {
    y_[k] = node_in_si(sc, y);
    gravity_variational_rhs(gravity_, y_[k].data(), dy_[k].data());
  };
  store(n_back_, y0);
  CvodeIntegrator back(rhs, y0, 0.0, cvode_options(options));
  for (int k = n_back_ - 1; k >= 0; --k) {
    back.advance_to((k - n_back_) * step_ / sc.time);
    store(k, back.state());
  }
  if (n_forward > 0) {
    CvodeIntegrator forward(rhs, y0, 0.0, cvode_options(options));
    for (int k = n_back_ + 1; k <= n_back_ + n_forward; ++k) {
      forward.advance_to((k - n_back_) * step_ / sc.time);
      store(k, forward.state());
    }
  }
}

int ReferenceTrajectory::node_index(double tau) const {
  detail::require_finite("time from TCA [s]", tau);
  constexpr double slack_s = 1e-6;  // rounding of the window ends
  if (tau < -t_back_ - slack_s || tau > t_forward_ + slack_s)
    detail::throw_invalid("time from TCA [s]", tau,
                          "lies outside the reference trajectory [" + detail::format_value(-t_back_) + ", " +
                              detail::format_value(t_forward_) + "] s");
  const int k = static_cast<int>(std::lround(tau / step_)) + n_back_;
  return std::clamp(k, 0, static_cast<int>(y_.size()) - 1);
}

KeplerState ReferenceTrajectory::state(double tau) const {
  const int k = node_index(tau);
  const double tau_k = (k - n_back_) * step_;
  const KeplerState node{y_[k].head<3>(), y_[k].segment<3>(3)};
  if (tau == tau_k) return node;
  return propagate_gravity(gravity_, node, tau - tau_k, options_);
}

KeplerState ReferenceTrajectory::interpolated_state(double tau, Matrix6d* phi) const {
  node_index(tau);  // range check
  const int last = static_cast<int>(y_.size()) - 1;
  int k = static_cast<int>(std::floor(tau / step_)) + n_back_;
  k = std::clamp(k, 0, std::max(0, last - 1));
  if (last == 0) {
    if (phi) *phi = Eigen::Map<const Matrix6d>(y_[0].data() + 6);
    return {y_[0].head<3>(), y_[0].segment<3>(3)};
  }
  const double h = step_, s = (tau - (k - n_back_) * step_) / h;
  // Cubic Hermite basis on [0, 1].
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  if (!phi) {  // the state only (the verification's inner loop)
    const Vector6d y =
        h00 * y_[k].head<6>() + h10 * h * dy_[k].head<6>() + h01 * y_[k + 1].head<6>() + h11 * h * dy_[k + 1].head<6>();
    return {y.head<3>(), y.tail<3>()};
  }
  const Eigen::Matrix<double, 42, 1> y = h00 * y_[k] + h10 * h * dy_[k] + h01 * y_[k + 1] + h11 * h * dy_[k + 1];
  *phi = Eigen::Map<const Matrix6d>(y.data() + 6);
  return {y.head<3>(), y.segment<3>(3)};
}

Vector3d ReferenceTrajectory::smooth_position(double tau) const {
  node_index(tau);  // range check
  const int last = static_cast<int>(y_.size()) - 1;
  if (last == 0) return y_[0].head<3>();
  int k = static_cast<int>(std::floor(tau / step_)) + n_back_;
  k = std::clamp(k, 0, last - 1);
  const double h = step_, u = (tau - (k - n_back_) * step_) / h;
  // P(u) = sum c_i u^i on [0, 1]: c_0..c_3 from node k (value, h r', h^2 r'' / 2,
  // h^3 r''' / 6), c_4..c_7 from the value and three derivatives at node k + 1 (the 4x4
  // system sum_i c_i i! / (i - j)! = R_j, i = 4..7, inverted exactly once).
  const auto jerk = [&](int i) -> Vector3d {
    return gravity_gradient(gravity_, y_[i].head<3>()) * y_[i].segment<3>(3);
  };
  const Vector3d c0 = y_[k].head<3>(), c1 = h * y_[k].segment<3>(3), c2 = 0.5 * h * h * dy_[k].segment<3>(3),
                 c3 = h * h * h / 6.0 * jerk(k);
  const Vector3d r0 = y_[k + 1].head<3>() - (c0 + c1 + c2 + c3);
  const Vector3d r1 = h * y_[k + 1].segment<3>(3) - (c1 + 2.0 * c2 + 3.0 * c3);
  const Vector3d r2 = h * h * dy_[k + 1].segment<3>(3) - (2.0 * c2 + 6.0 * c3);
  const Vector3d r3 = h * h * h * jerk(k + 1) - 6.0 * c3;
  const Vector3d c4 = 35.0 * r0 - 15.0 * r1 + 2.5 * r2 - r3 / 6.0;
  const Vector3d c5 = -84.0 * r0 + 39.0 * r1 - 7.0 * r2 + 0.5 * r3;
  const Vector3d c6 = 70.0 * r0 - 34.0 * r1 + 6.5 * r2 - 0.5 * r3;
  const Vector3d c7 = -20.0 * r0 + 10.0 * r1 - 2.0 * r2 + r3 / 6.0;
  return c0 + u * (c1 + u * (c2 + u * (c3 + u * (c4 + u * (c5 + u * (c6 + u * c7))))));
}

}  // namespace cavoid
