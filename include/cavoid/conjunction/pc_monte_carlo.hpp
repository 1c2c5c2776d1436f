#pragma once
/// @file pc_monte_carlo.hpp
/// Monte Carlo collision probability from TCA with two-body motion (the independent check of
/// the 2-D Pc, Nc2D and Nc3D; the method of CARA's Pc_SDMC, Hall 2018, re-derived): each trial
/// draws both objects' 6-D states at TCA from their covariances, propagates both by two-body
/// motion through the encounter window, and is a hit when their closest approach in the
/// window is below the combined hard-body radius. The estimate is hits / trials with its
/// exact Clopper-Pearson 95 % interval (numerics/binomial_interval.hpp).
///
/// Per trial (cheap path first):
///  1. states: Gaussian in equinoctial elements (default) or in Cartesian coordinates,
///     y_i = mean_i + F_i z, z ~ N(0, I_6) (Marsaglia's polar method on xoshiro256**),
///     F_i F_i^T = the object's covariance rotated from its RTN frame at TCA to inertial (and
///     mapped to elements by the Jacobian), an eigen-factor whose negative eigenvalues (a
///     non-positive-definite covariance) are clipped to 0;
///  2. a conservative rejection test on the straight-line relative motion (proof below);
///  3. for the trials it cannot reject: both states propagated by universal-variable Kepler
///     (astro/universal_kepler.hpp), the range rate rho . rhodot bracketed on a grid of the
///     window and its roots refined by safeguarded Newton; the closest approach is the
///     smallest distance at those roots and the window's ends.
///
/// The rejection test (proof). Let rho(t) = r1(t) - r2(t) and e(t) = rho(t) - rho0 - rhodot0 t.
/// Then e'' = g(r1) - g(r2) with g(r) = -mu r / |r|^3, whose Jacobian mu (3 r^ r^T - I) / |r|^3
/// has spectral norm 2 mu / |r|^3; by the mean-value theorem along the segment [r2, r1],
/// |e''| <= k^2 |rho| with k^2 = 2 mu / r_seg^3, r_seg the smallest radius on the segment.
/// Comparison with u'' = k^2 u, u(0) = |rho0|, u'(0) = |rhodot0| gives |rho(t)| <= u(t) =
/// |rho0| cosh(k t) + |rhodot0| sinh(k t) / k and |e(t)| <= E(|t|) = |rho0| (cosh k t - 1) +
/// |rhodot0| (sinh(k t) / k - t). A hit at t needs |rho0 + rhodot0 t| <= HBR + E(|t|), so a
/// trial whose straight-line distance stays above HBR + E(T), T = max(|t_a|, |t_b|), over the
/// window cannot hit. k is fixed per conjunction from a floor r_p,floor on the periapsis radii
/// and a ceiling R on |rho| (r_seg >= sqrt(r_p,floor^2 - R^2 / 4): a chord of length <= R between
/// points outside the sphere of radius r_p,floor); each trial checks both (its periapsis radii
/// >= r_p,floor, u(T) <= R) and goes to the exact step 3 when either fails.
///
/// Reproducibility: trials run in blocks of block_trials; block j's generator is seeded from
/// splitmix64(seed, j), so the hits of a block do not depend on which thread ran it. The
/// stopping rule is checked after each round (1, 2, 4, ... blocks, then blocks_per_round) on
/// the blocks done so far: the result is the same for any number of threads.

#include <cstdint>
#include <optional>

#include "cavoid/conjunction/conjunction.hpp"
#include "cavoid/core/constants.hpp"

namespace cavoid {

struct PcMonteCarloOptions {
  /// Stop when the 95 % interval's half-width (upper - lower) / 2 is at most
  /// relative_accuracy times the estimate (and there is at least one hit). CARA's default
  /// target accuracy is 0.1 (about 400 hits).
  double relative_accuracy = 0.1;
  /// Stop at this many trials whatever the accuracy (1e10: a Pc of 4e-8 to 10 %).
  std::uint64_t max_trials = 10'000'000'000ULL;
  /// Generator seed; the result is a function of (seed, block_trials, blocks_per_round) only.
  std::uint64_t seed = 1;
  /// Worker threads (0: std::thread::hardware_concurrency()).
  unsigned threads = 0;
  /// Trials per block, and the most blocks per stopping check (rounds of 1, 2, 4, ... blocks
  /// up to it).
  std::uint64_t block_trials = 1ULL << 13;
  unsigned blocks_per_round = 64;
  /// Gravitational parameter [m^3/s^2].
  double mu_m3ps2 = constants::wgs84_earth_mu_m3ps2;
  /// Propagation window [s from TCA]. Default (both unset): see nc3d_window. (The rejection
  /// test's core window is Coppola's bounds [tau0, tau1] (gamma 1e-16, encounter_duration.hpp)
  /// about their midpoint, widened to three times their length and at least 180 s, within
  /// the window.)
  std::optional<double> window_start_s, window_end_s;
  /// With no window given: true, Nc3D's integration window (nc3d.hpp: t_begin_s, t_end_s, the
  /// span of its rate samples, which covers every stretch of the encounter segment where the
  /// collision rate exceeds 1e-9 of its peak, except passages that run into a segment end);
  /// CARA's Pc_SDMC likewise takes its span from the Nc3D conjunction limits of Pc3D_Hall
  /// (CARA_Analysis_Tools, default_params_Pc_SDMC.m, span_days). Costs one nc3d() per call.
  /// Where Nc3D does not converge, or false: the nominal encounter segment (between the
  /// maxima of the nominal relative distance around TCA, within half the shorter period).
  bool nc3d_window = true;
  /// Grid for bracketing the range rate in the exact step: at most this long [s] per interval
  /// and at most 1/32 of the shorter period.
  double bracket_step_s = 600.0;
  /// Use the conservative rejection test (false: every trial takes the exact two-body step;
  /// for tests: with the same seed the hits must be identical).
  bool rejection_test = true;
  /// Draw each bound orbit's state as Gaussian in Hall's equinoctial elements (n, af, ag, chi,
  /// psi, lambda_M; collision_rate.hpp's equinoctial_gaussian, with nc3d's frame turn for
  /// retrograde-equatorial orbits), the covariance mapped by the Jacobian at the mean (the
  /// curvilinear uncertainty Hall's Nc2D and Nc3D assume; it differs from a Cartesian Gaussian when the in-track spread
  /// is a noticeable arc of the orbit). false, or an unbound orbit: Gaussian in Cartesian coordinates.
  bool sample_equinoctial = true;
  /// A part of a fixed-size run, for splitting one run over processes or machines
  /// (cavoid.batch.monte_carlo): with block_count > 0, only blocks [first_block, first_block +
  /// block_count) of the run of max_trials trials are drawn (fewer at the run's end), all of
  /// them: no stopping rule, relative_accuracy unused, accuracy_reached false. Block j is seeded
  /// from (seed, j) as always, so the hits of parts that cover blocks 0 .. ceil(max_trials /
  /// block_trials) - 1 once each sum to the hits of the whole run drawn in one call with a
  /// stopping rule that never fires, whatever the split.
  std::uint64_t first_block = 0;
  std::uint64_t block_count = 0;
};

struct PcMonteCarloResult {
  double pc = 0.0;       ///< hits / trials
  double lower95 = 0.0;  ///< Clopper-Pearson 95 % bounds
  double upper95 = 1.0;
  std::uint64_t hits = 0;
  std::uint64_t trials = 0;
  /// Whether the relative accuracy was reached (false: stopped at max_trials).
  bool accuracy_reached = false;
  /// The window used [s from TCA].
  double window_start_s = 0.0, window_end_s = 0.0;
  /// Trials the rejection test could not decide (sent to the exact two-body step).
  std::uint64_t exact_trials = 0;
  /// Trials whose Kepler or range-rate solve did not converge (counted as misses when their
  /// best distance found is above HBR; reported so that the caller can judge).
  std::uint64_t unconverged_trials = 0;
  unsigned threads = 1;
  /// The window was Nc3D's (PcMonteCarloOptions::nc3d_window).
  bool window_from_nc3d = false;
};

/// Monte Carlo Pc of the conjunction for combined hard-body radius hbr_m [m]. Throws
/// cavoid::invalid_argument for non-finite states or covariances, a negative variance,
/// hbr_m <= 0, relative_accuracy <= 0, max_trials = 0, a window that does not satisfy
/// start < end, or a state that is not on a bound or unbound two-body orbit (r = 0).
PcMonteCarloResult pc_monte_carlo(const Conjunction& conjunction, double hbr_m,
                                  const PcMonteCarloOptions& options = {});

/// The default window of pc_monte_carlo [s from TCA] with nc3d_window = true (see
/// PcMonteCarloOptions).
void default_monte_carlo_window(const Conjunction& conjunction, double hbr_m, double mu_m3ps2, double& start_s,
                                double& end_s);

namespace detail {
/// splitmix64 (Steele, Lea & Flood 2014): the seed of block `index` of a run seeded with `seed`.
std::uint64_t block_seed(std::uint64_t seed, std::uint64_t index);
}  // namespace detail

}  // namespace cavoid
