// Per-case HDF5 files: round trip, hash check, no temporaries left behind;
// atomic writes checked by injecting a fault part-way through a write.
#include <catch2/catch.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "api/run_case.hpp"
#include "sweeps/case_store.hpp"
#include "sweeps/durable_file.hpp"
#include "sweeps/expand.hpp"
#include "sweeps/run_sweep.hpp"

using namespace erosion;
namespace fs = std::filesystem;

TEST_CASE("A case file reads back what was written, and only for its own hash", "[unit][store]") {
  const SweepSpec s = load_sweep_spec(std::string(EROSION_SOURCE_DIR) + "/tests/specs/good-small.json");
  auto cases = expand_sweep(s);
  Observer obs;
  const CaseResult r = run_case(cases[0].spec, obs);
  REQUIRE(r.status == CaseStatus::ok);
  const fs::path dir = fs::temp_directory_path() / "erosion-store-test";
  fs::remove_all(dir);
  write_case_file(dir.string(), cases[0], r, "test");
  for (const auto& e : fs::directory_iterator(dir / "cases"))
    CHECK(e.path().filename().string()[0] != '.');  // the temporary was renamed away

  const auto back = read_case_file(dir.string(), cases[0]);
  REQUIRE(back);
  CHECK(back->result.cumulative_mass_loss_kg.size() == 5);
  CHECK(back->result.cumulative_mass_loss_kg[4] == Approx(r.cumulative_mass_loss_kg[4]).epsilon(1e-14));
  CHECK(back->result.impacts[0].peak_force_n == r.impacts[0].peak_force_n);
  CHECK(back->result.crater_depth_m == r.crater_depth_m);
  CHECK(back->code_version == "test");

  SweepCase other = cases[0];
  other.param_hash = "0000000000000000";  // same id, different parameters
  std::string why;
  CHECK_FALSE(read_case_file(dir.string(), other, why));
  CHECK(why == "holds a case of another spec (parameter hash " + cases[0].param_hash +
                   ", this spec's 0000000000000000)");
  CHECK(read_case_file(dir.string(), cases[0], why));
  CHECK(why.empty());
  fs::remove_all(dir);
}

TEST_CASE("Durable files: each process writes its own temporary; only a gone writer's is stale", "[unit][store]") {
  const fs::path dir = fs::temp_directory_path() / "erosion-temporaries-test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path mine = temporary_path(dir / "a.h5");
  const std::string name = mine.filename().string();
  CHECK(name.rfind(".a.h5~", 0) == 0);
  const std::string host = name.substr(6, name.rfind('~') - 6);
  auto touch = [&](const std::string& n) {
    std::ofstream(dir / n) << "x";
    return dir / n;
  };
  CHECK(is_stale_temporary(touch(name)));                       // this process: nothing of ours in flight
  CHECK(is_stale_temporary(touch(".a.h5.tmp")));                // no writer named (older builds)
  CHECK(is_stale_temporary(touch(".a.h5~" + host + "~999999999.tmp")));  // this host, no such process
  CHECK_FALSE(is_stale_temporary(touch(".a.h5~" + host + "~1.tmp")));    // this host, pid 1 is alive
  const fs::path other = touch(".a.h5~another-node.cluster~1234.tmp");
  CHECK_FALSE(is_stale_temporary(other));  // another host may still be writing it
  fs::last_write_time(other, fs::file_time_type::clock::now() - std::chrono::hours(25));
  CHECK(is_stale_temporary(other));        // ... unless it has not been touched for a day
  CHECK_FALSE(is_stale_temporary(touch("a.h5")));  // not a temporary
  fs::remove_all(dir);
}

namespace {
// Fault injection through the case store's test seam: fail the write at one
// stage, as a crash (or a full disk) would part-way through.
CaseWriteStage fail_at = CaseWriteStage::attributes_written;
int writes_before_failure = 0;  // complete writes to allow before the failing one
void failing_hook(CaseWriteStage stage) {
  if (stage != fail_at) return;
  if (writes_before_failure-- > 0) return;
  throw std::runtime_error("injected fault");
}
struct HookGuard {  // reset the seam even when a check throws
  ~HookGuard() { set_case_write_hook(nullptr); }
};

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}
}  // namespace

TEST_CASE("Case store: a write that fails part-way leaves nothing under the final name", "[unit][store]") {
  const SweepSpec s = load_sweep_spec(std::string(EROSION_SOURCE_DIR) + "/tests/specs/good-small.json");
  const auto cases = expand_sweep(s);
  Observer obs;
  const CaseResult r = run_case(cases[0].spec, obs);
  const fs::path dir = fs::temp_directory_path() / "erosion-store-fault-test";
  const std::string final_path = case_file_path(dir.string(), cases[0].spec.id);
  HookGuard guard;
  // Half-way (attributes in, datasets not) and at the end (all written, not
  // flushed or closed): with a write straight to the final path, the first
  // leaves a partial file there and the second one that even reads back whole.
  for (CaseWriteStage stage : {CaseWriteStage::attributes_written, CaseWriteStage::datasets_written}) {
    INFO("fault at stage " << static_cast<int>(stage));
    fs::remove_all(dir);
    fail_at = stage;
    writes_before_failure = 0;
    set_case_write_hook(&failing_hook);
    CHECK_THROWS_WITH(write_case_file(dir.string(), cases[0], r, "test"), "injected fault");
    set_case_write_hook(nullptr);
    CHECK_FALSE(fs::exists(final_path));
    CHECK_FALSE(read_case_file(dir.string(), cases[0]));  // a resume runs the case again
    // What is left is the temporary, which the next run deletes before it starts.
    CHECK(names_in(dir / "cases") ==
          std::vector<std::string>{temporary_path(final_path).filename().string()});
    remove_stale_temporaries(dir.string());
    CHECK(names_in(dir / "cases").empty());
    // The rerun writes the case whole.
    write_case_file(dir.string(), cases[0], r, "test");
    const auto back = read_case_file(dir.string(), cases[0]);
    REQUIRE(back);
    REQUIRE(back->result.cumulative_mass_loss_kg.size() == r.cumulative_mass_loss_kg.size());
    CHECK(back->result.cumulative_mass_loss_kg.back() == Approx(r.cumulative_mass_loss_kg.back()).epsilon(1e-14));
  }
  fs::remove_all(dir);
}

TEST_CASE("Case store: a sweep whose third case write fails resumes from the two stored cases", "[unit][store][resume]") {
  const SweepSpec s = load_sweep_spec(std::string(EROSION_SOURCE_DIR) + "/tests/specs/good-small.json");
  const auto cases = expand_sweep(s);
  const fs::path dir = fs::temp_directory_path() / "erosion-store-resume-test";
  fs::remove_all(dir);
  HookGuard guard;
  RunOptions opt;
  opt.jobs = 1;  // cases finish in order: the failing write is the third case's
  opt.quiet = true;
  std::atomic<bool> stop{false};
  fail_at = CaseWriteStage::attributes_written;
  writes_before_failure = 2;
  set_case_write_hook(&failing_hook);
  // The write error ends the sweep as an exception (the command prints it and
  // exits 3), after the pool has stopped its workers: no std::terminate.
  CHECK_THROWS_WITH(run_sweep(s, dir.string(), opt, stop), "injected fault");
  set_case_write_hook(nullptr);
  std::size_t stored = 0;
  for (const auto& c : cases) stored += read_case_file(dir.string(), c).has_value();
  CHECK(stored == 2);
  CHECK_FALSE(fs::exists(dir / "summary.json"));
  // The rerun deletes the temporary, reuses the two, runs the rest, reduces.
  CHECK(run_sweep(s, dir.string(), opt, stop) == RunOutcome::all_ok);
  for (const auto& c : cases) CHECK(read_case_file(dir.string(), c));
  CHECK(fs::exists(dir / "summary.json"));
  for (const auto& name : names_in(dir / "cases")) CHECK(name[0] != '.');
  fs::remove_all(dir);
}
