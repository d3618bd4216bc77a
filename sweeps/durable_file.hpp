#pragma once
// Files that are whole or absent: written to a temporary beside the final
// name, flushed to disk, renamed (atomic on POSIX), and the directory
// flushed, so that a reader or a resumed run never sees half a file.
#include <filesystem>

namespace erosion {

// fsync of a file or (directory = true) of a directory; errors are ignored.
void fsync_path(const std::filesystem::path& path, bool directory);

// `write(tmp)` writes the content to `.<name>.tmp`; then fsync, rename, fsync of the folder.
template <class WriteFn>
void atomic_write(const std::filesystem::path& path, WriteFn write) {
  const std::filesystem::path tmp = path.parent_path() / ("." + path.filename().string() + ".tmp");
  write(tmp);
  fsync_path(tmp, false);
  std::filesystem::rename(tmp, path);
  fsync_path(path.parent_path(), true);
}

}  // namespace erosion
