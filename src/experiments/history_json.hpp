#pragma once
// A law's bookkeeping as JSON: the energy lost by mechanism (results and pair
// reports) and the formed contacts' history of a law with per-pair state
// (checkpoints, read back bit for bit: doubles are written with 17
// significant digits).
#include <vector>

#include <nlohmann/json.hpp>

#include "contact/dissipation.hpp"
#include "engine/simulation.hpp"

namespace dustsim {

nlohmann::json to_json(const Dissipation& d);
Dissipation dissipation_from_json(const nlohmann::json& j);

// One array per contact: [id_lo, id_hi, the law's numbers] (jkr-dt's: n_i
// (3), n_j (3), phi).
nlohmann::json history_to_json(const std::vector<HistoryEntry>& entries);
// Throws InputError ("checkpoint history") for a malformed entry; whether
// its numbers are the law's is the engine's to check (Simulation::Restart).
std::vector<HistoryEntry> history_from_json(const nlohmann::json& j);

}  // namespace dustsim
