// Per-impact checkpoints (ImpactRun, api/run_case.hpp): a run restored from
// the state after impact k gives the uninterrupted run's numbers to the bit,
// and a finished case extended by more impacts gives those of a run made
// with that many from the start. On a small coupled sph-fe case, so that
// particles, mesh, tie, spheres and ledgers all go through the archive.
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>

#include "patch_case.hpp"
#include "scene/impact_run.hpp"

using namespace erosion;
using erosion::testing::MemoryObserver;
using erosion::testing::small_patch_case;

namespace {

void require_same_impacts(const CaseResult& a, const CaseResult& b) {
  REQUIRE(a.status == CaseStatus::ok);
  REQUIRE(b.status == CaseStatus::ok);
  REQUIRE(a.impacts.size() == b.impacts.size());
  for (std::size_t i = 0; i < a.impacts.size(); ++i) {
    INFO("impact " << i + 1);
    CHECK(a.impacts[i].contact_start_s == b.impacts[i].contact_start_s);
    CHECK(a.impacts[i].peak_force_n == b.impacts[i].peak_force_n);
    CHECK(a.impacts[i].rebound_speed_m_s == b.impacts[i].rebound_speed_m_s);
    CHECK(a.impacts[i].crater_depth_m == b.impacts[i].crater_depth_m);
    CHECK(a.impacts[i].max_indentation_m == b.impacts[i].max_indentation_m);
    CHECK(a.impacts[i].mass_loss_kg == b.impacts[i].mass_loss_kg);
    CHECK(a.impacts[i].offset_y_m == b.impacts[i].offset_y_m);
  }
  CHECK(a.cumulative_mass_loss_kg == b.cumulative_mass_loss_kg);
  CHECK(a.cumulative_detached_mass_kg == b.cumulative_detached_mass_kg);
  CHECK(a.crater_depth_m == b.crater_depth_m);
  CHECK(a.lip_height_m == b.lip_height_m);
  CHECK(a.plastic_volume_m3 == b.plastic_volume_m3);
  CHECK(a.crater_profile_z_m == b.crater_profile_z_m);
  CHECK(a.residual_sigma_x_pa == b.residual_sigma_x_pa);
  CHECK(a.energy_balance_error == b.energy_balance_error);
  CHECK(a.energy_transfer_error == b.energy_transfer_error);
  CHECK(a.hourglass_energy_ratio == b.hourglass_energy_ratio);
  CHECK(a.steps == b.steps);
  CHECK(a.diagnostics == b.diagnostics);
}

}  // namespace

TEST_CASE("Checkpoints: a run restored after impact 1 and a finished case extended give the uninterrupted numbers",
          "[checkpoint]") {
  MemoryObserver first;
  const CaseSpec three = small_patch_case(3);
  const CaseResult whole = ImpactRun(three, first).run();
  REQUIRE(first.saved.size() == 3);  // one per impact
  REQUIRE(whole.particles > 0);
  REQUIRE(whole.elements > 0);

  MemoryObserver resumed;
  resumed.offer = first.saved[0];  // killed after impact 1
  const CaseResult again = ImpactRun(three, resumed).run();
  require_same_impacts(whole, again);
  CHECK(whole.energy.total == again.energy.total);  // the whole history, sample for sample
  CHECK(resumed.saved.size() == 2);

  // Extended by one impact against four from the start.
  MemoryObserver extend, fresh;
  extend.offer = first.saved[2];
  const CaseSpec four = small_patch_case(4);
  const CaseResult extended = ImpactRun(four, extend).run();
  const CaseResult direct = ImpactRun(four, fresh).run();
  require_same_impacts(direct, extended);
  CHECK(direct.energy.total == extended.energy.total);

  // A checkpoint of another model is not used: the case runs from the start.
  CaseSpec other = small_patch_case(2);
  other.model.sph.spacing_m = 100e-6;
  MemoryObserver wrong;
  wrong.offer = first.saved[0];
  const CaseResult from_start = ImpactRun(other, wrong).run();
  CHECK(wrong.saved.size() == 2);
  CHECK(from_start.status == CaseStatus::ok);
}
