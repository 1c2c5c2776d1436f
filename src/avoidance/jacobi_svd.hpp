#pragma once
// Eigen's JacobiSVD for the planners that use its fixed-size form (exact_avoidance.cpp,
// execution_error_planner.cpp, several_execution_error.cpp). GCC 12 at -O3 flags its singular
// values as maybe used uninitialised (JacobiSVD::compute leaves them unset on its early exit for
// non-finite input; the miss maps there are finite). The warning is emitted inside Eigen's
// headers, so this header is included first, before any Eigen header, and silences it for the
// rest of the file.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <Eigen/SVD>
