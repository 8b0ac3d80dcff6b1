#pragma once
// JSON views of inputs and results, shared by the command line and result files.
#include <nlohmann/json.hpp>

#include "core/material.hpp"
#include "engine/simulation.hpp"
#include "experiments/two_grain.hpp"

namespace dustsim {

nlohmann::json to_json(const Material& m);
nlohmann::json to_json(const ModelSettings& s);
// Every derived constant, with the units in the key's documentation (docs/model.md).
nlohmann::json derived_json(const Material& m, const ModelSettings& s);
nlohmann::json to_json(const PairCollisionResult& r);
nlohmann::json to_json(const FragmentationVelocity& v);
// The code version, for every result.
nlohmann::json version_json();

}  // namespace dustsim
