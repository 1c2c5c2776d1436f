#include "cavoid/numerics/cvode_integrator.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cmath>
#include <cstdlib>
#include <string>

#include "cavoid/core/errors.hpp"

namespace cavoid {

namespace {
std::string flag_name(int flag) {
  char* name = CVodeGetReturnFlagName(flag);  // malloc'ed by SUNDIALS
  std::string text = name ? name : "unknown flag";
  std::free(name);
  return text;
}

void check_flag(int flag, const char* call, const std::string& detail = {}) {
  if (flag < 0)
    throw integration_error(std::string(call) + " failed: " + flag_name(flag) +
                            (detail.empty() ? "" : " (" + detail + ")"));
}
}  // namespace

struct CvodeIntegrator::Impl {
  Rhs rhs;
  Eigen::Index size = 0;
  double t = 0.0;
  SUNContext context = nullptr;
  N_Vector y = nullptr;
  SUNNonlinearSolver nonlinear_solver = nullptr;
  void* cvode = nullptr;
  RootFunction roots;
  int root_count = 0;
  /// CVODE's last error message, kept for the exception instead of being printed, and
  /// what the right-hand side threw, if it did.
  std::string last_error;
  std::string rhs_error;

  ~Impl() {
    if (cvode) CVodeFree(&cvode);
    if (nonlinear_solver) SUNNonlinSolFree(nonlinear_solver);
    if (y) N_VDestroy(y);
    if (context) SUNContext_Free(&context);
  }

  static void on_error(int, const char* module, const char* function, char* message, void* data) {
    static_cast<Impl*>(data)->last_error = std::string(module) + "::" + function + ": " + message;
  }

  static int evaluate_roots(realtype t, N_Vector y, realtype* gout, void* user_data) {
    auto* self = static_cast<Impl*>(user_data);
    Eigen::Map<const Eigen::VectorXd> y_map(N_VGetArrayPointer(y), self->size);
    Eigen::Map<Eigen::VectorXd> g_map(gout, self->root_count);
    try {
      self->roots(t, y_map, g_map);
    } catch (...) {
      return -1;
    }
    return 0;
  }

  static int evaluate(realtype t, N_Vector y, N_Vector ydot, void* user_data) {
    auto* self = static_cast<Impl*>(user_data);
    Eigen::Map<const Eigen::VectorXd> y_map(N_VGetArrayPointer(y), self->size);
    Eigen::Map<Eigen::VectorXd> ydot_map(N_VGetArrayPointer(ydot), self->size);
    try {
      self->rhs(t, y_map, ydot_map);
    } catch (const std::exception& e) {
      self->rhs_error = e.what();
      return -1;  // unrecoverable: CVODE stops with CV_RHSFUNC_FAIL
    } catch (...) {
      self->rhs_error = "unknown exception";
      return -1;
    }
    return 0;
  }
};

CvodeIntegrator::CvodeIntegrator(Rhs rhs, const Eigen::VectorXd& y0, double t0, const CvodeOptions& options)
    : impl_(std::make_unique<Impl>()) {
  if (!rhs) throw invalid_argument("CvodeIntegrator: the right-hand side is empty");
  if (y0.size() == 0) throw invalid_argument("CvodeIntegrator: the initial state is empty");
  detail::require_finite("t0", t0);
  for (Eigen::Index i = 0; i < y0.size(); ++i) detail::require_finite("initial state component", y0(i));
  detail::require_positive("relative_tolerance", options.relative_tolerance);
  detail::require_non_negative("absolute_tolerance", options.absolute_tolerance);
  if (options.max_steps < 1) detail::throw_invalid("max_steps", static_cast<double>(options.max_steps), "must be >= 1");

  Impl& s = *impl_;
  s.rhs = std::move(rhs);
  s.size = y0.size();
  s.t = t0;
  check_flag(SUNContext_Create(nullptr, &s.context), "SUNContext_Create");
  s.y = N_VNew_Serial(static_cast<sunindextype>(s.size), s.context);
  if (!s.y) throw integration_error("N_VNew_Serial failed");
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(s.y), s.size) = y0;
  s.cvode = CVodeCreate(CV_ADAMS, s.context);
  if (!s.cvode) throw integration_error("CVodeCreate failed");
  check_flag(CVodeInit(s.cvode, &Impl::evaluate, t0, s.y), "CVodeInit");
  check_flag(CVodeSetUserData(s.cvode, &s), "CVodeSetUserData");
  check_flag(CVodeSetErrHandlerFn(s.cvode, &Impl::on_error, &s), "CVodeSetErrHandlerFn");
  check_flag(CVodeSStolerances(s.cvode, options.relative_tolerance, options.absolute_tolerance), "CVodeSStolerances");
  check_flag(CVodeSetMaxNumSteps(s.cvode, options.max_steps), "CVodeSetMaxNumSteps");
  s.nonlinear_solver = SUNNonlinSol_FixedPoint(s.y, options.fixed_point_acceleration, s.context);
  if (!s.nonlinear_solver) throw integration_error("SUNNonlinSol_FixedPoint failed");
  check_flag(CVodeSetNonlinearSolver(s.cvode, s.nonlinear_solver), "CVodeSetNonlinearSolver");
}

CvodeIntegrator::~CvodeIntegrator() = default;
CvodeIntegrator::CvodeIntegrator(CvodeIntegrator&&) noexcept = default;
CvodeIntegrator& CvodeIntegrator::operator=(CvodeIntegrator&&) noexcept = default;

void CvodeIntegrator::advance_to(double t_out) {
  Impl& s = *impl_;
  const int saved = s.root_count;
  if (saved == 0) {
    advance_to_root_or(t_out);
    return;
  }
  check_flag(CVodeRootInit(s.cvode, 0, nullptr), "CVodeRootInit");
  s.root_count = 0;
  // Restore the root functions even when the integration throws.
  struct Restore {
    Impl& s;
    int count;
    ~Restore() {
      s.root_count = count;
      CVodeRootInit(s.cvode, count, &Impl::evaluate_roots);
    }
  } restore{s, saved};
  advance_to_root_or(t_out);
}

void CvodeIntegrator::set_root_functions(int count, RootFunction g) {
  Impl& s = *impl_;
  if (count < 0) detail::throw_invalid("root function count", count, "must be >= 0");
  if (count > 0 && !g) throw invalid_argument("set_root_functions: empty root function");
  s.roots = std::move(g);
  s.root_count = count;
  check_flag(CVodeRootInit(s.cvode, count, count > 0 ? &Impl::evaluate_roots : nullptr), "CVodeRootInit");
}

bool CvodeIntegrator::advance_to_root_or(double t_out) {
  detail::require_finite("t_out", t_out);
  Impl& s = *impl_;
  if (t_out == s.t) return false;
  check_flag(CVodeSetStopTime(s.cvode, t_out), "CVodeSetStopTime");
  double t_reached = s.t;
  while (t_reached != t_out) {
    s.rhs_error.clear();
    const int flag = CVode(s.cvode, t_out, s.y, &t_reached, CV_NORMAL);
    check_flag(flag, "CVode", s.rhs_error.empty() ? s.last_error : s.last_error + "; right-hand side: " + s.rhs_error);
    if (flag == CV_ROOT_RETURN) {
      s.t = t_reached;
      return true;
    }
  }
  s.t = t_reached;
  return false;
}

void CvodeIntegrator::reinitialise(double t0, const Eigen::VectorXd& y0) {
  Impl& s = *impl_;
  if (y0.size() != s.size) throw invalid_argument("CvodeIntegrator::reinitialise: state size changed");
  detail::require_finite("t0", t0);
  Eigen::Map<Eigen::VectorXd>(N_VGetArrayPointer(s.y), s.size) = y0;
  check_flag(CVodeReInit(s.cvode, t0, s.y), "CVodeReInit");
  s.t = t0;
}

double CvodeIntegrator::time() const { return impl_->t; }

Eigen::Map<const Eigen::VectorXd> CvodeIntegrator::state() const {
  return Eigen::Map<const Eigen::VectorXd>(N_VGetArrayPointer(impl_->y), impl_->size);
}

long CvodeIntegrator::steps() const {
  long n = 0;
  check_flag(CVodeGetNumSteps(impl_->cvode, &n), "CVodeGetNumSteps");
  return n;
}

long CvodeIntegrator::rhs_evaluations() const {
  long n = 0;
  check_flag(CVodeGetNumRhsEvals(impl_->cvode, &n), "CVodeGetNumRhsEvals");
  return n;
}

}  // namespace cavoid
