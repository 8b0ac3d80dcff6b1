#include "experiments/history_json.hpp"

#include <cmath>
#include <cstdint>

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
    nlohmann::json row = {e.id_lo, e.id_hi};
    for (const double v : e.values) row.push_back(v);
    out.push_back(std::move(row));
  }
  return out;
}

std::vector<HistoryEntry> history_from_json(const nlohmann::json& j) {
  if (!j.is_array()) throw InputError("checkpoint history", "not an array", "a list of contacts");
  std::vector<HistoryEntry> out;
  out.reserve(j.size());
  for (const auto& row : j) {
    if (!row.is_array() || row.size() < 2 || !row[0].is_number_unsigned() || !row[1].is_number_unsigned() ||
        row[0].get<std::uint64_t>() > UINT32_MAX || row[1].get<std::uint64_t>() > UINT32_MAX)
      throw InputError("checkpoint history", row.dump(), "each contact is [id_lo, id_hi, the law's numbers]");
    HistoryEntry e{row[0].get<std::uint32_t>(), row[1].get<std::uint32_t>(), {}};
    for (std::size_t k = 2; k < row.size(); ++k) {
      if (!row[k].is_number() || !std::isfinite(row[k].get<double>()))
        throw InputError("checkpoint history", row.dump(), "finite numbers");
      e.values.push_back(row[k].get<double>());
    }
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace dustsim
