#pragma once
// JSON views of results and derived constants, shared by the command line and
// result files. The configuration's own keys: io/config_keys.hpp.
#include <nlohmann/json.hpp>

#include "analysis/filling_factor.hpp"
#include "analysis/outcome.hpp"
#include "analysis/radial_profile.hpp"
#include "core/material.hpp"

namespace dustsim {

// Every derived constant, with the units in the key's documentation (docs/model.md).
nlohmann::json derived_json(const Material& m, const ModelSettings& s);
nlohmann::json to_json(const ClusterStructure& s);
nlohmann::json to_json(const std::vector<RadialShell>& profile);
nlohmann::json to_json(const FragmentSummary& f);
FragmentSummary fragment_summary_from_json(const nlohmann::json& j);
// The fragments that left an open box, as a checkpoint carries them.
nlohmann::json to_json(const std::vector<EscapedFragment>& escaped);
std::vector<EscapedFragment> escaped_from_json(const nlohmann::json& j);
// The partners' growth (docs/collision.md, "Unequal partners"), null if empty.
nlohmann::json to_json(const std::optional<PartnerGrowth>& g);
// The outcome keys (docs/collision.md): n1, n2, n_s, x, outcome, filling_factor,
// fragment_sizes, contacts, large_fragments, small fragments' mixing, partners.
nlohmann::json to_json(const CollisionOutcome& o);
// The code version, for every result.
nlohmann::json version_json();

// The material's reading of the reference (reference_reading, core/material.hpp)
// as JSON: "as run", "as printed", or null for any other material.
nlohmann::json reading_json(const Material& m);

}  // namespace dustsim
