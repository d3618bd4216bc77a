#pragma once
// Per-impact checkpoints on disk: DIR/checkpoints/<history key>.h5, one per
// case history (the same case with any impact count shares it), replaced
// atomically after every impact (temporary, fsync, rename), so that a case
// killed at any moment resumes from its last finished impact and a finished
// case can be extended. A checkpoint of another code version or history is
// not read.
#include <string>

#include "core/state_archive.hpp"

namespace erosion {

std::string checkpoint_path(const std::string& dir, const std::string& history_key);

void write_checkpoint(const std::string& path, const StateArchive& a, const std::string& code_version,
                      const std::string& history_key);
// False (and why) if there is none or it is not this history's or this code's.
bool read_checkpoint(const std::string& path, StateArchive& a, const std::string& code_version,
                     const std::string& history_key, std::string& why);

}  // namespace erosion
