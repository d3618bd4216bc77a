// Spec validation (the bad-spec table) and case expansion.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "core/input_error.hpp"
#include "sweeps/expand.hpp"
#include "sweeps/sweep_spec.hpp"

using namespace erosion;
namespace fs = std::filesystem;

namespace {
const std::string kSpecs = std::string(EROSION_SOURCE_DIR) + "/tests/specs";
nlohmann::json read_json(const std::string& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}
}  // namespace

TEST_CASE("Every bad spec is rejected at the expected JSON pointer", "[unit][spec]") {
  const auto expected = read_json(kSpecs + "/bad/expected.json");
  REQUIRE(expected.size() >= 15);
  for (auto it = expected.begin(); it != expected.end(); ++it) {
    INFO("bad spec " << it.key());
    const std::string path = kSpecs + "/bad/" + it.key() + ".json";
    try {
      load_sweep_spec(path);
      FAIL("accepted a bad spec");
    } catch (const InputError& e) {
      const std::string pointer = it.value()["pointer"].get<std::string>();
      CHECK(e.pointer() == (pointer == "/" ? "" : pointer));  // "/": the root, as `erosion` prints it
      CHECK_THAT(e.rule(), Catch::Matchers::Contains(it.value()["says"].get<std::string>()));
    }
  }
}

TEST_CASE("Every spec under cases/ parses", "[unit][spec]") {
  int n = 0;
  for (const auto& f : fs::recursive_directory_iterator(std::string(EROSION_SOURCE_DIR) + "/cases")) {
    if (f.path().extension() != ".json" || f.path().parent_path().filename() == "materials") continue;
    INFO(f.path().string());
    CHECK_NOTHROW(load_sweep_spec(f.path().string()));
    ++n;
  }
  CHECK(n >= 2);
}

TEST_CASE("Case ids name the point and hash only what changes the result", "[unit][expand]") {
  const SweepSpec s = load_sweep_spec(kSpecs + "/good-small.json");
  const auto cases = expand_sweep(s);
  REQUIRE(cases.size() == 8);
  CHECK(cases[0].spec.id.rfind("a30_v060-", 0) == 0);
  CHECK(cases[1].spec.id.rfind("a30_v075-", 0) == 0);
  CHECK(cases[7].spec.id.rfind("a90_v105-", 0) == 0);
  // Stable: same spec, same ids.
  const auto again = expand_sweep(load_sweep_spec(kSpecs + "/good-small.json"));
  for (std::size_t i = 0; i < cases.size(); ++i) CHECK(again[i].spec.id == cases[i].spec.id);

  nlohmann::json j = read_json(kSpecs + "/good-small.json");
  j["name"] = "renamed";
  j["description"] = "other words";
  const auto renamed = expand_sweep(parse_sweep_spec(j, kSpecs));
  CHECK(renamed[0].param_hash == cases[0].param_hash);  // names do not change results

  j["erodent"]["diameter_m"] = 400e-6;
  const auto smaller = expand_sweep(parse_sweep_spec(j, kSpecs));
  CHECK(smaller[0].param_hash != cases[0].param_hash);
  CHECK(smaller[0].spec.id.rfind("a30_v060-", 0) == 0);
}

TEST_CASE("Every scene and time-step parameter enters the hash; defaults keep the old ids", "[unit][expand]") {
  const std::string cases_dir = std::string(EROSION_SOURCE_DIR) + "/cases";
  const nlohmann::json base = read_json(cases_dir + "/erosion-five-impacts-coarse.json");
  const std::string id = expand_sweep(parse_sweep_spec(base, cases_dir))[0].param_hash;
  auto hash_with = [&](const char* key, double value) {
    nlohmann::json j = base;
    j["model"]["params"][key] = value;
    return expand_sweep(parse_sweep_spec(j, cases_dir))[0].param_hash;
  };
  CHECK(hash_with("launch_gap_m", 5e-4) != id);
  CHECK(hash_with("mesh_cfl", 0.3) != id);
  CHECK(hash_with("end_time_factor", 2.0) != id);
  CHECK(hash_with("growth_ratio", 1.05) != id);
  CHECK(hash_with("mesh_cfl", 0.6) == id);      // the default, given or not
  CHECK(hash_with("launch_gap_m", 0.0) == id);  // 0: the default gap
  CHECK(hash_with("settle_tolerance", 1e-4) != id);
  CHECK(hash_with("settle_rate_per_s", 3e7) != id);
  CHECK(hash_with("settle_tolerance", 1e-3) == id);
  CHECK(hash_with("contact_stiffness", 0.8) != id);
  CHECK(hash_with("contact_stiffness", 0.2) == id);  // the default, given or not
  nlohmann::json stiffer = base;
  stiffer["model"]["params"]["contact_stiffness"] = 0.8;
  CHECK(expand_sweep(parse_sweep_spec(stiffer, cases_dir))[0].spec.model.sph.contact_stiffness == 0.8);
  stiffer["model"]["params"]["contact_stiffness"] = 1.0;  // unstable at the step: refused
  try {
    parse_sweep_spec(stiffer, cases_dir);
    FAIL("accepted contact_stiffness 1");
  } catch (const InputError& e) {
    CHECK(e.pointer() == "/model/params/contact_stiffness");
  }
  auto hash_form = [&](const char* form) {
    nlohmann::json j = base;
    j["model"]["params"]["hourglass_form"] = form;
    return expand_sweep(parse_sweep_spec(j, cases_dir))[0];
  };
  CHECK(hash_form("viscous").param_hash == id);  // the default form keeps the old ids
  const SweepCase stiff = hash_form("stiffness");
  CHECK(stiff.param_hash != id);
  CHECK(stiff.spec.model.fe.hourglass_stiffness);
  CHECK(stiff.spec.model.fe.hourglass == 0.05);  // its own default coefficient (LS-DYNA's type 4)
  nlohmann::json graded = base;
  graded["model"]["params"]["mesh_grading"] = "tensor";
  CHECK(expand_sweep(parse_sweep_spec(graded, cases_dir))[0].param_hash == id);  // the default grading
  nlohmann::json nested = base;
  nested["model"]["params"]["mesh_grading"] = "nested";
  const SweepCase n3 = expand_sweep(parse_sweep_spec(nested, cases_dir))[0];
  nested["model"]["params"]["nested_layers"] = 4;
  const SweepCase n4 = expand_sweep(parse_sweep_spec(nested, cases_dir))[0];
  CHECK(n3.param_hash != id);
  CHECK(n4.param_hash != n3.param_hash);
  CHECK(n3.spec.model.fe.nested);
  CHECK(n3.spec.model.fe.nested_layers == 3);
  nlohmann::json unsettled = base;
  unsettled["model"]["params"]["settle"] = false;
  CHECK(expand_sweep(parse_sweep_spec(unsettled, cases_dir))[0].param_hash != id);
  auto hash_until = [&](const char* until) {
    nlohmann::json j = base;
    j["model"]["params"]["settle_until"] = until;
    return expand_sweep(parse_sweep_spec(j, cases_dir))[0].param_hash;
  };
  CHECK(hash_until("equilibrium") != id);
  CHECK(hash_until("rest") == id);
}

TEST_CASE("from/to/step grids are inclusive and float-safe", "[unit][expand]") {
  nlohmann::json j = read_json(kSpecs + "/good-small.json");
  j["grid"]["angle_deg"] = {{"from", 15}, {"to", 90}, {"step", 15}};
  j["grid"]["velocity_m_s"] = {{"from", 0.1}, {"to", 0.3}, {"step", 0.1}};  // 0.1 + 0.2 != 0.3 in binary
  const SweepSpec s = parse_sweep_spec(j, kSpecs);
  CHECK(s.angles_milli_deg == std::vector<long long>{15000, 30000, 45000, 60000, 75000, 90000});
  CHECK(s.velocities_milli_m_s == std::vector<long long>{100, 200, 300});
  CHECK(milli_label(22500, 1) == "22p5");
  CHECK(milli_label(75000, 3) == "075");
  CHECK(milli_label(100, 3) == "000p1");
}

TEST_CASE("Replicates: k cases per grid point, readable ids, own seeds; one replicate keeps the plain ids",
          "[unit][expand]") {
  nlohmann::json j = read_json(kSpecs + "/good-small.json");
  j["impacts"] = {{"count", 10}, {"pattern", "patch"}, {"patch_side_m", 3e-4}, {"seed", 5}};
  const auto single = expand_sweep(parse_sweep_spec(j, kSpecs));
  REQUIRE(single.size() == 8);
  CHECK(single[0].spec.id.rfind("a30_v060-", 0) == 0);
  CHECK(single[0].spec.impacts.seed == 5);
  j["impacts"]["replicates"] = 1;
  CHECK(expand_sweep(parse_sweep_spec(j, kSpecs))[0].spec.id == single[0].spec.id);
  j["impacts"]["replicates"] = 3;
  const auto reps = expand_sweep(parse_sweep_spec(j, kSpecs));
  REQUIRE(reps.size() == 24);
  CHECK(reps[0].spec.id.rfind("a30_v060_r1-", 0) == 0);
  CHECK(reps[2].spec.id.rfind("a30_v060_r3-", 0) == 0);
  CHECK(reps[3].spec.id.rfind("a30_v075_r1-", 0) == 0);
  CHECK(reps[0].param_hash == single[0].param_hash);  // replicate 1 is the unreplicated case
  CHECK(reps[1].spec.impacts.seed != reps[0].spec.impacts.seed);
  CHECK(reps[1].param_hash != reps[0].param_hash);
  CHECK(reps[4].spec.impacts.seed == reps[1].spec.impacts.seed);  // the same stream at every grid point
  CHECK(reps[2].replicate == 3);
  // A planned patch (no side) hashes apart from a given one.
  j["impacts"].erase("patch_side_m");
  CHECK(expand_sweep(parse_sweep_spec(j, kSpecs))[0].param_hash != reps[0].param_hash);
}
