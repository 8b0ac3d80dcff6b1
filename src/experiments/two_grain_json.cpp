#include "experiments/two_grain_json.hpp"
#include "experiments/history_json.hpp"

#include "contact/rolling.hpp"

namespace dustsim {

nlohmann::json to_json(const PairCollisionResult& r) {
  nlohmann::json j = {{"touched", r.touched},
          {"stuck", r.stuck},
          {"restitution", r.restitution},
          {"normal_speed_in", r.normal_speed_in},
          {"normal_speed_out", r.normal_speed_out},
          {"tangential_speed_out", r.tangential_speed_out},
          {"contact_time", r.contact_time},
          {"max_overlap", r.max_overlap},
          {"kinetic_energy_in", r.kinetic_energy_in},
          {"kinetic_energy_out", r.kinetic_energy_out},
          {"spin_out", r.spin_out},
          {"time_step", r.time_step}};
  if (r.dissipated) j["dissipated"] = to_json(*r.dissipated);
  return j;
}

nlohmann::json jkr_constants_json(const Material& m, const ModelSettings& settings) {
  const JkrSpringsModel law(m, settings);
  const double r = 0.5 * m.grain_radius;
  const jkr::Scales s = law.scales(r);
  const dominik_tielens::Params k = law.springs(s, r);
  return {{"equilibrium_contact_radius", s.equilibrium_radius},
          {"pull_off_force", s.pull_off_force},
          {"critical_separation", s.critical_separation},
          {"equilibrium_overlap", s.equilibrium_overlap()},
          {"breaking_energy", jkr::energy(jkr::breaking_radius(s), s) - jkr::energy(s.equilibrium_radius, s)},
          {"sticking_speed_undamped", jkr_sticking_speed(m)},
          {"rolling_energy", rolling::rolling_energy(m.surface_energy, r, k.rolling_critical)},
          {"sliding_stiffness", k.sliding_stiffness},
          {"rolling_stiffness", k.rolling_stiffness},
          {"twisting_stiffness", k.twisting_stiffness},
          {"sliding_critical", k.sliding_critical},
          {"rolling_critical", k.rolling_critical},
          {"twisting_critical", k.twisting_critical},
          {"contact_time", jkr_contact_time(m)}};
}

nlohmann::json to_json(const FragmentationVelocity& v) {
  return {{"v_frag_relative", v.relative}, {"v_frag_per_grain", v.per_grain}, {"e_break", v.break_energy},
          {"bracket", {v.low, v.high}},    {"runs", v.runs},                   {"definition", kFragmentationVelocityDefinition}};
}

}  // namespace dustsim
