#pragma once
// Outcome tables for dust-coagulation codes (docs/tables.md): a study's runs
// grouped by their partners and speed, one row per impact parameter b and
// one averaged over b with the report's area weights, each holding the
// outcome's statistics over seeds. Units SI: m, m/s, kg; masses relative to
// the total mass M of both partners are dimensionless.
#include <compare>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sweep/fragment_statistics.hpp"
#include "sweep/study_results.hpp"

namespace dustsim {

// Versions the columns and their definitions (docs/tables.md, "Versions").
inline constexpr int kOutcomeTableSchemaVersion = 5;

// What a row's two partners are. Rows with equal partners and speed share
// one average over b.
struct Partners {
  std::size_t n_a = 0, n_b = 0;  // grains of cluster a and cluster b (results.json clusters[k].n)
  std::string cluster_kind;      // collision.cluster_kind, "a/b" when collision.cluster_kind_b differs
  std::string material;          // material.preset
  double filling_factor = 0.0;   // collision.filling_factor, the target the clusters are grown to
  // The study's other varied keys, "key=value" joined by ';' in key order
  // ("" if none): rows differing in them are kept apart.
  std::string conditions;

  // The smaller partner's mass over the larger's, in (0, 1] (equal grains).
  double mass_ratio() const;
  auto operator<=>(const Partners&) const = default;
};

// A 95 % confidence interval of a probability.
struct Interval {
  double low = 0.0, high = 1.0;
};

// The Wilson score interval (Wilson 1927) of a proportion p observed over n
// trials, at z = 1.96 (95 %): (p + z^2/2n -+ z sqrt(p(1-p)/n + z^2/4n^2)) /
// (1 + z^2/n). Unlike p -+ z sqrt(p(1-p)/n) it stays inside [0, 1] and is not
// empty at p = 0 or 1: one run that sticks gives [0.207, 1]. n may be an
// effective count (the average over b: Kish's 1 / sum w_i^2 / n_i).
Interval wilson_interval(double p, double n);

// Mean and sample standard deviation (n - 1; 0 for one run) over runs.
struct MeanStdev {
  double mean = 0.0, stdev = 0.0;
};

struct OutcomeRow {
  Partners partners;
  double v = 0.0;                       // relative speed [m/s]
  std::optional<double> b;              // b/R; empty on the average over b
  std::vector<double> b_values;         // the b/R the row holds, ascending
  std::optional<double> impact_offset;  // b [m], mean over the runs (rows of one b)
  std::size_t runs = 0;                 // runs (seeds) behind the row, over all its b
  double grain_mass = 0.0;              // m_0 = (4/3) pi r^3 rho [kg]
  double total_mass = 0.0;              // M, both partners' grains times m_0 [kg], mean over runs
  double filling_factor_a = 0.0, filling_factor_b = 0.0;  // the partners' initial mean local filling factors
  double radius_a = 0.0, radius_b = 0.0;                  // the partners' initial bounding radii [m]
  double sticking_probability = 0.0;    // fraction of runs with outcome "sticking" (X > 0.15)
  Interval sticking_interval;           // its 95 % Wilson interval over the row's runs
  double no_contact_probability = 0.0;  // fraction of runs with outcome "no contact" (the clusters never touched)
  // Fraction of runs whose outcome settled before the run ended (results.json
  // `settled`); below 1, some verdicts behind the row may still change.
  double settled_fraction = 0.0;
  std::size_t unsettled_runs = 0;       // runs behind the row (over all its b) that never settled
  MeanStdev m1, m2;                     // largest and second-largest fragment masses over M
  MeanStdev largest_over_larger;        // N1 / N_larger: the largest fragment's mass over the larger partner's
  MeanStdev growth_efficiency;          // (N1 - N_larger) / N_smaller (Wada et al. 2013)
  std::vector<double> number_per_unit_size;  // F(s) per size bin, mean over runs (what the fit fits)
  std::vector<double> mass_fraction;         // fraction of M in fragments of each size bin, mean over runs
  PowerLawFit fit;                           // F(s) = C s^-tau
  // Runs whose largest fragment has more than kLargeFragment grains
  // (results.json large_fragments[0]); the remnant and transfer statistics are over these.
  std::size_t remnant_runs = 0;
  MeanStdev remnant_filling_factor;     // its mean local filling factor
  MeanStdev remnant_radius;             // its bounding radius about its centre of mass [m]
  MeanStdev remnant_radius_of_gyration; // [m]
  MeanStdev transfer_mass;              // grains of the smaller partner in it, times m_0 [kg]
  MeanStdev transfer_fraction;          // the same over the smaller partner's mass
  // Runs whose second-largest fragment has more than kLargeFragment grains
  // (results.json large_fragments[1]); its statistics are over these.
  std::size_t second_runs = 0;
  MeanStdev second_filling_factor;      // its mean local filling factor
  MeanStdev second_radius;              // its bounding radius [m]
  // The fraction of M in fragments of each size bin without the two largest
  // (the fragments a coagulation code adds as new bodies), mean over runs.
  std::vector<double> mass_fraction_rest;
  MeanStdev impact_energy;              // E_imp = (1/2) mu v^2, mu = m_0 n_a n_b / (n_a + n_b) [J]
  // E_imp / (N E_roll), N = n_a + n_b, E_roll = 6 pi^2 gamma R_red xi of the
  // run's own material (docs/model.md, "Derived constants").
  MeanStdev impact_energy_per_rolling;
  // E_break = (m/4) v_frag^2 of the runs' material and law (the dimer's,
  // experiments/two_grain.hpp), mean over runs, and E_imp / (N E_break);
  // empty (has_break_energy false) where the table was made without them.
  bool has_break_energy = false;
  double break_energy = 0.0;            // [J]
  MeanStdev impact_energy_per_breaking;
};

// E_break [J] of a run's material and contact law, for the table's
// impact_energy_per_breaking: the caller measures it (the CLI with the
// dimer's two-grain runs, once per material and law).
using BreakEnergyOf = std::function<double(const StudyRun&)>;

// The impact energy of two partners of n_a and n_b grains of mass m_0 [kg]
// at relative speed v [m/s]: E_imp = (1/2) mu v^2 with the reduced mass
// mu = m_0 n_a n_b / (n_a + n_b) [J].
double impact_energy(double grain_mass, std::size_t n_a, std::size_t n_b, double v);

struct OutcomeTable {
  std::string study;        // the study's name (manifest.json)
  std::size_t jobs = 0;     // in the manifest
  std::size_t runs = 0;     // finished: the rows' runs
  SizeBins bins{1};         // the size bins of every row, up to the largest M in grains
  std::vector<OutcomeRow> rows;  // by partners, v, then b ascending with the average last
};

// The table of a study's finished runs. Throws InputError naming the study
// folder if it has no finished run, or a job whose results.json lacks a key.
// With break_energy_of, each run's E_break (else those columns are empty).
OutcomeTable outcome_table(const StudyResults& study, const std::string& study_dir,
                           const BreakEnergyOf& break_energy_of = {});

// The average over b of the rows of one partners and v (b ascending, their
// distributions in `bins`), with
// weights w = area_weights(b): means sum w_i mean_i, probabilities and
// distributions alike; standard deviations those of the mixture,
// sqrt(sum w_i (stdev_i^2 + (mean_i - mean)^2)). The remnant and transfer
// statistics use the rows with remnant runs, their weights renormalised.
OutcomeRow average_over_b(const std::vector<OutcomeRow>& rows, const SizeBins& bins);

}  // namespace dustsim
