#include "io/lammps_input.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace dustsim {
namespace {

// A position's coordinate in a periodic box of side L as LAMMPS keeps it: the
// folded coordinate in [0, L) and its image count, x = folded + image L.
struct Folded {
  double x;
  long image;
};
Folded fold_with_image(double x, double side) {
  const double image = std::floor(x / side);
  double folded = x - image * side;
  if (folded >= side) folded -= side;  // x just below a multiple of L rounds up to it
  return {folded, static_cast<long>(image)};
}

}  // namespace

std::string lammps_data_text(const Particles& particles, const Box& box, double density, const std::string& title) {
  const std::size_t n = particles.size();
  int types = 1;
  for (std::size_t i = 0; i < n; ++i) types = std::max(types, particles.origin[i] + 1);
  // An open box: the grains' extent (LAMMPS's s boundaries then follow them).
  double lo = 0.0, hi = box.side;
  if (!box.periodic)
    for (std::size_t i = 0; i < n; ++i)
      for (double c : {particles.position[i].x, particles.position[i].y, particles.position[i].z}) {
        lo = std::min(lo, c - particles.radius[i]);
        hi = std::max(hi, c + particles.radius[i]);
      }
  std::string s = fmt::format("{}\n\n{} atoms\n{} atom types\n\n", title, n, types);
  for (const char* axis : {"x", "y", "z"}) s += fmt::format("{} {} {}lo {}hi\n", lo, hi, axis, axis);
  s += "\nAtoms # sphere\n\n";
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& p = particles.position[i];
    const int type = particles.origin[i] + 1;
    const double diameter = 2.0 * particles.radius[i];
    if (box.periodic) {
      const Folded x = fold_with_image(p.x, box.side), y = fold_with_image(p.y, box.side),
                   z = fold_with_image(p.z, box.side);
      s += fmt::format("{} {} {} {} {} {} {} {} {} {}\n", particles.id[i] + 1, type, diameter,
                       density, x.x, y.x, z.x, x.image, y.image, z.image);
    } else {
      s += fmt::format("{} {} {} {} {} {} {} 0 0 0\n", particles.id[i] + 1, type, diameter,
                       density, p.x, p.y, p.z);
    }
  }
  s += "\nVelocities\n\n";
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 &v = particles.velocity[i], &w = particles.spin[i];
    s += fmt::format("{} {} {} {} {} {} {}\n", particles.id[i] + 1, v.x, v.y, v.z, w.x,
                     w.y, w.z);
  }
  s += "\nClusters\n\n";
  for (std::size_t i = 0; i < n; ++i) s += fmt::format("{} {}\n", particles.id[i] + 1, int{particles.origin[i]});
  return s;
}

double lammps_bin_size(double box_side, double max_radius, double skin) {
  return std::max(0.5 * (2.0 * max_radius + skin), box_side / 128.0);
}

std::string lammps_input_text(const LammpsRun& run) {
  // The dump's columns: dustsim's own dump columns that LAMMPS can give (io/lammps_dump.hpp reads them by name).
  const char* const kColumns = "id type xu yu zu vx vy vz omegax omegay omegaz radius mass i_cluster";
  // LAMMPS dumps at multiples of the interval only: a run whose last step is
  // not one appends its last frame, which `dustsim analyze` reads by default.
  const std::uint64_t every = std::max<std::uint64_t>(run.dump_every, 1);
  const std::string last_frame =
      run.steps % every == 0 ? std::string()
                             : fmt::format("# The last step as the dump's last frame ({} is not a multiple of {}).\n"
                                           "write_dump      all custom {} {} modify sort id format float %.17g "
                                           "append yes\n",
                                           run.steps, every, run.dump_file, kColumns);
  std::string s = run.header;
  if (!s.empty() && s.back() != '\n') s += '\n';
  const char* boundary = run.periodic ? "p p p" : "s s s";
  s += fmt::format(R"(
units           si
atom_style      sphere
atom_modify     map yes
boundary        {boundary}
newton          on
# The law reads the velocities and spins of ghost atoms (damping, friction).
comm_modify     vel yes
# The origin cluster of each grain, as dustsim's analysis reads it (i_cluster).
fix             origin all property/atom i_cluster ghost no
read_data       {data} fix origin NULL Clusters

# Material and model from dustsim's configuration; dt is checked at this speed [m/s].
pair_style      dustsim/ringl2012 speed {speed}
pair_coeff      * * {config}
neighbor        {skin} bin
neigh_modify    delay 0 every 1 check yes binsize {bin}

timestep        {dt}
fix             integrate all nve/sphere
compute         spin all erotate/sphere
thermo_style    custom step time ke c_spin pe
thermo_modify   norm no format float %.10g
thermo          {thermo}
dump            trajectory all custom {dump_every} {dump} {columns}
dump_modify     trajectory sort id format float %.17g
run             {steps}
{last_frame})",
                   fmt::arg("boundary", boundary), fmt::arg("data", run.data_file), fmt::arg("speed", run.speed),
                   fmt::arg("config", run.config_file), fmt::arg("skin", run.skin), fmt::arg("bin", run.bin_size), fmt::arg("dt", run.time_step),
                   fmt::arg("thermo", std::max<std::uint64_t>(run.thermo_every, 1)),
                   fmt::arg("dump_every", every), fmt::arg("dump", run.dump_file),
                   fmt::arg("steps", run.steps), fmt::arg("columns", kColumns),
                   fmt::arg("last_frame", last_frame));
  return s;
}

}  // namespace dustsim
