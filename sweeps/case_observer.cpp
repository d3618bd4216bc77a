#include "sweeps/case_observer.hpp"

#include <H5Cpp.h>

#include <cstdio>
#include <cstdlib>

#include "sweeps/checkpoint_store.hpp"
#include "sweeps/snapshot_writer.hpp"

namespace erosion {

CaseObserver::CaseObserver(const std::atomic<bool>& stop, const std::atomic<bool>& abort, std::mutex& print,
                           const SnapshotOptions& snapshots, const CheckpointOptions& checkpoints)
    : stop_(stop), abort_(abort), print_(print), snapshots_(snapshots), checkpoints_(checkpoints) {}

CaseObserver::~CaseObserver() = default;

void CaseObserver::start(const CaseSpec& c) {
  id_ = c.id;
  history_ = c.history_key;
  writer_.reset();
}

void CaseObserver::note(const std::string& line) {
  std::lock_guard<std::mutex> lock(print_);
  std::fprintf(stderr, "  %s: %s\n", id_.c_str(), line.c_str());
}

void CaseObserver::save_checkpoint(const StateArchive& a) {
  try {
    write_checkpoint(checkpoint_path(checkpoints_.dir, history_), a, checkpoints_.code_version, history_);
  } catch (const std::exception& e) {  // the case goes on; only a resume would lose
    note(std::string("checkpoint not written: ") + e.what());
  } catch (const H5::Exception& e) {
    note("checkpoint not written: " + e.getDetailMsg());
  }
}

bool CaseObserver::load_checkpoint(StateArchive& a) {
  std::string why;
  const bool ok =
      read_checkpoint(checkpoint_path(checkpoints_.dir, history_), a, checkpoints_.code_version, history_, why);
  if (!ok && !why.empty()) note("checkpoint not used: " + why);
  return ok;
}

void CaseObserver::snapshot(const Snapshot& s) {
  try {
    if (!writer_) writer_ = std::make_unique<SnapshotWriter>(snapshots_.dir, id_);
    writer_->write(s);
  } catch (const std::exception& e) {  // a snapshot lost is reported, the case goes on
    note(std::string("snapshot ") + std::to_string(s.index) + " not written: " + e.what());
  } catch (const H5::Exception& e) {
    note(std::string("snapshot ") + std::to_string(s.index) + " not written: " + e.getDetailMsg());
  }
}

int test_case_delay_ms() {
  const char* v = std::getenv("EROSION_TEST_CASE_DELAY_MS");
  return v ? std::atoi(v) : 0;
}

}  // namespace erosion
