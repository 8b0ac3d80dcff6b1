/* The reference law of dustsim (docs/model.md; Ringl et al. 2012, ApJ 752:151,
   section 2) as a LAMMPS pair style: Hertz repulsion with viscoelastic
   damping, constant adhesion, and regularised sliding, rolling and twisting
   friction between spheres of atom_style sphere, evaluated by dustsim's own
   contact headers (src/contact/contact_model.hpp): the formula lives there
   once. docs/lammps.md gives the commands.

     pair_style dustsim/ringl2012 [adhesion yes|no] [damping yes|no]
                                  [friction yes|no] [clip yes|no] [speed V]
     pair_coeff * * SOURCE [key=value ...]

   SOURCE is a dustsim material preset or configuration file (lammps/law_setup.hpp). */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(dustsim/ringl2012, PairDustsimRingl2012);
// clang-format on
#else

#ifndef LMP_PAIR_DUSTSIM_RINGL2012_H
#define LMP_PAIR_DUSTSIM_RINGL2012_H

#include <memory>
#include <string>
#include <vector>

#include "pair.h"

namespace dustsim {
class ContactModel;
namespace lammps {
struct LawSettings;
struct StyleOptions;
}  // namespace lammps
}  // namespace dustsim

namespace LAMMPS_NS {

class PairDustsimRingl2012 : public Pair {
 public:
  explicit PairDustsimRingl2012(class LAMMPS *);
  ~PairDustsimRingl2012() override;

  void compute(int, int) override;
  void settings(int, char **) override;
  void coeff(int, char **) override;
  void init_style() override;
  double init_one(int, int) override;
  void reset_dt() override;
  // The cutoff of atom i and of a pair of radii, for neighbor multi
  // (LAMMPS's finite-size styles): the grains touch while d < R_i + R_j.
  double atom2cut(int i) override;
  double radii2cut(double r1, double r2) override;

 private:
  // The largest relative speed of any two atoms now, bounded by the span of
  // their velocities per axis: sqrt(sum over axes of (max - min)^2) [m/s].
  double velocity_span() const;
  // The law for the current update->dt, checked at `speed` [m/s].
  void build_model(double speed);
  void allocate();

  // The law from pair_coeff's words; the pair_style switches in force at a
  // run's start are applied then (build_model), so a pair_style given again
  // changes them.
  void parse_law(const std::string& source, const std::vector<std::string>& overrides);

  std::unique_ptr<dustsim::lammps::StyleOptions> style_;
  std::unique_ptr<dustsim::lammps::LawSettings> law_;
  std::unique_ptr<dustsim::ContactModel> model_;
  double checked_speed_ = 0.0;  // the speed the time step was last checked at [m/s]
  double max_radius_ = 0.0;     // the largest atom radius at init [m]
  double min_radius_ = 0.0;     // the smallest, for the time-step check [m]
  double min_density_ = 0.0;    // the smallest m / (4/3 pi r^3) of the atoms, for the same [kg/m^3]
};

}  // namespace LAMMPS_NS

#endif
#endif
