#pragma once
/// @file errors.hpp
/// cavoid's one failure convention: the exceptions thrown at the API edge, and the
/// precondition checks that throw them.
///
/// | what failed                                   | how it is reported                       | CLI exit |
/// |-----------------------------------------------|------------------------------------------|----------|
/// | the caller's input is outside the domain      | cavoid::invalid_argument                 | 2        |
/// | valid input, but no solution exists           | cavoid::no_solution (says which condition fails) | 4 |
/// | an optimiser's answer is not certified        | a result status (e.g. SolveStatus::uncertified) | 3  |
/// | a root finder or shooting did not converge    | a result status, or cavoid::convergence_error    | 1  |
/// | the ODE integrator failed                     | cavoid::integration_error (a convergence_error)  | 1  |
/// | reading or writing a file failed              | cavoid::io_error                         | 1        |
///
/// A function documented to return a status (converged = false, SolveStatus::failed)
/// never throws for that failure.

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "cavoid/core/format.hpp"

namespace cavoid {

/// Thrown when a caller passes a value outside a function's documented domain.
/// The message names the parameter and the offending value.
class invalid_argument : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// Valid input for which the requested kind of solution does not exist (e.g. no
/// periapsis-branch charge schedule for this mu_I). Not an invalid_argument: the input
/// was fine. Sweeps record such points with a status and go on.
class no_solution : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An iterative method (root finder, shooting, integrator) did not reach its tolerance.
class convergence_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The ODE integrator (CVODE) failed; the message carries its flag name.
class integration_error : public convergence_error {
 public:
  using convergence_error::convergence_error;
};

/// Reading or writing a file or stream failed; the message names the path and the reason.
class io_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace detail {

/// A double in a message: the shortest text that reads back as exactly `value` (format.hpp).
inline std::string format_value(double value) { return format_shortest(value); }

[[noreturn]] inline void throw_invalid(const std::string& name, double value, const std::string& requirement) {
  throw invalid_argument(name + " = " + format_value(value) + " is invalid: " + requirement);
}

inline void require_finite(const char* name, double value) {
  if (!std::isfinite(value)) throw_invalid(name, value, "must be finite");
}

inline void require_positive(const char* name, double value) {
  if (!std::isfinite(value) || !(value > 0.0)) throw_invalid(name, value, "must be finite and > 0");
}

inline void require_non_negative(const char* name, double value) {
  if (!std::isfinite(value) || !(value >= 0.0)) throw_invalid(name, value, "must be finite and >= 0");
}

}  // namespace detail
}  // namespace cavoid
