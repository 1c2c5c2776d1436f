#pragma once
// Exit statuses of the cavoid command-line tools, and the one place that maps cavoid's
// failure convention (core/errors.hpp) onto them.
#include <cctype>
#include <exception>
#include <iostream>
#include <new>
#include <string>
#include <utility>
#include <vector>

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

/// A library parameter name and the CLI option that sets it (e.g. {"step_s", "--step-s"}).
using OptionNames = std::vector<std::pair<std::string, std::string>>;

/// `message` with every library parameter name of `names` (a whole identifier: not part of
/// a longer one) replaced by its option: the library speaks its API, the CLI its options.
inline std::string reworded(std::string message, const OptionNames& names) {
  const auto ident = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'; };
  for (const auto& [parameter, option] : names) {
    std::size_t at = message.find(parameter);
    while (at != std::string::npos) {
      const std::size_t end = at + parameter.size();
      const bool whole = (at == 0 || !ident(message[at - 1])) && (end == message.size() || !ident(message[end]));
      std::size_t next = at + 1;
      if (whole) {
        message.replace(at, parameter.size(), option);
        next = at + option.size();
      }
      at = message.find(parameter, next);
    }
  }
  return message;
}

/// Runs body() and turns an exception into a message on standard error and an exit status;
/// bad-input messages name the options of `names` instead of the library's parameters.
template <class Body>
int run_reporting_errors(const char* program, Body&& body, const OptionNames& names = {}) {
  try {
    return body();
  } catch (const cavoid::invalid_argument& e) {
    std::cerr << program << ": error: " << reworded(e.what(), names) << "\nRun with --help for usage.\n";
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
