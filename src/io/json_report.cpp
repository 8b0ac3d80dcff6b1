#include "io/json_report.hpp"

#include "contact/capped_resistance.hpp"

#include "contact/derived_constants.hpp"
#include "dustsim/version.hpp"

namespace dustsim {

nlohmann::json derived_json(const Material& m, const ModelSettings& s) {
  const DerivedConstants d = derive(m);
  return {{"grain_mass", d.grain_mass},
          {"moment_of_inertia", d.moment_of_inertia},
          {"reduced_radius", d.reduced_radius},
          {"reduced_modulus", d.reduced_modulus},
          {"shear_modulus", d.shear_modulus},
          {"adhesion_force", d.adhesion_force},
          {"equilibrium_overlap", d.equilibrium_overlap},
          {"rolling_torque_cap", d.rolling_torque_cap},
          {"sliding_force_cap_at_equilibrium", d.sliding_force_cap_equ},
          {"twisting_torque_cap_at_equilibrium", d.twisting_torque_cap_equ},
          {"rolling_energy", d.rolling_energy},
          {"yield_strength", d.yield_strengths},
          {"v_plast", d.v_plast},
          // eta_t = (c / dt) m, eta_r = (c / dt) I for like grains.
          {"sliding_regularization", regularization_rate(s) * d.grain_mass},
          {"rolling_regularization", regularization_rate(s) * d.moment_of_inertia},
          {"hertz_contact_time_1ms", d.hertz_contact_time_1ms},
          {"oscillation_period", d.oscillation_period},
          {"steps_per_oscillation", d.oscillation_period / s.time_step},
          {"steps_per_contact_1ms", d.hertz_contact_time_1ms / s.time_step},
          {"sound_speed_factor", d.sound_speed_factor},
          {"sound_speed_reference_contacts", kReferenceContacts},
          {"sound_speed", sound_speed(m, kReferenceContacts)},
          {"reference_reading", reading_json(m)}};
}

nlohmann::json to_json(const ClusterStructure& s) {
  return {{"n", s.grains},
          {"radius", s.radius},
          {"radius_of_gyration", s.radius_of_gyration},
          {"filling_factor", s.filling_factor},
          {"filling_factor_global", s.filling_factor_global},
          {"contacts", s.contacts},
          {"centre", {s.centre.x, s.centre.y, s.centre.z}}};
}

nlohmann::json to_json(const std::vector<RadialShell>& profile) {
  nlohmann::json j = nlohmann::json::array();
  for (const RadialShell& shell : profile)
    j.push_back({{"inner", shell.inner}, {"outer", shell.outer}, {"grains", shell.grains},
                 {"volume_fraction", shell.volume_fraction}});
  return j;
}

nlohmann::json to_json(const FragmentSummary& f) {
  return {{"size", f.size},
          {"grains_from", f.grains_from},
          {"velocity", {f.velocity.x, f.velocity.y, f.velocity.z}},
          {"granular_temperature", f.granular_temperature},
          {"filling_factor", f.filling_factor},
          {"radius", f.radius},
          {"radius_of_gyration", f.radius_of_gyration}};
}

FragmentSummary fragment_summary_from_json(const nlohmann::json& j) {
  FragmentSummary f;
  f.size = j.at("size").get<std::size_t>();
  f.grains_from = j.at("grains_from").get<std::vector<std::size_t>>();
  const auto v = j.at("velocity").get<std::vector<double>>();
  f.velocity = {v.at(0), v.at(1), v.at(2)};
  f.granular_temperature = j.at("granular_temperature").get<double>();
  f.filling_factor = j.at("filling_factor").get<double>();
  f.radius = j.at("radius").get<double>();
  f.radius_of_gyration = j.at("radius_of_gyration").get<double>();
  return f;
}

nlohmann::json to_json(const std::vector<EscapedFragment>& escaped) {
  nlohmann::json j = nlohmann::json::array();
  for (const EscapedFragment& e : escaped)
    j.push_back({{"fragment", to_json(e.summary)}, {"contacts", e.contacts}, {"step", e.step}, {"time", e.time}});
  return j;
}

std::vector<EscapedFragment> escaped_from_json(const nlohmann::json& j) {
  std::vector<EscapedFragment> out;
  if (!j.is_array()) return out;
  for (const auto& e : j)
    out.push_back({fragment_summary_from_json(e.at("fragment")), e.at("contacts").get<std::size_t>(),
                   e.at("step").get<std::uint64_t>(), e.at("time").get<double>()});
  return out;
}

nlohmann::json to_json(const std::optional<PartnerGrowth>& g) {
  if (!g) return nullptr;
  const auto or_null = [](const auto& x) { return x ? nlohmann::json(*x) : nlohmann::json(nullptr); };
  return {{"grains", {g->grains_a, g->grains_b}},
          {"larger", g->larger},
          {"smaller", g->smaller},
          {"largest_over_larger", g->largest_over_larger},
          {"growth_efficiency", g->growth_efficiency},
          {"transfer_grains", or_null(g->transfer_grains)},
          {"transfer_fraction", or_null(g->transfer_fraction)}};
}

nlohmann::json to_json(const CollisionOutcome& o) {
  nlohmann::json large = nlohmann::json::array();
  for (const auto& f : o.large_fragments) large.push_back(to_json(f));
  return {{"grains", o.grains},
          {"n1", o.n1},
          {"n2", o.n2},
          {"n_s", o.destruction},
          {"x", o.asymmetry},
          {"outcome", o.outcome},
          {"filling_factor", o.filling_factor},
          {"filling_factor_readings",
           {{"largest_fragment", o.filling_readings.largest_fragment},
            {"significant_fragments", o.filling_readings.significant_fragments},
            {"significant_fragment_grains", o.filling_readings.significant_grains},
            {"significant_fragment_fraction", kSignificantFragment},
            {"all_grains", o.filling_readings.all_grains}}},
          {"fragment_count", o.fragment_sizes.size()},
          {"fragment_sizes", o.fragment_sizes},
          {"contacts", o.contacts},
          {"large_fragments", large},
          {"small_fragments", {{"count", o.small_fragments}, {"grains_from", o.small_fragment_grains_from}}},
          {"escaped", {{"fragments", o.escaped_fragments}, {"grains", o.escaped_grains}}},
          {"partners", to_json(o.partners)}};
}

nlohmann::json reading_json(const Material& m) {
  const std::string reading = reference_reading(m);
  return reading.empty() ? nlohmann::json(nullptr) : nlohmann::json(reading);
}

nlohmann::json version_json() { return {{"version", kVersion}, {"git", kGitVersion}}; }

}  // namespace dustsim
