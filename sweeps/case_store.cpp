#include "sweeps/case_store.hpp"

#include <atomic>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "sweeps/durable_file.hpp"
#include "sweeps/h5_util.hpp"

namespace erosion {

namespace fs = std::filesystem;

namespace {

constexpr const char* kFormat = "erosion-case/3";

template <class F>
std::vector<double> per_impact(const CaseResult& r, F field) {
  std::vector<double> v;
  for (const auto& im : r.impacts) v.push_back(field(im));
  return v;
}

// The energy histories by dataset name.
template <class H>
auto energy_columns(H& e) {
  return std::vector<std::pair<std::string, decltype(&e.total)>>{
      {"kinetic_spheres_j", &e.kinetic_spheres}, {"kinetic_target_j", &e.kinetic_target},
      {"internal_j", &e.internal},               {"contact_j", &e.contact},
      {"viscous_j", &e.viscous},                 {"hourglass_j", &e.hourglass},
      {"boundary_j", &e.boundary},               {"eroded_j", &e.eroded},
      {"settling_j", &e.settling},               {"total_j", &e.total}};
}

// Test seam (set_case_write_hook): nullptr in normal use.
std::atomic<CaseWriteHook> case_write_hook{nullptr};

void at_stage(CaseWriteStage stage) {
  if (const CaseWriteHook hook = case_write_hook.load()) hook(stage);
}

void write_case_attributes(H5::Group& g, const SweepCase& c, const CaseResult& r,
                           const std::string& code_version) {
  using namespace h5;
  write_attr(g, "format", std::string(kFormat));
  write_attr(g, "id", c.spec.id);
  write_attr(g, "param_hash", c.param_hash);
  write_attr(g, "case_json", c.canonical.dump());
  write_attr(g, "tier", std::string(tier_name(c.spec.model.tier)));
  write_attr(g, "status", std::string(status_name(r.status)));
  write_attr(g, "diagnostics", r.diagnostics);
  write_attr(g, "code_version", code_version);
  write_attr(g, "angle_deg", c.spec.angle_deg);
  write_attr(g, "velocity_m_s", c.spec.velocity_m_s);
  write_attr(g, "wall_time_s", r.wall_time_s);
  write_attr(g, "steps", r.steps);
  for (std::size_t k = 0; k < kLoopPhaseNames.size(); ++k)
    write_attr(g, std::string("phase_time_") + kLoopPhaseNames[k] + "_s", r.phase_times.seconds[k]);
  write_attr(g, "crater_depth_m", r.crater_depth_m);
  write_attr(g, "lip_height_m", r.lip_height_m);
  write_attr(g, "pile_up_volume_m3", r.pile_up_volume_m3);
  write_attr(g, "crater_volume_m3", r.crater_volume_m3);
  write_attr(g, "plastic_volume_m3", r.plastic_volume_m3);
  write_attr(g, "impacting_mass_per_impact_kg", r.impacting_mass_per_impact_kg);
  write_attr(g, "loss_quantum_kg", r.loss_quantum_kg);
  write_attr(g, "energy_balance_error", r.energy_balance_error);
  write_attr(g, "energy_transfer_error", r.energy_transfer_error);
  write_attr(g, "hourglass_energy_ratio", r.hourglass_energy_ratio);
  write_attr(g, "particles", r.particles);
  write_attr(g, "elements", r.elements);
  write_attr(g, "spacing_m", r.scene.spacing_m);
  write_attr(g, "zone_half_width_x_m", r.scene.zone_half_width_x_m);
  write_attr(g, "zone_half_width_y_m", r.scene.zone_half_width_y_m);
  write_attr(g, "zone_depth_m", r.scene.zone_depth_m);
  write_attr(g, "block_half_width_m", r.scene.block_half_width_m);
  write_attr(g, "block_depth_m", r.scene.block_depth_m);
}

void write_case_datasets(H5::Group& g, const CaseResult& r) {
  using namespace h5;

  std::vector<double> loss_mg, impacting_g;
  for (std::size_t i = 0; i < r.cumulative_mass_loss_kg.size(); ++i) {
    loss_mg.push_back(r.cumulative_mass_loss_kg[i] * 1e6);
    impacting_g.push_back((i + 1) * r.impacting_mass_per_impact_kg * 1e3);
  }
  write_vector(g, "cumulative_mass_loss_mg", loss_mg, "mg");
  write_vector(g, "cumulative_impacting_mass_g", impacting_g, "g");
  std::vector<double> detached_mg;
  for (double kg : r.cumulative_detached_mass_kg) detached_mg.push_back(kg * 1e6);
  write_vector(g, "cumulative_detached_mass_mg", detached_mg, "mg");
  H5::Group pr = g.createGroup("profiles");
  write_vector(pr, "crater_x_m", r.crater_profile_x_m, "m");
  write_vector(pr, "crater_z_m", r.crater_profile_z_m, "m (surface height, < 0 below the original surface)");
  write_vector(pr, "residual_depth_m", r.residual_depth_m, "m (below the original surface)");
  write_vector(pr, "residual_sigma_x_pa", r.residual_sigma_x_pa, "Pa (tension positive)");
  H5::Group en = g.createGroup("energy");
  const EnergyHistory& e = r.energy;
  write_vector(en, "time_s", e.time_s, "s");
  for (const auto& [name, v] : energy_columns(e)) write_vector(en, name, *v, "J (whole target)");
  H5::Group im = g.createGroup("impacts");
  write_vector(im, "contact_start_s", per_impact(r, [](auto& i) { return i.contact_start_s; }), "s");
  write_vector(im, "contact_duration_s", per_impact(r, [](auto& i) { return i.contact_duration_s; }), "s");
  write_vector(im, "peak_force_n", per_impact(r, [](auto& i) { return i.peak_force_n; }), "N");
  write_vector(im, "rebound_speed_m_s", per_impact(r, [](auto& i) { return i.rebound_speed_m_s; }), "m/s");
  write_vector(im, "rebound_angle_deg", per_impact(r, [](auto& i) { return i.rebound_angle_deg; }), "deg");
  write_vector(im, "crater_depth_m", per_impact(r, [](auto& i) { return i.crater_depth_m; }), "m");
  write_vector(im, "crater_length_m", per_impact(r, [](auto& i) { return i.crater_length_m; }), "m");
  write_vector(im, "displaced_volume_m3", per_impact(r, [](auto& i) { return i.displaced_volume_m3; }), "m^3");
  write_vector(im, "max_indentation_m", per_impact(r, [](auto& i) { return i.max_indentation_m; }), "m");
  write_vector(im, "mass_loss_mg", per_impact(r, [](auto& i) { return i.mass_loss_kg * 1e6; }), "mg");
  write_vector(im, "fragments", per_impact(r, [](auto& i) { return i.fragments; }), "count (intact pieces off the target after the impact)");
  write_vector(im, "offset_x_m", per_impact(r, [](auto& i) { return i.offset_x_m; }), "m");
  write_vector(im, "offset_y_m", per_impact(r, [](auto& i) { return i.offset_y_m; }), "m");
}

}  // namespace

std::string case_file_path(const std::string& dir, const std::string& id) {
  return (fs::path(dir) / "cases" / (id + ".h5")).string();
}

void set_case_write_hook(CaseWriteHook hook) { case_write_hook.store(hook); }

void write_case_group(H5::Group& g, const SweepCase& c, const CaseResult& r,
                      const std::string& code_version) {
  write_case_attributes(g, c, r, code_version);
  write_case_datasets(g, r);
}

void write_case_file(const std::string& dir, const SweepCase& c, const CaseResult& r,
                     const std::string& code_version) {
  const fs::path final_path = case_file_path(dir, c.spec.id);
  fs::create_directories(final_path.parent_path());
  const fs::path tmp = temporary_path(final_path);
  try {
    std::lock_guard<std::mutex> lock(h5::library_mutex());
    H5::H5File file(tmp.string(), H5F_ACC_TRUNC);
    H5::Group root = file.openGroup("/");
    write_case_attributes(root, c, r, code_version);
    at_stage(CaseWriteStage::attributes_written);
    write_case_datasets(root, r);
    at_stage(CaseWriteStage::datasets_written);
    file.flush(H5F_SCOPE_GLOBAL);
  } catch (const H5::Exception& e) {  // not a std::exception: say which file, as one
    throw std::runtime_error("cannot write " + tmp.string() + ": " + e.getDetailMsg());
  }
  fsync_path(tmp.string(), false);
  fs::rename(tmp, final_path);  // atomic on POSIX: readers see all or nothing
  fsync_path(final_path.parent_path().string(), true);
}

std::optional<StoredCase> read_case_file(const std::string& dir, const SweepCase& c) {
  std::string why;
  return read_case_file(dir, c, why);
}

std::optional<StoredCase> read_case_file(const std::string& dir, const SweepCase& c, std::string& why) {
  why.clear();
  const std::string path = case_file_path(dir, c.spec.id);
  if (!fs::exists(path)) return std::nullopt;
  try {
    H5::Exception::dontPrint();
    H5::H5File file(path, H5F_ACC_RDONLY);
    H5::Group g = file.openGroup("/");
    using namespace h5;
    if (!has_attr(g, "format") || read_attr_string(g, "format") != kFormat) {
      why = "written in another file format (" + (has_attr(g, "format") ? read_attr_string(g, "format") : "none") +
            ", this build reads " + kFormat + ")";
      return std::nullopt;
    }
    if (const std::string h = read_attr_string(g, "param_hash"); h != c.param_hash) {
      why = "holds a case of another spec (parameter hash " + h + ", this spec's " + c.param_hash + ")";
      return std::nullopt;
    }
    StoredCase s;
    s.id = read_attr_string(g, "id");
    s.code_version = has_attr(g, "code_version") ? read_attr_string(g, "code_version") : "unknown";
    s.param_hash = c.param_hash;
    s.tier = read_attr_string(g, "tier");
    s.angle_deg = read_attr_double(g, "angle_deg");
    s.velocity_m_s = read_attr_double(g, "velocity_m_s");
    CaseResult& r = s.result;
    status_from_name(read_attr_string(g, "status"), r.status);
    r.diagnostics = read_attr_string(g, "diagnostics");
    r.wall_time_s = read_attr_double(g, "wall_time_s");
    r.steps = read_attr_int(g, "steps");
    r.crater_depth_m = read_attr_double(g, "crater_depth_m");
    // The plastic-field measures came later: a case file without them is still a result.
    auto optional = [&](const char* name) { return has_attr(g, name) ? read_attr_double(g, name) : kNotComputed; };
    r.lip_height_m = optional("lip_height_m");
    r.pile_up_volume_m3 = optional("pile_up_volume_m3");
    r.crater_volume_m3 = optional("crater_volume_m3");
    r.plastic_volume_m3 = optional("plastic_volume_m3");
    for (std::size_t k = 0; k < kLoopPhaseNames.size(); ++k)  // absent in older files
      r.phase_times.seconds[k] = optional((std::string("phase_time_") + kLoopPhaseNames[k] + "_s").c_str());
    r.impacting_mass_per_impact_kg = read_attr_double(g, "impacting_mass_per_impact_kg");
    r.loss_quantum_kg = optional("loss_quantum_kg");
    r.energy_balance_error = read_attr_double(g, "energy_balance_error");
    r.energy_transfer_error = read_attr_double(g, "energy_transfer_error");
    r.hourglass_energy_ratio = read_attr_double(g, "hourglass_energy_ratio");
    r.particles = read_attr_int(g, "particles");
    r.elements = read_attr_int(g, "elements");
    r.scene = {read_attr_double(g, "zone_half_width_x_m"), read_attr_double(g, "zone_half_width_y_m"),
               read_attr_double(g, "zone_depth_m"),        read_attr_double(g, "block_half_width_m"),
               read_attr_double(g, "block_depth_m"),       read_attr_double(g, "spacing_m")};
    H5::Group pr = g.openGroup("profiles");
    r.crater_profile_x_m = read_vector(pr, "crater_x_m");
    r.crater_profile_z_m = read_vector(pr, "crater_z_m");
    r.residual_depth_m = read_vector(pr, "residual_depth_m");
    r.residual_sigma_x_pa = read_vector(pr, "residual_sigma_x_pa");
    H5::Group en = g.openGroup("energy");
    r.energy.time_s = read_vector(en, "time_s");
    for (auto& [name, v] : energy_columns(r.energy)) *v = read_vector(en, name);
    for (double mg : read_vector(g, "cumulative_detached_mass_mg")) r.cumulative_detached_mass_kg.push_back(mg * 1e-6);
    for (double mg : read_vector(g, "cumulative_mass_loss_mg")) r.cumulative_mass_loss_kg.push_back(mg * 1e-6);
    H5::Group im = g.openGroup("impacts");
    const auto start = read_vector(im, "contact_start_s");
    const auto dur = read_vector(im, "contact_duration_s"), force = read_vector(im, "peak_force_n"),
               reb = read_vector(im, "rebound_speed_m_s"), ang = read_vector(im, "rebound_angle_deg"),
               depth = read_vector(im, "crater_depth_m"), len = read_vector(im, "crater_length_m"),
               vol = read_vector(im, "displaced_volume_m3"), loss = read_vector(im, "mass_loss_mg"),
               ox = read_vector(im, "offset_x_m"), oy = read_vector(im, "offset_y_m"),
               indent = read_vector(im, "max_indentation_m");
    const auto frag = im.nameExists("fragments") ? read_vector(im, "fragments") : std::vector<double>{};
    for (std::size_t i = 0; i < dur.size(); ++i) {
      ImpactResult x;
      x.contact_start_s = i < start.size() ? start[i] : kNotComputed;
      x.contact_duration_s = dur[i];
      x.peak_force_n = force[i];
      x.rebound_speed_m_s = reb[i];
      x.rebound_angle_deg = ang[i];
      x.crater_depth_m = depth[i];
      x.crater_length_m = len[i];
      x.displaced_volume_m3 = vol[i];
      x.mass_loss_kg = loss[i] * 1e-6;
      x.offset_x_m = ox[i];
      x.offset_y_m = oy[i];
      x.max_indentation_m = indent[i];
      x.fragments = i < frag.size() ? frag[i] : 0.0;
      r.impacts.push_back(x);
    }
    return s;
  } catch (const H5::Exception& e) {
    why = "unreadable (" + e.getDetailMsg() + ")";
    return std::nullopt;  // run the case again
  }
}

void remove_stale_temporaries(const std::string& dir) {
  for (const char* sub : {"cases", "checkpoints"}) {  // case files and checkpoints cut off mid-write
    const fs::path folder = fs::path(dir) / sub;
    if (!fs::exists(folder)) continue;
    for (const auto& e : fs::directory_iterator(folder)) {
      const std::string name = e.path().filename().string();
      if (is_stale_temporary(e.path())) fs::remove(e.path());
    }
  }
}

}  // namespace erosion
