// The pair style dustsim/ringl2012 (pair_dustsim_ringl2012.h, docs/lammps.md).
// Only the std::string overloads of LAMMPS's error and log calls are used
// (lammps/fmt_compat/fmt/format.h says why).
#include "pair_dustsim_ringl2012.h"

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include "contact/contact_model.hpp"
#include "contact/geometry.hpp"
#include "core/error.hpp"
#include "core/sphere.hpp"
#include "core/validate.hpp"
#include "core/vec3.hpp"
#include "law_setup.hpp"

using namespace LAMMPS_NS;
using dustsim::Vec3;

namespace {

const std::string kName = "pair dustsim/ringl2012";

std::vector<std::string> words_of(int narg, char** arg, int first) {
  std::vector<std::string> w;
  for (int k = first; k < narg; ++k) w.emplace_back(arg[k]);
  return w;
}

Vec3 vec(const double* a) { return {a[0], a[1], a[2]}; }

void add(double* a, const Vec3& b) {
  a[0] += b.x;
  a[1] += b.y;
  a[2] += b.z;
}

}  // namespace

PairDustsimRingl2012::PairDustsimRingl2012(LAMMPS* instance)
    : Pair(instance), style_(std::make_unique<dustsim::lammps::StyleOptions>()) {
  single_enable = 0;
  restartinfo = 0;      // a restart file keeps no coefficients: after read_restart, give pair_style and pair_coeff again
  one_coeff = 0;        // pair_coeff * * only, checked in coeff() with its own message
  finitecutflag = 1;    // the cutoff follows the atoms' radii
  comm_forward = 0;
  comm_reverse = 0;
}

PairDustsimRingl2012::~PairDustsimRingl2012() {
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
  }
}

void PairDustsimRingl2012::allocate() {
  allocated = 1;
  const int n = atom->ntypes;
  memory->create(setflag, n + 1, n + 1, "pair:setflag");
  memory->create(cutsq, n + 1, n + 1, "pair:cutsq");
  for (int i = 1; i <= n; ++i)
    for (int j = i; j <= n; ++j) setflag[i][j] = 0;
}

void PairDustsimRingl2012::settings(int narg, char** arg) {
  try {
    *style_ = dustsim::lammps::parse_style_options(words_of(narg, arg, 0));
  } catch (const dustsim::InputError& e) {
    error->all(FLERR, kName + ": " + e.what());
  }
}

void PairDustsimRingl2012::coeff(int narg, char** arg) {
  if (narg < 3)
    error->all(FLERR, kName + ": pair_coeff * * SOURCE [key=value ...]: SOURCE is a dustsim material preset "
                              "(silica, silica-printed, ice) or configuration file (*.toml)");
  if (std::strcmp(arg[0], "*") != 0 || std::strcmp(arg[1], "*") != 0)
    error->all(FLERR, kName + ": pair_coeff " + arg[0] + " " + arg[1] +
                          ": must be * * (one law for every atom type: the grains' radii and masses come from "
                          "the atoms)");
  parse_law(arg[2], words_of(narg, arg, 3));
  if (!allocated) allocate();
  for (int i = 1; i <= atom->ntypes; ++i)
    for (int j = i; j <= atom->ntypes; ++j) setflag[i][j] = 1;
}

// Every rank reads the source (a configuration file is read on each): where
// all fail alike (a bad key, a missing file) error->all reports it once; where
// only some fail (a file one node cannot read), those abort the run
// (error->one), and the others wait in error->all's barrier, not in a collective
// of their own.
void PairDustsimRingl2012::parse_law(const std::string& source, const std::vector<std::string>& overrides) {
  std::string failure;
  try {
    law_ = std::make_unique<dustsim::lammps::LawSettings>(dustsim::lammps::parse_coeff(source, overrides));
  } catch (const dustsim::InputError& e) {
    failure = kName + ": pair_coeff: " + e.what();
  }
  int failed_here = failure.empty() ? 0 : 1, failed_anywhere = 0, failed_everywhere = 0;
  MPI_Allreduce(&failed_here, &failed_anywhere, 1, MPI_INT, MPI_MAX, world);
  MPI_Allreduce(&failed_here, &failed_everywhere, 1, MPI_INT, MPI_MIN, world);
  if (failed_everywhere) error->all(FLERR, failure);
  if (failed_here) error->one(FLERR, failure + " (on this rank only)");
  if (failed_anywhere) error->all(FLERR, kName + ": pair_coeff failed on another rank (its message above)");
}

void PairDustsimRingl2012::init_style() {
  if (!atom->radius_flag || !atom->rmass_flag || !atom->omega_flag || !atom->torque_flag)
    error->all(FLERR, kName + " needs per-atom radius, mass, omega and torque: use atom_style sphere");
  if (!comm->ghost_velocity)
    error->all(FLERR, kName + " needs the velocities and spins of ghost atoms (the damping and the friction "
                              "read them): add `comm_modify vel yes` before the run");
  if (std::strcmp(update->unit_style, "si") != 0)
    error->all(FLERR, kName + " takes SI units (dustsim's parameters are in m, kg and s): add `units si`, "
                              "not units " + update->unit_style);
  if (!law_) error->all(FLERR, kName + ": no pair_coeff * * SOURCE before the run");

  double local_max = 0.0, local_min[2] = {INFINITY, INFINITY}, global_min[2];
  for (int i = 0; i < atom->nlocal; ++i) {
    const double r = atom->radius[i];
    local_max = std::max(local_max, r);
    local_min[0] = std::min(local_min[0], r);
    local_min[1] = std::min(local_min[1], atom->rmass[i] / dustsim::sphere_mass(r, 1.0));
  }
  MPI_Allreduce(&local_max, &max_radius_, 1, MPI_DOUBLE, MPI_MAX, world);
  MPI_Allreduce(local_min, global_min, 2, MPI_DOUBLE, MPI_MIN, world);
  min_radius_ = global_min[0];
  min_density_ = global_min[1];
  if (!(min_radius_ > 0.0)) error->all(FLERR, kName + ": every atom needs a radius > 0 (a diameter in the data file)");

  if (comm->me == 0 && std::fabs(law_->model.time_step - update->dt) > 1e-9 * update->dt)
    error->warning(FLERR, kName + ": LAMMPS's timestep " + dustsim::format_value(update->dt) +
                              " s differs from the configuration's model.time_step " +
                              dustsim::format_value(law_->model.time_step) + " s; the law takes LAMMPS's");
  build_model(style_->speed ? *style_->speed : velocity_span());
  neighbor->request(this, instance_me);
}

double PairDustsimRingl2012::atom2cut(int i) { return 2.0 * atom->radius[i]; }

double PairDustsimRingl2012::radii2cut(double r1, double r2) { return r1 + r2; }

double PairDustsimRingl2012::init_one(int, int) {
  // Contacts exist while d < R_i + R_j <= 2 R_max; the neighbour skin comes on top.
  return 2.0 * max_radius_;
}

// A new timestep between runs: the law's rates follow it (before the first
// run, init_style builds the law).
void PairDustsimRingl2012::reset_dt() {
  if (model_) build_model(checked_speed_);
}

void PairDustsimRingl2012::build_model(double speed) {
  checked_speed_ = speed;
  try {
    model_ = std::make_unique<dustsim::ContactModel>(
        law_->material,
        dustsim::lammps::model_for_run(*law_, *style_, update->dt, speed, min_radius_, min_density_));
  } catch (const dustsim::InputError& e) {
    error->all(FLERR, kName + ": LAMMPS's timestep at a relative speed of " + dustsim::format_value(speed) +
                          " m/s (the style's `speed` keyword, else the largest in the state): " + e.what());
  }
}

double PairDustsimRingl2012::velocity_span() const {
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (int i = 0; i < atom->nlocal; ++i)
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], atom->v[i][k]);
      hi[k] = std::max(hi[k], atom->v[i][k]);
    }
  double glo[3], ghi[3];
  MPI_Allreduce(lo, glo, 3, MPI_DOUBLE, MPI_MIN, world);
  MPI_Allreduce(hi, ghi, 3, MPI_DOUBLE, MPI_MAX, world);
  double s2 = 0.0;
  for (int k = 0; k < 3; ++k)
    if (ghi[k] >= glo[k]) s2 += (ghi[k] - glo[k]) * (ghi[k] - glo[k]);
  return std::sqrt(s2);
}

void PairDustsimRingl2012::compute(int eflag, int vflag) {
  ev_init(eflag, vflag);
  double** x = atom->x;
  double** v = atom->v;
  double** f = atom->f;
  double** omega = atom->omega;
  double** torque = atom->torque;
  const double* radius = atom->radius;
  const double* rmass = atom->rmass;
  const int nlocal = atom->nlocal;
  const int newton_pair = force->newton_pair;
  const dustsim::ContactModel& law = *model_;

  for (int ii = 0; ii < list->inum; ++ii) {
    const int i = list->ilist[ii];
    const Vec3 x_i = vec(x[i]), v_i = vec(v[i]), w_i = vec(omega[i]);
    const double inv_mass_i = 1.0 / rmass[i];
    const double inv_inertia_i = 1.0 / dustsim::sphere_moment_of_inertia(rmass[i], radius[i]);
    const int* jlist = list->firstneigh[i];
    for (int jj = 0; jj < list->numneigh[i]; ++jj) {
      const int j = jlist[jj] & NEIGHMASK;
      const Vec3 separation = x_i - vec(x[j]);  // ghosts carry the periodic images
      const double rsq = dot(separation, separation);
      const dustsim::PairRadii radii = dustsim::PairRadii::of(radius[i], radius[j]);
      if (!(rsq < radii.reach * radii.reach)) continue;
      const dustsim::ContactGeometry g = dustsim::make_contact_geometry(separation, std::sqrt(rsq), radii,
                                                                        v_i - vec(v[j]), w_i, vec(omega[j]));
      const dustsim::PairInertia pair = dustsim::PairInertia::of(
          inv_mass_i, 1.0 / rmass[j], inv_inertia_i, 1.0 / dustsim::sphere_moment_of_inertia(rmass[j], radius[j]));
      const dustsim::ContactForces c = law.evaluate(g, pair);
      add(f[i], c.force_i);
      add(torque[i], c.torque_i);
      if (newton_pair || j < nlocal) {
        add(f[j], -c.force_i);
        add(torque[j], c.torque_j);
      }
      if (evflag) {
        const double energy = eflag ? law.contact_energy(g.overlap, g.reduced_radius) : 0.0;
        ev_tally_xyz(i, j, nlocal, newton_pair, energy, 0.0, c.force_i.x, c.force_i.y, c.force_i.z, separation.x,
                     separation.y, separation.z);
      }
    }
  }
  if (vflag_fdotr) virial_fdotr_compute();
}
