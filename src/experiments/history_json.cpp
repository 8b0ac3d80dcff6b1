#include "experiments/history_json.hpp"

#include <cmath>

#include "core/error.hpp"

namespace dustsim {

nlohmann::json to_json(const Dissipation& d) {
  return {{"damping", d.damping}, {"sliding", d.sliding}, {"rolling", d.rolling},   {"twisting", d.twisting},
          {"forming", d.forming}, {"breaking", d.breaking}, {"total", d.total()}};
}

Dissipation dissipation_from_json(const nlohmann::json& j) {
  Dissipation d;
  d.damping = j.value("damping", 0.0);
  d.sliding = j.value("sliding", 0.0);
  d.rolling = j.value("rolling", 0.0);
  d.twisting = j.value("twisting", 0.0);
  d.forming = j.value("forming", 0.0);
  d.breaking = j.value("breaking", 0.0);
  return d;
}

nlohmann::json history_to_json(const std::vector<HistoryEntry>& entries) {
  nlohmann::json out = nlohmann::json::array();
  for (const HistoryEntry& e : entries) {
    const dominik_tielens::State& s = e.contact.springs;
    out.push_back({e.id_lo, e.id_hi, s.pointer_i.x, s.pointer_i.y, s.pointer_i.z, s.pointer_j.x, s.pointer_j.y,
                   s.pointer_j.z, s.twist});
  }
  return out;
}

std::vector<HistoryEntry> history_from_json(const nlohmann::json& j) {
  if (!j.is_array()) throw InputError("checkpoint history", "not an array", "a list of contacts");
  std::vector<HistoryEntry> out;
  out.reserve(j.size());
  for (const auto& row : j) {
    if (!row.is_array() || row.size() != 9 || !row[0].is_number_unsigned() || !row[1].is_number_unsigned())
      throw InputError("checkpoint history", row.dump(), "each contact is [id_lo, id_hi, 7 numbers]");
    double v[7];
    for (int k = 0; k < 7; ++k) {
      if (!row[2 + k].is_number() || !std::isfinite(row[2 + k].get<double>()))
        throw InputError("checkpoint history", row.dump(), "finite numbers");
      v[k] = row[2 + k].get<double>();
    }
    out.push_back({row[0].get<std::uint32_t>(), row[1].get<std::uint32_t>(),
                   JkrSpringsContact{dominik_tielens::State{{v[0], v[1], v[2]}, {v[3], v[4], v[5]}, v[6]}, {}}});  // energies: restore()
  }
  return out;
}

}  // namespace dustsim
