// erosion run SPEC -o DIR: run a sweep (resuming what DIR already holds),
// then print the table, the fits and the checks, and draw the plots.
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>

#include "sweeps/cli/command.hpp"
#include "sweeps/cli/exit_codes.hpp"
#include "sweeps/cli/spec_input.hpp"
#include "sweeps/mpi_sweep.hpp"
#include "sweeps/report.hpp"
#include "sweeps/run_sweep.hpp"

namespace erosion::cli {
namespace {

// Set by SIGINT / SIGTERM; run_sweep stops starting cases, the engine never sees it.
std::atomic<bool> g_stop{false};
extern "C" void on_signal(int) { g_stop.store(true); }

bool parse_shard(const std::string& text, int& index, int& count) {
  const auto slash = text.find('/');
  if (slash == std::string::npos) return false;
  try {
    index = std::stoi(text.substr(0, slash));
    count = std::stoi(text.substr(slash + 1));
  } catch (...) {
    return false;
  }
  return count >= 1 && index >= 0 && index < count;
}

// PASS / FAIL lines of the spec's checks; false if one failed.
bool print_checks(const nlohmann::json& summary) {
  bool all = true;
  for (const auto& c : summary["checks"]) {
    all = all && c["passed"].get<bool>();
    std::printf("%s %s %s: %.6g vs %.6g (error %.3g, tolerance %.3g) [%s]\n", c["passed"].get<bool>() ? "PASS" : "FAIL",
                c["case"].get<std::string>().c_str(), c["quantity"].get<std::string>().c_str(),
                c["value"].is_null() ? NAN : c["value"].get<double>(), c["reference"].get<double>(),
                c["error"].is_null() ? NAN : c["error"].get<double>(), c["tolerance"].get<double>(),
                c["source"].get<std::string>().c_str());
  }
  return all;
}

class Run : public Command {
 public:
  CLI::App* add_to(CLI::App& app) override {
    auto* c = app.add_subcommand("run", "run a sweep into DIR (resumes what is already there)");
    c->add_option("SPEC", spec_)->required();
    c->add_option("-o,--output", out_dir_, "output directory")->required();
    c->add_option("-j,--jobs", jobs_, "cases at once (default: all cores; under mpirun: one per rank)")
        ->check(CLI::Range(1, 4096));
    c->add_option("--shard", shard_, "K/N: run only cases with index % N == K (reduce later)");
    c->add_flag("--rerun-other-versions", rerun_other_versions_,
                "compute again the stored cases that another build ran (default: reuse them, named)");
    c->add_flag("--no-plots", no_plots_, "skip the PNG plots");
    c->add_flag("-q,--quiet", quiet_, "no table or fits on stdout");
    return c;
  }

  int run() override {
    SweepSpec s;
    if (const int rc = load_spec(spec_, s)) return rc;
    try {
      return run_loaded(s);
    } catch (const InputError& e) {
      return report_input_error(spec_, e);
    }
  }

 private:
  int run_loaded(const SweepSpec& s) {
    RunOptions opt;
    opt.jobs = jobs_;
    opt.quiet = quiet_;
    opt.progress_terminal = ::isatty(STDERR_FILENO) != 0;
    opt.rerun_other_versions = rerun_other_versions_;
    if (!shard_.empty() && !parse_shard(shard_, opt.shard_index, opt.shard_count)) {
      std::fprintf(stderr, "--shard: must be K/N with 0 <= K < N (got %s)\n", shard_.c_str());
      return kBadInput;
    }
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    if (launched_by_mpi() && !mpi_available()) {
      std::fprintf(stderr,
                   "erosion run: under an MPI launcher with several ranks, but this build has no MPI: each rank "
                   "would run the whole sweep. Install libopenmpi-dev and rebuild (CMake finds it), or run one "
                   "process with -j\n");
      return kBadInput;
    }
    bool rank0 = true;
    const RunOutcome outcome =
        launched_by_mpi() ? run_sweep_mpi(s, out_dir_, opt, g_stop, rank0) : run_sweep(s, out_dir_, opt, g_stop);
    if (outcome == RunOutcome::ranks_disagree) return kBadInput;
    if (!rank0) return kOk;  // rank 0 reports
    if (outcome == RunOutcome::interrupted) {
      std::fprintf(stderr, "interrupted: finished cases are kept in %s/cases; run again to resume\n",
                   out_dir_.c_str());
      return kInterrupted;
    }
    if (outcome == RunOutcome::shard_done) {
      std::fprintf(stderr, "shard %s done; run `erosion reduce` once every shard has finished\n", shard_.c_str());
      return kOk;
    }
    const auto summary = read_summary(out_dir_);
    if (!quiet_) std::printf("%s%s", format_table(summary, "md").c_str(), format_fits(summary).c_str());
    int rc = outcome == RunOutcome::all_ok ? kOk : kCaseFailed;
    if (summary.contains("checks") && !print_checks(summary)) rc = kCaseFailed;
    if (s.output.plots && !no_plots_ && run_plots(out_dir_) != kOk && rc == kOk) rc = kIoError;
    return rc;
  }

  std::string spec_, out_dir_, shard_;
  int jobs_ = 0;
  bool no_plots_ = false, quiet_ = false, rerun_other_versions_ = false;
};

}  // namespace

std::unique_ptr<Command> make_run_command() { return std::make_unique<Run>(); }

}  // namespace erosion::cli
