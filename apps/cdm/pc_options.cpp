#include "cdm/pc_options.hpp"

#include "cdm/help.hpp"
#include "cli_validators.hpp"

namespace cavoid::cli::cdm {

CLI::App* add_pc_command(CLI::App& app, PcInputs& in) {
  auto* pc_cmd = app.add_subcommand("pc", pc_help());
  pc_cmd->add_option("FILE", in.files, "CDM file(s), or directories (recursive: *.cdm, and *.xml, *.txt that are CDMs)")
      ->check(file_or_directory);
  pc_cmd
      ->add_option("--files-from", in.files_from,
                   "Also the CDM files (or directories) listed in LIST, one path a line ('-': standard input),\n"
                   "for more files than the command line takes")
      ->check(list_file)
      ->type_name("LIST")
      ->allow_extra_args(false);  // one LIST per --files-from: a FILE after it stays a FILE
  pc_cmd->add_flag("--keep-going", in.keep_going,
                   "A file that cannot be read or computed is a row (empty values, status failed, error: the\n"
                   "message) and the others are computed; appends the columns status (ok|failed) and error.\n"
                   "Exit status 3 when some file failed (the output is complete; see its status column)");
  pc_cmd->add_option("--jobs", in.jobs, "Threads screening files (0: the number of cores); rows stay in input order")
      ->check(CLI::Range(0u, 1024u))
      ->capture_default_str();
  pc_cmd->add_option("--hbr-m", in.hbr_m, "Combined hard-body radius [m] (default: from the CDM)")
      ->check(finite_positive);
  pc_cmd
      ->add_option("--miss", in.miss,
                   "projected: the relative position projected on the encounter plane (= CARA's Pc2D, states\n"
                   "at the true TCA); cara: |r| along its in-plane direction, as CARA's PcCircle (= Pc2D_NoAdj)")
      ->check(CLI::IsMember({"projected", "cara"}))
      ->capture_default_str();
  pc_cmd->add_option("--out", in.out, "Output CSV ('-' for standard output)")->capture_default_str();
  MonteCarloInputs& mc_in = in.mc;
  pc_cmd->add_flag("--monte-carlo", mc_in.enabled,
                   "Also the two-body Monte Carlo Pc from TCA: columns pc_mc, pc_mc_lo95, pc_mc_hi95\n"
                   "(Clopper-Pearson 95 %), mc_hits, mc_trials");
  auto* mc_acc = pc_cmd
                     ->add_option("--mc-accuracy", mc_in.accuracy,
                                  "Monte Carlo: stop when the 95 % half-width is this fraction of the estimate")
                     ->check(finite_positive)
                     ->capture_default_str();
  auto* mc_max = pc_cmd->add_option("--mc-max-trials", mc_in.max_trials, "Monte Carlo: at most this many trials")
                     ->check(CLI::PositiveNumber)
                     ->capture_default_str();
  auto* mc_seed = pc_cmd->add_option("--seed", mc_in.seed, "Monte Carlo: generator seed")->capture_default_str();
  auto* mc_threads = pc_cmd->add_option("--threads", mc_in.threads, "Monte Carlo: worker threads (0: all cores)")
                         ->capture_default_str();
  for (auto* o : {mc_acc, mc_max, mc_seed, mc_threads}) o->needs("--monte-carlo");
  return pc_cmd;
}

}  // namespace cavoid::cli::cdm
