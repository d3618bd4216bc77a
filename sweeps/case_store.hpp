#pragma once
// One HDF5 file per finished case, DIR/cases/<id>.h5, written to a temporary
// name, flushed to disk and renamed, so a file that exists is complete. A
// rerun reuses a file whose parameter hash matches (resume = skip what is
// done). Layout: results-schema/results-h5.md.
#include <H5Cpp.h>

#include <optional>
#include <string>

#include "api/case_result.hpp"
#include "sweeps/expand.hpp"

namespace erosion {

struct StoredCase {
  std::string id;
  std::string param_hash;
  std::string tier;
  std::string code_version;  // of the build that ran the case
  double angle_deg = 0, velocity_m_s = 0;
  CaseResult result;
};

std::string case_file_path(const std::string& dir, const std::string& id);
void write_case_file(const std::string& dir, const SweepCase& c, const CaseResult& r,
                     const std::string& code_version);
// The stored case if its file exists, is complete and its hash matches.
std::optional<StoredCase> read_case_file(const std::string& dir, const SweepCase& c);
// The same; when a file exists but is not used, `why` says why (another spec's
// case under this id, another file format, unreadable), else it is empty.
std::optional<StoredCase> read_case_file(const std::string& dir, const SweepCase& c, std::string& why);
// Writes the case's attributes and datasets into an open group (case files and results.h5).
void write_case_group(H5::Group& g, const SweepCase& c, const CaseResult& r,
                      const std::string& code_version);
// Removes the temporaries of writers that are gone (durable_file.hpp: is_stale_temporary).
void remove_stale_temporaries(const std::string& dir);

// Test seam for the atomic write: when set, write_case_file calls the hook at
// each stage of the write, and a hook that throws stops the write there, as a
// crash would. nullptr (the default) in normal use; tests set and reset it.
enum class CaseWriteStage {
  attributes_written,  // half-way: the attributes are in the file, the datasets not yet
  datasets_written,    // all written, not yet flushed or closed
};
using CaseWriteHook = void (*)(CaseWriteStage);
void set_case_write_hook(CaseWriteHook hook);

}  // namespace erosion
