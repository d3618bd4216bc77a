#pragma once
// A small coupled patch case and an observer that keeps its checkpoints in
// memory, shared by the checkpoint and active-region tests.
#include <memory>
#include <string>
#include <vector>

#include "api/run_case.hpp"
#include "sweeps/material_json.hpp"

namespace erosion::testing {

// Rigid 500 um steel spheres at 60 deg, 105 m/s on random points of a
// 300 um patch, sph-fe at 80 um (about a second per impact).
inline CaseSpec small_patch_case(int impacts) {
  CaseSpec c;
  c.id = "small-patch-test";
  c.angle_deg = 60;
  c.velocity_m_s = 105;
  c.material = load_material_file(std::string(EROSION_SOURCE_DIR) + "/cases/materials/ti6al4v.json");
  c.erodent.diameter_m = 500e-6;
  c.erodent.density_kg_m3 = 7890;
  c.impacts.count = impacts;
  c.impacts.pattern = ImpactPattern::patch;
  c.impacts.patch_side_m = 300e-6;
  c.impacts.seed = 11;
  c.model.tier = Tier::sph_fe;
  c.model.sph.spacing_m = 80e-6;
  c.model.fe.clearance = WaveClearance::contact;
  return c;
}

// Keeps every checkpoint in memory; offers one back if asked to.
struct MemoryObserver : Observer {
  std::vector<std::shared_ptr<StateArchive>> saved;
  std::shared_ptr<StateArchive> offer;
  bool wants_checkpoints() const override { return true; }
  void save_checkpoint(const StateArchive& a) override { saved.push_back(std::make_shared<StateArchive>(a)); }
  bool load_checkpoint(StateArchive& a) override {
    if (!offer) return false;
    a.f64 = offer->f64;
    a.u8 = offer->u8;
    a.i32 = offer->i32;
    a.i64 = offer->i64;
    return true;
  }
};

}  // namespace erosion::testing
