#include "sweeps/h5_util.hpp"

namespace erosion::h5 {

std::mutex& library_mutex() {
  static std::mutex m;
  return m;
}

void write_attr(H5::H5Object& obj, const std::string& name, const std::string& value) {
  H5::StrType type(H5::PredType::C_S1, H5T_VARIABLE);
  obj.createAttribute(name, type, H5::DataSpace(H5S_SCALAR)).write(type, value);
}

void write_attr(H5::H5Object& obj, const std::string& name, double value) {
  obj.createAttribute(name, H5::PredType::NATIVE_DOUBLE, H5::DataSpace(H5S_SCALAR))
      .write(H5::PredType::NATIVE_DOUBLE, &value);
}

void write_attr(H5::H5Object& obj, const std::string& name, long long value) {
  obj.createAttribute(name, H5::PredType::NATIVE_LLONG, H5::DataSpace(H5S_SCALAR))
      .write(H5::PredType::NATIVE_LLONG, &value);
}

std::string read_attr_string(const H5::H5Object& obj, const std::string& name) {
  H5::Attribute a = obj.openAttribute(name);
  std::string out;
  a.read(a.getStrType(), out);
  return out;
}

double read_attr_double(const H5::H5Object& obj, const std::string& name) {
  double v = 0;
  obj.openAttribute(name).read(H5::PredType::NATIVE_DOUBLE, &v);
  return v;
}

long long read_attr_int(const H5::H5Object& obj, const std::string& name) {
  long long v = 0;
  obj.openAttribute(name).read(H5::PredType::NATIVE_LLONG, &v);
  return v;
}

bool has_attr(const H5::H5Object& obj, const std::string& name) { return obj.attrExists(name); }

void write_vector(H5::Group& g, const std::string& name, const std::vector<double>& v,
                  const std::string& units) {
  hsize_t dims[1] = {v.size()};
  H5::DataSet ds = g.createDataSet(name, H5::PredType::NATIVE_DOUBLE, H5::DataSpace(1, dims));
  if (!v.empty()) ds.write(v.data(), H5::PredType::NATIVE_DOUBLE);
  write_attr(ds, "units", units);
}

void write_matrix(H5::Group& g, const std::string& name, const std::vector<double>& row_major,
                  std::size_t rows, std::size_t cols, const std::string& units) {
  hsize_t dims[2] = {rows, cols};
  H5::DataSet ds = g.createDataSet(name, H5::PredType::NATIVE_DOUBLE, H5::DataSpace(2, dims));
  if (!row_major.empty()) ds.write(row_major.data(), H5::PredType::NATIVE_DOUBLE);
  write_attr(ds, "units", units);
}

std::vector<double> read_vector(const H5::Group& g, const std::string& name) {
  H5::DataSet ds = g.openDataSet(name);
  const hssize_t n = ds.getSpace().getSimpleExtentNpoints();
  std::vector<double> v(static_cast<std::size_t>(n));
  if (n > 0) ds.read(v.data(), H5::PredType::NATIVE_DOUBLE);
  return v;
}

}  // namespace erosion::h5
