#include "sweeps/run_sweep.hpp"

#include <filesystem>
#include <fstream>

#include "sweeps/case_store.hpp"
#include "sweeps/executor.hpp"
#include "sweeps/expand.hpp"
#include "sweeps/progress.hpp"
#include "sweeps/reduce.hpp"
#include "sweeps/results_writer.hpp"

#include "git_version.hpp"  // generated at build time (cmake/git_version.cmake)

namespace erosion {

namespace fs = std::filesystem;

const char* code_version() { return EROSION_GIT_VERSION; }

RunOutcome run_sweep(const SweepSpec& spec, const std::string& out_dir, const RunOptions& opt,
                     const std::atomic<bool>& stop) {
  fs::create_directories(fs::path(out_dir) / "cases");
  remove_stale_temporaries(out_dir);
  {
    std::ofstream f(fs::path(out_dir) / "spec.resolved.json");
    f << spec.resolved.dump(2) << "\n";
  }
  const std::vector<SweepCase> cases = expand_sweep(spec);

  std::vector<std::size_t> mine;
  std::size_t reused = 0;
  std::vector<const CaseSpec*> todo;
  std::vector<std::size_t> todo_index;
  std::vector<std::pair<std::string, std::vector<std::string>>> reused_warnings;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    if (static_cast<int>(i % opt.shard_count) != opt.shard_index) continue;
    mine.push_back(i);
    if (const auto stored = read_case_file(out_dir, cases[i])) {
      ++reused;
      auto w = case_warnings(stored->result);
      if (!w.empty()) reused_warnings.emplace_back(cases[i].spec.id, std::move(w));
    } else {
      todo.push_back(&cases[i].spec);
      todo_index.push_back(i);
    }
  }

  const int cores = usable_cores();
  const PoolLayout layout = plan_pool(cores, opt.jobs, todo.size());
  if (!opt.quiet)
    std::fprintf(stderr, "%s: %zu cases (%zu in this shard), %zu to run on %d workers x %d threads\n",
                 spec.name.c_str(), cases.size(), mine.size(), todo.size(), layout.workers,
                 layout.threads_per_case);
  Progress progress(mine.size(), reused, opt.progress_terminal);
  for (const auto& [id, w] : reused_warnings) progress.reused_case_warned(id, w);
  ThreadPoolExecutor pool(layout, stop, {out_dir, spec.output.snapshot_interval_s}, {out_dir, code_version()});
  pool.run(todo, [&](std::size_t k, const CaseResult& r) {
    const SweepCase& c = cases[todo_index[k]];
    write_case_file(out_dir, c, r, code_version());
    progress.case_done(c.spec.id, status_name(r.status), r.wall_time_s, case_warnings(r));
    if (r.status != CaseStatus::ok && !opt.quiet)
      std::fprintf(stderr, "case %s %s: %s\n", c.spec.id.c_str(), status_name(r.status), r.diagnostics.c_str());
  });
  progress.finish();
  if (stop.load()) return RunOutcome::interrupted;
  if (opt.shard_count > 1) return RunOutcome::shard_done;

  std::string missing;
  if (!reduce_sweep(spec, out_dir, missing)) return RunOutcome::interrupted;
  for (const auto& c : cases) {
    auto s = read_case_file(out_dir, c);
    if (!s || s->result.status != CaseStatus::ok) return RunOutcome::some_not_ok;
  }
  return RunOutcome::all_ok;
}

bool reduce_sweep(const SweepSpec& spec, const std::string& out_dir, std::string& missing) {
  const std::vector<SweepCase> cases = expand_sweep(spec);
  std::vector<StoredCase> stored;
  std::size_t n_missing = 0;
  for (const auto& c : cases) {
    auto s = read_case_file(out_dir, c);
    if (!s) {
      if (++n_missing <= 5) missing += (missing.empty() ? "" : ", ") + c.spec.id;
      continue;
    }
    stored.push_back(std::move(*s));
  }
  if (n_missing > 0) {
    if (n_missing > 5) missing += ", ... (" + std::to_string(n_missing) + " in all)";
    return false;
  }
  write_results(out_dir, spec, cases, stored, code_version());
  return true;
}

}  // namespace erosion
