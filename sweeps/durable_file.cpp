#include "sweeps/durable_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <string>

namespace erosion {

namespace fs = std::filesystem;

namespace {

std::string host_name() {
  char buf[256] = {0};
  if (::gethostname(buf, sizeof buf - 1) != 0) return "host";
  std::string h(buf);
  for (char& c : h)
    if (c == '~' || c == '/') c = '_';  // the name's separators
  return h.empty() ? "host" : h;
}

}  // namespace

void fsync_path(const fs::path& path, bool directory) {
  const int fd = ::open(path.c_str(), directory ? O_RDONLY | O_DIRECTORY : O_RDONLY);
  if (fd >= 0) {
    ::fsync(fd);
    ::close(fd);
  }
}

fs::path temporary_path(const fs::path& path) {
  static const std::string writer = host_name() + "~" + std::to_string(::getpid());
  return path.parent_path() / ("." + path.filename().string() + "~" + writer + ".tmp");
}

bool is_stale_temporary(const fs::path& tmp) {
  const std::string name = tmp.filename().string();
  if (name.size() < 6 || name[0] != '.' || name.compare(name.size() - 4, 4, ".tmp") != 0) return false;
  const std::string stem = name.substr(0, name.size() - 4);
  const auto pid_sep = stem.rfind('~');
  const auto host_sep = pid_sep == std::string::npos || pid_sep == 0 ? std::string::npos : stem.rfind('~', pid_sep - 1);
  if (host_sep == std::string::npos) return true;  // no writer named: an older build's temporary
  const std::string host = stem.substr(host_sep + 1, pid_sep - host_sep - 1);
  long pid = 0;
  try {
    pid = std::stol(stem.substr(pid_sep + 1));
  } catch (...) {
    return true;
  }
  if (host == host_name()) {
    if (pid == ::getpid()) return true;
    return ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
  }
  std::error_code ec;
  const auto written = fs::last_write_time(tmp, ec);
  if (ec) return false;
  return fs::file_time_type::clock::now() - written > std::chrono::hours(24);
}

}  // namespace erosion
