#include "sweeps/material_json.hpp"

#include <fstream>

#include "sweeps/json_reader.hpp"

namespace erosion {

using nlohmann::json;

MaterialData material_from_json(const json& j, const std::string& pointer) {
  JsonObjectReader r(j, pointer);
  MaterialData m;
  m.name = r.string("name");
  if (m.name.empty()) throw InputError(r.pointer("name"), "must not be empty");
  m.description = r.string_or("description", "");
  m.source = r.string("source");
  m.density_kg_m3 = r.positive("density_kg_m3");

  {
    auto e = r.object("elastic");
    m.elastic.shear_modulus_pa = e.positive("shear_modulus_pa");
    m.elastic.poisson_ratio = e.in_range("poisson_ratio", 0.0, 0.499);
    e.finish();
  }
  {
    auto s = r.object("johnson_cook");
    m.strength.A_pa = s.positive("A_pa");
    m.strength.B_pa = s.non_negative("B_pa");
    m.strength.n = s.positive("n");
    m.strength.C = s.non_negative("C");
    m.strength.m = s.positive("m");
    m.strength.reference_strain_rate_s = s.positive_or("reference_strain_rate_s", 1.0);
    s.finish();
  }
  {
    auto d = r.object("johnson_cook_damage");
    m.damage.d1 = d.number("d1");
    m.damage.d2 = d.number("d2");
    m.damage.d3 = d.number("d3");
    m.damage.d4 = d.number("d4");
    m.damage.d5 = d.number("d5");
    d.finish();
  }
  {
    auto e = r.object("gruneisen_eos");
    m.eos.C0_m_s = e.positive("C0_m_s");
    m.eos.S = e.non_negative("S");
    m.eos.gamma0 = e.non_negative("gamma0");
    e.finish();
  }
  {
    auto t = r.object("thermal");
    m.thermal.melt_temperature_k = t.positive("melt_temperature_k");
    m.thermal.room_temperature_k = t.positive_or("room_temperature_k", 293.0);
    m.thermal.specific_heat_j_kg_k = t.positive("specific_heat_j_kg_k");
    m.thermal.taylor_quinney = t.in_range_or("taylor_quinney", 0.0, 1.0, 0.9);
    t.finish();
  }
  if (r.has("erosion_constants")) {
    auto ec = r.object("erosion_constants");
    if (ec.has("finnie")) {
      auto f = ec.object("finnie");
      m.has_finnie = true;
      m.finnie.flow_pressure_pa = f.positive("flow_pressure_pa");
      m.finnie.force_ratio_K = f.positive_or("force_ratio_K", 2.0);
      m.finnie.depth_ratio_psi = f.positive_or("depth_ratio_psi", 2.0);
      m.finnie.cutting_fraction = f.in_range_or("cutting_fraction", 0.0, 1.0, 1.0);
      m.finnie.source = f.string_or("source", "");
      f.finish();
    }
    if (ec.has("bitter")) {
      auto b = ec.object("bitter");
      m.has_bitter = true;
      m.bitter.elastic_load_limit_pa = b.positive("elastic_load_limit_pa");
      m.bitter.deformation_wear_factor_j_m3 = b.positive("deformation_wear_factor_j_m3");
      m.bitter.cutting_wear_factor_j_m3 = b.positive("cutting_wear_factor_j_m3");
      m.bitter.source = b.string_or("source", "");
      b.finish();
    }
    ec.finish();
  }
  if (r.has("fracture")) {
    auto f = r.object("fracture");
    m.has_fracture = true;
    m.fracture.K_IC_pa_sqrt_m = f.positive("K_IC_pa_sqrt_m");
    m.fracture.source = f.string("source");
    if (m.fracture.source.empty()) throw InputError(f.pointer("source"), "must name where K_IC comes from");
    f.finish();
  }
  if (r.has("hardness")) {
    auto h = r.object("hardness");
    m.has_hardness = true;
    m.vickers_hardness_pa = h.positive("vickers_pa");
    m.hardness_source = h.string("source");
    if (m.hardness_source.empty()) throw InputError(h.pointer("source"), "must name where the hardness comes from");
    h.finish();
  }
  r.finish();
  validate_material(m, pointer);
  return m;
}

json material_to_json(const MaterialData& m) {
  json j = {
      {"name", m.name},
      {"description", m.description},
      {"source", m.source},
      {"density_kg_m3", m.density_kg_m3},
      {"elastic", {{"shear_modulus_pa", m.elastic.shear_modulus_pa}, {"poisson_ratio", m.elastic.poisson_ratio}}},
      {"johnson_cook",
       {{"A_pa", m.strength.A_pa}, {"B_pa", m.strength.B_pa}, {"n", m.strength.n}, {"C", m.strength.C},
        {"m", m.strength.m}, {"reference_strain_rate_s", m.strength.reference_strain_rate_s}}},
      {"johnson_cook_damage",
       {{"d1", m.damage.d1}, {"d2", m.damage.d2}, {"d3", m.damage.d3}, {"d4", m.damage.d4}, {"d5", m.damage.d5}}},
      {"gruneisen_eos", {{"C0_m_s", m.eos.C0_m_s}, {"S", m.eos.S}, {"gamma0", m.eos.gamma0}}},
      {"thermal",
       {{"melt_temperature_k", m.thermal.melt_temperature_k},
        {"room_temperature_k", m.thermal.room_temperature_k},
        {"specific_heat_j_kg_k", m.thermal.specific_heat_j_kg_k},
        {"taylor_quinney", m.thermal.taylor_quinney}}},
  };
  json ec = json::object();
  if (m.has_finnie)
    ec["finnie"] = {{"flow_pressure_pa", m.finnie.flow_pressure_pa},
                    {"force_ratio_K", m.finnie.force_ratio_K},
                    {"depth_ratio_psi", m.finnie.depth_ratio_psi},
                    {"cutting_fraction", m.finnie.cutting_fraction},
                    {"source", m.finnie.source}};
  if (m.has_bitter)
    ec["bitter"] = {{"elastic_load_limit_pa", m.bitter.elastic_load_limit_pa},
                    {"deformation_wear_factor_j_m3", m.bitter.deformation_wear_factor_j_m3},
                    {"cutting_wear_factor_j_m3", m.bitter.cutting_wear_factor_j_m3},
                    {"source", m.bitter.source}};
  if (!ec.empty()) j["erosion_constants"] = ec;
  if (m.has_fracture) j["fracture"] = {{"K_IC_pa_sqrt_m", m.fracture.K_IC_pa_sqrt_m}, {"source", m.fracture.source}};
  if (m.has_hardness) j["hardness"] = {{"vickers_pa", m.vickers_hardness_pa}, {"source", m.hardness_source}};
  return j;
}

MaterialData load_material_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot open material file");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    throw InputError(path, std::string("is not valid JSON: ") + e.what());
  }
  return material_from_json(j, "");
}

}  // namespace erosion
