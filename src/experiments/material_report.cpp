#include "experiments/material_report.hpp"

#include "experiments/two_grain_json.hpp"
#include "io/config_keys.hpp"
#include "io/json_report.hpp"

namespace dustsim {

MeasuredLaw measure_law(const Config& c) {
  const bool jkr = c.model.contact == kJkrSpringsLaw;
  ModelSettings pair_law = c.model;
  if (!jkr) pair_law.adhesion = false;
  PairCollisionSpec pair;
  pair.allow_long_run = c.run.allow_long_run;
  return {run_pair_collision(c.material, pair_law, pair).restitution, jkr,
          find_fragmentation_velocity(c.material, c.model, 1e-4, c.run.allow_long_run)};
}

nlohmann::json material_report(const Config& c) {
  nlohmann::json j = derived_json(c.material, c.model);
  j["material"] = section_json(c, "material");
  j["model"] = section_json(c, "model");
  // The time step rule (io/config.hpp) at the collision speed.
  j["max_safe_time_step"] = max_safe_time_step(c.material, c.collision.speed);
  const MeasuredLaw law = measure_law(c);
  j["restitution_1ms"] = law.restitution_1ms;
  j["restitution_1ms_with_adhesion"] = law.with_adhesion;
  if (c.model.contact == kJkrSpringsLaw) j["jkr"] = jkr_constants_json(c.material, c.model);
  j["v_frag_relative"] = law.vfrag.relative;
  j["v_frag_per_grain"] = law.vfrag.per_grain;
  j["e_break"] = law.vfrag.break_energy;
  j["code"] = version_json();
  return j;
}

}  // namespace dustsim
