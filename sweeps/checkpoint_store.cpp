#include "sweeps/checkpoint_store.hpp"

#include <filesystem>

#include "sweeps/durable_file.hpp"
#include "sweeps/h5_util.hpp"

namespace erosion {

namespace fs = std::filesystem;

namespace {
constexpr const char* kFormat = "erosion-checkpoint/1";

// Archive names hold '/' (scopes); HDF5 would read them as paths.
std::string dataset_name(std::string key) {
  for (char& c : key)
    if (c == '/') c = ':';
  return key;
}
std::string key_name(std::string name) {
  for (char& c : name)
    if (c == ':') c = '/';
  return name;
}

template <class T>
void write_group(H5::H5File& f, const char* group, const std::map<std::string, std::vector<T>>& store,
                 const H5::PredType& type) {
  H5::Group g = f.createGroup(group);
  for (const auto& [key, v] : store) {
    hsize_t dims[1] = {v.size()};
    H5::DataSet ds = g.createDataSet(dataset_name(key), type, H5::DataSpace(1, dims));
    if (!v.empty()) ds.write(v.data(), type);
  }
}

template <class T>
void read_group(H5::H5File& f, const char* group, std::map<std::string, std::vector<T>>& store,
                const H5::PredType& type) {
  H5::Group g = f.openGroup(group);
  for (hsize_t i = 0; i < g.getNumObjs(); ++i) {
    const std::string name = g.getObjnameByIdx(i);
    H5::DataSet ds = g.openDataSet(name);
    std::vector<T> v(static_cast<std::size_t>(ds.getSpace().getSimpleExtentNpoints()));
    if (!v.empty()) ds.read(v.data(), type);
    store[key_name(name)] = std::move(v);
  }
}
}  // namespace

std::string checkpoint_path(const std::string& dir, const std::string& history_key) {
  return (fs::path(dir) / "checkpoints" / (history_key + ".h5")).string();
}

void write_checkpoint(const std::string& path, const StateArchive& a, const std::string& code_version,
                      const std::string& history_key) {
  const fs::path final_path(path);
  fs::create_directories(final_path.parent_path());
  // Atomic: a reader sees the last impact's state or the one before.
  atomic_write(final_path, [&](const fs::path& tmp) {
    std::lock_guard<std::mutex> lock(h5::library_mutex());
    H5::H5File f(tmp.string(), H5F_ACC_TRUNC);
    H5::Group root = f.openGroup("/");
    h5::write_attr(root, "format", std::string(kFormat));
    h5::write_attr(root, "code_version", code_version);
    h5::write_attr(root, "history_key", history_key);
    write_group(f, "f64", a.f64, H5::PredType::NATIVE_DOUBLE);
    write_group(f, "u8", a.u8, H5::PredType::NATIVE_UINT8);
    write_group(f, "i32", a.i32, H5::PredType::NATIVE_INT32);
    write_group(f, "i64", a.i64, H5::PredType::NATIVE_INT64);
    f.flush(H5F_SCOPE_GLOBAL);
  });
}

bool read_checkpoint(const std::string& path, StateArchive& a, const std::string& code_version,
                     const std::string& history_key, std::string& why) {
  if (!fs::exists(path)) return false;
  try {
    std::lock_guard<std::mutex> lock(h5::library_mutex());
    H5::Exception::dontPrint();
    H5::H5File f(path, H5F_ACC_RDONLY);
    H5::Group root = f.openGroup("/");
    if (!h5::has_attr(root, "format") || h5::read_attr_string(root, "format") != kFormat) {
      why = "not an " + std::string(kFormat) + " file";
      return false;
    }
    if (h5::read_attr_string(root, "history_key") != history_key) {
      why = "of another case";
      return false;
    }
    const std::string version = h5::read_attr_string(root, "code_version");
    if (version != code_version) {
      why = "written by " + version + ", this is " + code_version;
      return false;
    }
    read_group(f, "f64", a.f64, H5::PredType::NATIVE_DOUBLE);
    read_group(f, "u8", a.u8, H5::PredType::NATIVE_UINT8);
    read_group(f, "i32", a.i32, H5::PredType::NATIVE_INT32);
    read_group(f, "i64", a.i64, H5::PredType::NATIVE_INT64);
    return true;
  } catch (const H5::Exception& e) {
    why = "unreadable: " + e.getDetailMsg();
    return false;
  }
}

}  // namespace erosion
