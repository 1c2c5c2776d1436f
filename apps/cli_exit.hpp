#pragma once
// Exit statuses of the cavoid command-line tools, and the one place that maps cavoid's
// failure convention (core/errors.hpp) onto them.
#include <exception>
#include <iostream>
#include <new>
#include <string>

#include "cavoid/core/errors.hpp"

namespace cavoid::cli {

enum ExitStatus : int {
  exit_ok = 0,
  exit_internal_or_io = 1,  ///< internal error, I/O error, integrator or root finder failure
  exit_bad_input = 2,       ///< the input is invalid: the message names the value as typed
  exit_uncertified = 3,     ///< an optimiser's answer is not certified (the output says where)
  exit_no_solution = 4,     ///< valid input without a solution: the message says which condition fails
};

/// The --help paragraph that documents these statuses.
inline const char* exit_status_help() {
  return "Exit status: 0 success; 2 bad input (the message names the value; nothing written);\n"
         "4 valid input with no solution (the message says which condition fails; nothing written);\n"
         "3 optimiser not certified at some point (the output is complete; see its status column);\n"
         "1 internal, integrator or I/O error (nothing written).";
}

/// Runs body() and turns an exception into a message on standard error and an exit status.
template <class Body>
int run_reporting_errors(const char* program, Body&& body) {
  try {
    return body();
  } catch (const cavoid::invalid_argument& e) {
    std::cerr << program << ": error: " << e.what() << "\nRun with --help for usage.\n";
    return exit_bad_input;
  } catch (const cavoid::no_solution& e) {
    std::cerr << program << ": no solution: " << e.what() << "\n";
    return exit_no_solution;
  } catch (const std::bad_alloc&) {
    std::cerr << program << ": error: out of memory\n";
    return exit_internal_or_io;
  } catch (const std::exception& e) {
    std::cerr << program << ": error: " << e.what() << "\n";
    return exit_internal_or_io;
  }
}

}  // namespace cavoid::cli
