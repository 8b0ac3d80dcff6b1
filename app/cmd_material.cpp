// `dustsim material`: the material, the model settings and every derived constant.
#include <fmt/format.h>

#include <algorithm>

#include "contact/derived_constants.hpp"
#include "common.hpp"
#include "experiments/material_report.hpp"
#include "experiments/two_grain_json.hpp"

namespace dustsim::cli {

namespace {

void print_table(const Config& c) {
  const DerivedConstants d = derive(c.material);
  const Material& m = c.material;
  fmt::print("material {}\n", m.name);
  fmt::print("  grain radius R_g           {:.4g} m\n", m.grain_radius);
  fmt::print("  density rho                {:.4g} kg/m^3\n", m.density);
  fmt::print("  Young's modulus Y          {:.4g} Pa\n", m.youngs_modulus);
  fmt::print("  Poisson's ratio nu         {:.4g}\n", m.poisson_ratio);
  fmt::print("  surface energy gamma       {:.4g} J/m^2\n", m.surface_energy);
  fmt::print("  damping time A             {:.4g} s\n", m.damping_time);
  fmt::print("  rolling yield distance xi  {:.4g} m\n", m.rolling_yield_distance);
  fmt::print("derived\n");
  fmt::print("  grain mass m               {:.4g} kg\n", d.grain_mass);
  fmt::print("  moment of inertia I        {:.4g} kg m^2\n", d.moment_of_inertia);
  fmt::print("  reduced radius R_red       {:.4g} m\n", d.reduced_radius);
  fmt::print("  reduced modulus M          {:.4g} Pa   (Y / (2 (1 - nu^2)))\n", d.reduced_modulus);
  fmt::print("  shear modulus G            {:.4g} Pa\n", d.shear_modulus);
  fmt::print("  adhesion force f_adh       {:.4g} N\n", d.adhesion_force);
  fmt::print("  equilibrium overlap        {:.4g} m\n", d.equilibrium_overlap);
  fmt::print("  rolling torque cap D_r     {:.4g} N m\n", d.rolling_torque_cap);
  fmt::print("  rolling energy E_roll      {:.4g} J\n", d.rolling_energy);
  fmt::print("  v_plast (J = 6, 9 GPa)     {:.4g}, {:.4g} m/s\n", d.v_plast[0], d.v_plast[1]);
  fmt::print("  Hertz contact time, 1 m/s  {:.4g} s = {:.1f} steps\n", d.hertz_contact_time_1ms,
             d.hertz_contact_time_1ms / c.model.time_step);
  fmt::print("  oscillation period         {:.4g} s = {:.1f} steps\n", d.oscillation_period,
             d.oscillation_period / c.model.time_step);
  fmt::print("  sound speed v_sound        {:.4g} m/s   (eq. 10, n_c = {:.0f} as the reference's two clusters; "
             "(1 - 2/n_c) x {:.4g} m/s)\n",
             sound_speed(m, kReferenceContacts), kReferenceContacts, d.sound_speed_factor);
  const std::string reading = reference_reading(m);
  if (!reading.empty()) fmt::print("  reading of the reference   {}   (docs/model.md, \"The reference as run\")\n", reading);
  const double speed = std::max(c.collision.speed, 1.0);
  fmt::print("time step dt                 {:.4g} s   (at most t_c/20 = {:.4g} s at collision.speed {:g} m/s)\n",
             c.model.time_step, max_safe_time_step(m, speed), speed);
  const MeasuredLaw law = measure_law(c);
  fmt::print("measured with this law (two-grain runs; repulsion {})\n",
             c.model.clip_repulsion ? "clipped at zero" : "not clipped");
  fmt::print("  restitution, 1 m/s, {}  {:.4f}\n", law.with_adhesion ? "with JKR  " : "no adhesion",
             law.restitution_1ms);
  fmt::print("  v_frag (dimer break-up)    {:.4f} m/s relative, {:.4f} m/s per grain\n", law.vfrag.relative,
             law.vfrag.per_grain);
  fmt::print("  break-up energy E_break    {:.4g} J\n", law.vfrag.break_energy);
  if (c.model.contact != kJkrSpringsLaw) return;
  // The jkr-dt law's own constants (docs/model.md, "The jkr-dt law"); the
  // derived f_adh, D_r and E_roll above are the reference law's.
  const nlohmann::json k = jkr_constants_json(m, c.model);
  fmt::print("jkr-dt law, two like grains\n");
  fmt::print("  contact radius a0          {:.4g} m   (delta_0 = {:.4g} m)\n", k["equilibrium_contact_radius"].get<double>(),
             k["equilibrium_overlap"].get<double>());
  fmt::print("  pull-off force F_c         {:.4g} N\n", k["pull_off_force"].get<double>());
  fmt::print("  critical separation        {:.4g} m\n", k["critical_separation"].get<double>());
  fmt::print("  breaking energy            {:.4g} J\n", k["breaking_energy"].get<double>());
  fmt::print("  sticking speed, undamped   {:.4g} m/s\n", k["sticking_speed_undamped"].get<double>());
  fmt::print("  rolling energy E_roll      {:.4g} J   (xi_crit {:.4g} m)\n", k["rolling_energy"].get<double>(),
             k["rolling_critical"].get<double>());
  fmt::print("  contact time t_c           {:.4g} s   (dt <= t_c / 20)\n", k["contact_time"].get<double>());
}

}  // namespace

void register_material(CLI::App& app) {
  auto opts = std::make_shared<CommonOptions>();
  CLI::App* cmd = app.add_subcommand("material", "Print a material's parameters and derived constants");
  add_common_options(*cmd, *opts);
  cmd->callback([opts] {
    const Config c = load(*opts);
    if (opts->json) {
      print_json(material_report(c));
    } else {
      print_table(c);
    }
  });
}

}  // namespace dustsim::cli
