#pragma once
// Small helpers over the HDF5 C++ API: scalar attributes and 1-D/2-D double
// datasets carrying a "units" attribute. While a sweep runs, the writer
// thread writes case files and workers write snapshot files: both hold
// library_mutex(), so that an HDF5 built without thread safety is safe too.
#include <H5Cpp.h>

#include <mutex>
#include <string>
#include <vector>

namespace erosion::h5 {

std::mutex& library_mutex();

void write_attr(H5::H5Object& obj, const std::string& name, const std::string& value);
void write_attr(H5::H5Object& obj, const std::string& name, double value);
void write_attr(H5::H5Object& obj, const std::string& name, long long value);
std::string read_attr_string(const H5::H5Object& obj, const std::string& name);
double read_attr_double(const H5::H5Object& obj, const std::string& name);
long long read_attr_int(const H5::H5Object& obj, const std::string& name);
bool has_attr(const H5::H5Object& obj, const std::string& name);

void write_vector(H5::Group& g, const std::string& name, const std::vector<double>& v,
                  const std::string& units);
void write_matrix(H5::Group& g, const std::string& name, const std::vector<double>& row_major,
                  std::size_t rows, std::size_t cols, const std::string& units);
std::vector<double> read_vector(const H5::Group& g, const std::string& name);

}  // namespace erosion::h5
