#include "sweeps/snapshot_writer.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numeric>

#include "sweeps/h5_util.hpp"

namespace erosion {

namespace fs = std::filesystem;

namespace {

std::string group_name(int index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "/snapshot_%05d", index);
  return buf;
}

void write_ints(H5::Group& g, const std::string& name, const std::vector<std::int32_t>& v, std::size_t cols) {
  hsize_t dims[2] = {v.size() / cols, cols};
  H5::DataSet ds = g.createDataSet(name, H5::PredType::NATIVE_INT32, H5::DataSpace(2, dims));
  if (!v.empty()) ds.write(v.data(), H5::PredType::NATIVE_INT32);
}

void write_named(H5::Group& g, const std::vector<std::pair<std::string, std::vector<double>>>& fields) {
  for (const auto& [name, v] : fields) h5::write_vector(g, name, v, name == "failed" ? "1 = failed" : "");
}

std::vector<std::string> names(const std::vector<std::pair<std::string, std::vector<double>>>& fields) {
  std::vector<std::string> out;
  for (const auto& f : fields) out.push_back(f.first);
  return out;
}

std::string item(const std::string& h5, const std::string& path, std::size_t rows, std::size_t cols,
                 bool integer = false) {
  const std::string dims = cols > 1 ? std::to_string(rows) + " " + std::to_string(cols) : std::to_string(rows);
  return std::string("<DataItem Dimensions=\"") + dims + "\" NumberType=\"" + (integer ? "Int" : "Float") +
         "\" Precision=\"" + (integer ? "4" : "8") + "\" Format=\"HDF\">" + h5 + ":" + path + "</DataItem>";
}

}  // namespace

SnapshotWriter::SnapshotWriter(const std::string& dir, const std::string& id) {
  const fs::path d = fs::path(dir) / "snapshots";
  fs::create_directories(d);
  h5_name_ = id + ".h5";
  h5_path_ = (d / h5_name_).string();
  xmf_path_ = (d / (id + ".xmf")).string();
}

void SnapshotWriter::write(const Snapshot& s) {
  {
    std::lock_guard<std::mutex> lock(h5::library_mutex());
    H5::H5File file(h5_path_, written_.empty() ? H5F_ACC_TRUNC : H5F_ACC_RDWR);
    H5::Group g = file.createGroup(group_name(s.index));
    h5::write_attr(g, "time_s", s.time_s);
    const std::size_t np = s.particle_xyz.size() / 3, nn = s.node_xyz.size() / 3, ns = s.sphere_radius.size();
    H5::Group gp = g.createGroup("particles");
    h5::write_matrix(gp, "xyz", s.particle_xyz, np, 3, "m");
    h5::write_matrix(gp, "velocity", s.particles.velocity, np, 3, "m/s");
    std::vector<std::int32_t> ids(np);
    std::iota(ids.begin(), ids.end(), 0);
    write_ints(gp, "vertices", ids, 1);
    write_named(gp, s.particles.scalars);
    H5::Group gm = g.createGroup("mesh");
    h5::write_matrix(gm, "xyz", s.node_xyz, nn, 3, "m");
    h5::write_matrix(gm, "velocity", s.node_velocity, nn, 3, "m/s");
    write_ints(gm, "hexes", s.hexes, 8);
    write_named(gm, s.element_scalars);
    H5::Group gs = g.createGroup("spheres");
    h5::write_matrix(gs, "xyz", s.sphere_xyz, ns, 3, "m");
    h5::write_vector(gs, "radius", s.sphere_radius, "m");
    std::vector<std::int32_t> sids(ns);
    std::iota(sids.begin(), sids.end(), 0);
    write_ints(gs, "vertices", sids, 1);
    file.flush(H5F_SCOPE_GLOBAL);
    written_.push_back({s.index, s.time_s, np, nn, s.hexes.size() / 8, ns, names(s.particles.scalars),
                        names(s.element_scalars)});
  }
  write_xmf();
}

void SnapshotWriter::write_xmf() const {
  const fs::path tmp = fs::path(xmf_path_).parent_path() / ("." + fs::path(xmf_path_).filename().string() + ".tmp");
  {
    std::ofstream f(tmp);
    const std::string& h5 = h5_name_;
    f << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
      << "  <Grid Name=\"case\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const Written& w : written_) {
      const std::string g = group_name(w.index);
      f << "   <Grid Name=\"t" << w.index << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
        << "    <Time Value=\"" << w.time_s << "\"/>\n";
      auto points = [&](const char* name, const std::string& sub, std::size_t n) {
        f << "    <Grid Name=\"" << name << "\" GridType=\"Uniform\">\n"
          << "     <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\" NodesPerElement=\"1\">"
          << item(h5, g + sub + "/vertices", n, 1, true) << "</Topology>\n"
          << "     <Geometry GeometryType=\"XYZ\">" << item(h5, g + sub + "/xyz", n, 3) << "</Geometry>\n";
      };
      if (w.particles > 0) {
        points("particles", "/particles", w.particles);
        f << "     <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">"
          << item(h5, g + "/particles/velocity", w.particles, 3) << "</Attribute>\n";
        for (const auto& n : w.particle_scalars)
          f << "     <Attribute Name=\"" << n << "\" AttributeType=\"Scalar\" Center=\"Node\">"
            << item(h5, g + "/particles/" + n, w.particles, 1) << "</Attribute>\n";
        f << "    </Grid>\n";
      }
      if (w.hexes > 0) {
        f << "    <Grid Name=\"mesh\" GridType=\"Uniform\">\n"
          << "     <Topology TopologyType=\"Hexahedron\" NumberOfElements=\"" << w.hexes << "\">"
          << item(h5, g + "/mesh/hexes", w.hexes, 8, true) << "</Topology>\n"
          << "     <Geometry GeometryType=\"XYZ\">" << item(h5, g + "/mesh/xyz", w.nodes, 3) << "</Geometry>\n"
          << "     <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">"
          << item(h5, g + "/mesh/velocity", w.nodes, 3) << "</Attribute>\n";
        for (const auto& n : w.element_scalars)
          f << "     <Attribute Name=\"" << n << "\" AttributeType=\"Scalar\" Center=\"Cell\">"
            << item(h5, g + "/mesh/" + n, w.hexes, 1) << "</Attribute>\n";
        f << "    </Grid>\n";
      }
      if (w.spheres > 0) {
        points("spheres", "/spheres", w.spheres);
        f << "     <Attribute Name=\"radius\" AttributeType=\"Scalar\" Center=\"Node\">"
          << item(h5, g + "/spheres/radius", w.spheres, 1) << "</Attribute>\n    </Grid>\n";
      }
      f << "   </Grid>\n";
    }
    f << "  </Grid>\n </Domain>\n</Xdmf>\n";
    if (!f) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, xmf_path_);
}

}  // namespace erosion
