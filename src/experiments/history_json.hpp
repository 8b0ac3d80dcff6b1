#pragma once
// The jkr-dt law's bookkeeping as JSON: the energy lost by mechanism (results
// and pair reports) and the formed contacts' history (checkpoints, read back
// bit for bit: doubles are written with 17 significant digits).
#include <vector>

#include <nlohmann/json.hpp>

#include "contact/jkr_dt_model.hpp"
#include "engine/simulation.hpp"

namespace dustsim {

nlohmann::json to_json(const Dissipation& d);
Dissipation dissipation_from_json(const nlohmann::json& j);

// One array per contact: [id_lo, id_hi, n_i (3), n_j (3), phi].
nlohmann::json history_to_json(const std::vector<HistoryEntry>& entries);
// Throws InputError ("checkpoint history") for a malformed entry.
std::vector<HistoryEntry> history_from_json(const nlohmann::json& j);

}  // namespace dustsim
