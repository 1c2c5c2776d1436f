// One CDM file's screening row, with its failure captured, and the ordered batch of them.

#include "cavoid/conjunction/cdm_screen.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <new>

#include "cavoid/conjunction/cdm.hpp"
#include "cavoid/conjunction/cdm_inputs.hpp"
#include "cavoid/core/errors.hpp"
#include "cavoid/core/format.hpp"
#include "cavoid/core/ordered_parallel.hpp"

namespace cavoid {

const char* screen_status_name(ScreenStatus status) {
  switch (status) {
    case ScreenStatus::ok:
      return "ok";
    case ScreenStatus::failed:
      return "failed";
    case ScreenStatus::skipped:
      return "skipped";
  }
  return "failed";
}

namespace {

void fill(PcScreenRow& row, const CdmInput& input, const PcScreenOptions& options) {
  if (!input.error.empty()) throw io_error(input.error);
  if (input.sniff) {
    if (!is_cdm_candidate(input)) {
      row.status = ScreenStatus::skipped;
      return;
    }
  }
  row.conjunction = read_conjunction(input.path);
  Conjunction& c = row.conjunction;
  c.source = input.path;
  row.warnings = c.warnings;
  row.hbr = resolve_hard_body_radius(c, options.hbr_m);
  row.warnings.insert(row.warnings.end(), row.hbr.warnings.begin(), row.hbr.warnings.end());
  row.pc = conjunction_pc(c, row.hbr.hbr_m, options.miss);
  if (!row.pc.pc.converged)
    throw convergence_error(input.path + ": Pc quadrature did not reach its tolerance (estimate " +
                            format_shortest(row.pc.pc.relative_error_estimate) + ")");
  row.assessment = assess_pc(c, row.hbr.hbr_m, row.pc.pc.pc);
  if (!row.assessment.nc2d_note.empty()) row.warnings.push_back(input.path + ": " + row.assessment.nc2d_note);
  if (!row.assessment.nc3d_note.empty()) row.warnings.push_back(input.path + ": " + row.assessment.nc3d_note);
  row.dilution = pc_dilution(row.pc.miss_used_m, row.pc.geometry.covariance_m2, row.hbr.hbr_m);
  if (options.monte_carlo) row.monte_carlo = pc_monte_carlo(c, row.hbr.hbr_m, options.monte_carlo_options);
  if (row.assessment.usage.any())
    row.warnings.push_back(input.path + ": the 2-D Pc's assumptions fail (" + row.assessment.usage.flag_list() +
                           "): pc = " + format_shortest(row.pc.pc.pc) + " (2d), recommended " +
                           format_shortest(row.assessment.recommendation.pc) + " (" +
                           pc_method_name(row.assessment.recommendation.method) + ")");
}

void fail(PcScreenRow& row, ScreenErrorKind kind, const char* what) {
  row.status = ScreenStatus::failed;
  row.error_kind = kind;
  row.error = what;
}

}  // namespace

PcScreenRow screen_cdm(const CdmInput& input, const PcScreenOptions& options) {
  PcScreenRow row;
  row.file = input.path;
  try {
    fill(row, input, options);
  } catch (const std::bad_alloc&) {
    throw;
  } catch (const invalid_argument& e) {
    fail(row, ScreenErrorKind::invalid_argument, e.what());
  } catch (const io_error& e) {
    fail(row, ScreenErrorKind::io_error, e.what());
  } catch (const convergence_error& e) {
    fail(row, ScreenErrorKind::convergence_error, e.what());
  } catch (const no_solution& e) {
    fail(row, ScreenErrorKind::no_solution, e.what());
  } catch (const std::exception& e) {
    fail(row, ScreenErrorKind::other, e.what());
  }
  return row;
}

void rethrow_screen_error(const PcScreenRow& row) {
  switch (row.error_kind) {
    case ScreenErrorKind::invalid_argument:
      throw invalid_argument(row.error);
    case ScreenErrorKind::io_error:
      throw io_error(row.error);
    case ScreenErrorKind::convergence_error:
      throw convergence_error(row.error);
    case ScreenErrorKind::no_solution:
      throw no_solution(row.error);
    case ScreenErrorKind::none:
    case ScreenErrorKind::other:
      break;
  }
  throw std::runtime_error(row.error);
}

std::size_t screen_cdms(CdmInputStream& inputs, const PcScreenOptions& options, const ScreenBatchOptions& batch,
                        const std::function<void(PcScreenRow&&)>& consume) {
  return screen_cdms([&inputs]() { return inputs.next(); }, options, batch, consume);
}

std::size_t screen_cdms(const std::function<std::optional<CdmInput>()>& source, const PcScreenOptions& options,
                        const ScreenBatchOptions& batch, const std::function<void(PcScreenRow&&)>& consume) {
  const unsigned jobs = batch.jobs != 0 ? batch.jobs : default_jobs();
  const std::size_t window = batch.window != 0 ? std::max<std::size_t>(batch.window, jobs)
                                               : std::max<std::size_t>(256, 64 * std::size_t{jobs});
  std::size_t count = 0;
  ordered_parallel_map(
      [&]() -> std::optional<CdmInput> {
        auto in = source();
        if (in) ++count;
        return in;
      },
      [&](const CdmInput& in) { return screen_cdm(in, options); },
      [&](PcScreenRow&& row) {
        if (row.status != ScreenStatus::skipped) consume(std::move(row));
      },
      jobs, window);
  return count;
}

}  // namespace cavoid
