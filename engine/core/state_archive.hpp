#pragma once
// The state of a run as named arrays, to save a case after an impact and
// restore it bit for bit (a checkpoint). Each stateful class lists its state
// once, in one function taking the archive: saving copies the members in,
// loading copies them out (a missing or mis-sized entry throws). The archive
// knows no file format: sweeps/ writes it to HDF5.
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace erosion {

class StateArchive {
 public:
  enum class Mode { save, load };
  explicit StateArchive(Mode mode) : mode_(mode) {}
  Mode mode() const { return mode_; }
  bool saving() const { return mode_ == Mode::save; }

  // Names are prefixed by the current scope ("sph/", "fe/", ...).
  void scope(const std::string& prefix) { prefix_ = prefix.empty() ? "" : prefix + "/"; }

  void field(const std::string& name, std::vector<double>& v) { io(f64, name, v); }
  void field(const std::string& name, std::vector<std::uint8_t>& v) { io(u8, name, v); }
  void field(const std::string& name, std::vector<std::int32_t>& v) { io(i32, name, v); }
  void field(const std::string& name, std::vector<std::int64_t>& v) { io(i64, name, v); }
  void field(const std::string& name, double& x) { scalar(f64, name, x); }
  void field(const std::string& name, std::int64_t& x) { scalar(i64, name, x); }
  void field(const std::string& name, int& x) { integer(name, x); }
  void field(const std::string& name, std::size_t& x) { integer(name, x); }
  void field(const std::string& name, bool& x) {
    std::vector<std::uint8_t> v{static_cast<std::uint8_t>(x)};
    io(u8, name, v);
    x = v.at(0) != 0;
  }
  void field(const std::string& name, std::string& s) {
    std::vector<std::uint8_t> v(s.begin(), s.end());
    io(u8, name, v);
    s.assign(v.begin(), v.end());
  }

  // The entries, by type (what a file format writes and reads back).
  std::map<std::string, std::vector<double>> f64;
  std::map<std::string, std::vector<std::uint8_t>> u8;
  std::map<std::string, std::vector<std::int32_t>> i32;
  std::map<std::string, std::vector<std::int64_t>> i64;

 private:
  template <class T>
  void io(std::map<std::string, std::vector<T>>& store, const std::string& name, std::vector<T>& v) {
    const std::string key = prefix_ + name;
    if (saving()) {
      store[key] = v;
      return;
    }
    const auto it = store.find(key);
    if (it == store.end()) throw std::runtime_error("checkpoint: no entry '" + key + "'");
    v = it->second;
  }
  template <class T>
  void scalar(std::map<std::string, std::vector<T>>& store, const std::string& name, T& x) {
    std::vector<T> v{x};
    io(store, name, v);
    if (v.size() != 1) throw std::runtime_error("checkpoint: entry '" + prefix_ + name + "' is not a scalar");
    x = v[0];
  }
  template <class I>
  void integer(const std::string& name, I& x) {
    std::int64_t y = static_cast<std::int64_t>(x);
    scalar(i64, name, y);
    x = static_cast<I>(y);
  }

  Mode mode_;
  std::string prefix_;
};

}  // namespace erosion
