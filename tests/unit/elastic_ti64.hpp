#pragma once
// The elastic Ti-6Al-4V of the FE verification tests: Table 1 with the yield
// stress raised (cases/materials/ti6al4v-elastic.json), no failure, no heating.
#include <string>

#include "materials/material_model.hpp"
#include "sweeps/material_json.hpp"

namespace erosion {

inline MaterialModel elastic_ti64() {
  MaterialModel model =
      MaterialModel::from(load_material_file(std::string(EROSION_SOURCE_DIR) + "/cases/materials/ti6al4v-elastic.json"));
  model.failure = false;
  model.heating = false;
  return model;
}

}  // namespace erosion
