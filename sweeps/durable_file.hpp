#pragma once
// Files that are whole or absent: written to a temporary beside the final
// name, flushed to disk, renamed (atomic on POSIX), and the directory
// flushed, so that a reader or a resumed run never sees half a file.
//
// Each writing process has its own temporary name (host and process id in
// it): MPI ranks and job-array shards that share one output folder never
// write into each other's temporaries, and a run removes only the
// temporaries of writers that are gone.
#include <filesystem>

namespace erosion {

// fsync of a file or (directory = true) of a directory; errors are ignored.
void fsync_path(const std::filesystem::path& path, bool directory);

// The temporary this process writes `path` through: `.<name>~<host>~<pid>.tmp`.
std::filesystem::path temporary_path(const std::filesystem::path& path);

// A temporary cut off mid-write: one of this host whose process is gone (or is
// this one: called before a run writes anything), one without a writer in its
// name, or one of another host not touched for a day (that host may still be
// writing it, so younger ones stay).
bool is_stale_temporary(const std::filesystem::path& tmp);

// `write(tmp)` writes the content to temporary_path(path); then fsync, rename, fsync of the folder.
template <class WriteFn>
void atomic_write(const std::filesystem::path& path, WriteFn write) {
  const std::filesystem::path tmp = temporary_path(path);
  write(tmp);
  fsync_path(tmp, false);
  std::filesystem::rename(tmp, path);
  fsync_path(path.parent_path(), true);
}

}  // namespace erosion
