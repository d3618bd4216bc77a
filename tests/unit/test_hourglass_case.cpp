// The hourglass criterion on the coarse five-impact case (issue 24, item 3):
// cases/erosion-five-impacts-coarse.json (30 deg, 105 m/s, sph-fe at quick)
// with the stiffness form on the nested mesh keeps the hourglass work under
// 10 % of the mesh's peak internal energy (measured 0.28 %), where the
// viscous form spends 21 % on the same mesh (and 20 % on the tensor-graded
// one, docs/speed-accuracy/hourglass.md). About 30 s on one core.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>

#include "api/run_case.hpp"
#include "sweeps/expand.hpp"
#include "sweeps/sweep_spec.hpp"

using namespace erosion;

TEST_CASE("Hourglass: the coarse five-impact case with the stiffness form on the nested mesh stays under 10 %",
          "[hourglass][case]") {
  const std::string dir = std::string(EROSION_SOURCE_DIR) + "/cases";
  std::ifstream in(dir + "/erosion-five-impacts-coarse.json");
  nlohmann::json j = nlohmann::json::parse(in);
  j["model"]["params"]["hourglass_form"] = "stiffness";
  j["model"]["params"]["mesh_grading"] = "nested";
  const auto cases = expand_sweep(parse_sweep_spec(j, dir));
  REQUIRE(cases.size() == 1);
  Observer quiet;
  const CaseResult r = run_case(cases[0].spec, quiet);
  INFO(r.diagnostics);
  REQUIRE(r.status == CaseStatus::ok);
  INFO("hourglass share " << r.hourglass_energy_ratio << ", energy balance error " << r.energy_balance_error
                          << ", elements " << r.elements);
  CHECK(r.hourglass_energy_ratio < kHourglassWarningRatio);
  CHECK(r.energy_balance_error < 0.01);
}

TEST_CASE("Subcycling: the coarse five-impact case on the nested mesh gives the single step's impacts and crater",
          "[subcycle][case]") {
  // Issue 24, item 1: the same case (nested mesh, stiffness form) with the
  // mesh at up to 4 levels: the contact forces, rebounds and crater agree
  // with one step for all, and the energy books close within 0.5 %.
  const std::string dir = std::string(EROSION_SOURCE_DIR) + "/cases";
  std::ifstream in(dir + "/erosion-five-impacts-coarse.json");
  nlohmann::json j = nlohmann::json::parse(in);
  j["model"]["params"]["hourglass_form"] = "stiffness";
  j["model"]["params"]["mesh_grading"] = "nested";
  Observer quiet;
  auto run = [&](int levels) {
    nlohmann::json k = j;
    if (levels > 0) k["model"]["params"]["subcycle_levels"] = levels;
    const auto cases = expand_sweep(parse_sweep_spec(k, dir));
    REQUIRE(cases.size() == 1);
    return run_case(cases[0].spec, quiet);
  };
  const CaseResult single = run(0), multi = run(4);
  INFO(multi.diagnostics);
  REQUIRE(single.status == CaseStatus::ok);
  REQUIRE(multi.status == CaseStatus::ok);
  REQUIRE(multi.impacts.size() == single.impacts.size());
  // Measured: peak forces within 0.41 %, rebound speeds within 0.09 %, the
  // crater depth +0.86 % (the settling between impacts stops on the kinetic
  // energy, at other times when it is read otherwise), books 0.05 % (single
  // step 0.05 %); the rate moves by 3.7 particle quanta (1.28 and 1.37
  // mg/g), the measure's noise, so it is not compared. Tolerances about
  // two to three times the differences.
  for (std::size_t i = 0; i < multi.impacts.size(); ++i) {
    INFO("impact " << i);
    CHECK(multi.impacts[i].peak_force_n == Approx(single.impacts[i].peak_force_n).epsilon(0.01));
    CHECK(multi.impacts[i].rebound_speed_m_s == Approx(single.impacts[i].rebound_speed_m_s).epsilon(0.002));
  }
  CHECK(multi.crater_depth_m == Approx(single.crater_depth_m).epsilon(0.02));
  CHECK(std::fabs(multi.energy_balance_error) < 0.005);
  CHECK(multi.hourglass_energy_ratio < kHourglassWarningRatio);
  CHECK(multi.diagnostics.find("subcycled mesh") != std::string::npos);
}
