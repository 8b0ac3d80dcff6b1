#pragma once
// The statistics the study's tables share (the report, docs/sweeps.md, and the
// outcome tables, docs/tables.md): means over seeds, log2 bins of fragment
// size, the fragment size distributions in them, the power-law fit of the
// number distribution and the area weights of an average over b.
#include <cstddef>
#include <vector>

#include <nlohmann/json.hpp>

namespace dustsim {

// The arithmetic mean (0 for no values).
double mean(const std::vector<double>& x);
// The sample standard deviation, with n - 1 (0 for fewer than two values).
double sample_stdev(const std::vector<double>& x);
// The standard error of the mean, sample_stdev / sqrt(n) (0 for a single value).
double sem(const std::vector<double>& x);

// Log2 bins of fragment size s (grains): [1,1], [2,3], [4,7], ..., bin k
// holding 2^k <= s <= 2^(k+1) - 1, as many as cover sizes up to max_size.
struct SizeBins {
  std::vector<std::size_t> low, high;
  explicit SizeBins(std::size_t max_size);
  std::size_t count() const { return low.size(); }
  // The bin of a size >= 1, the last bin for sizes beyond it.
  std::size_t of(std::size_t size) const;
  double centre(std::size_t k) const;  // geometric centre sqrt(low high) [grains]
  double width(std::size_t k) const;   // sizes in the bin, high - low + 1 [grains]
  std::vector<double> centres() const;
};

// F(s): the number of fragments per unit size in each bin (fragments in the
// bin / its width) of one run's `fragment_sizes` (results.json).
std::vector<double> number_per_unit_size(const nlohmann::json& fragment_sizes, const SizeBins& bins);

// The mass-weighted distribution: the fraction of the total mass in
// fragments of each bin, sum over the bin of s / total_grains (equal grains:
// the grain-count fraction is the mass fraction). Sums to 1 over the bins;
// with without_largest = k the k largest fragments are left out (the sum is
// then the mass fraction of the rest).
std::vector<double> mass_fraction_per_bin(const nlohmann::json& fragment_sizes, std::size_t total_grains,
                                          const SizeBins& bins, std::size_t without_largest = 0);

// The largest size a power-law fit uses [grains].
inline constexpr double kPowerLawFitMaxSize = 100.0;

// The literal reading of the reference's F(n) (Ringl et al. 2012, section
// 3.4: "the number of fragments of size n"): one value per size n = 1, 2, ...,
// kPowerLawFitMaxSize, the fragments of exactly n grains in one run's
// `fragment_sizes` (results.json), no bins. literal_sizes() gives the n.
std::vector<double> number_per_size(const nlohmann::json& fragment_sizes);
std::vector<double> literal_sizes();

// Power-law fit of F(s) = C s^-tau by least squares on log F against log s,
// over the bins whose geometric centre s = sqrt(low high) is <= kPowerLawFitMaxSize
// (the bin [64, 127], centre 90.2, is one) and whose F > 0.
struct PowerLawFit {
  double tau = 0, tau_err = 0, c = 0;
  int points = 0;
  bool ok = false;      // at least two points
  bool has_err = false; // at least three points: tau_err is the standard error of the slope
};
PowerLawFit fit_power_law(const std::vector<double>& sizes, const std::vector<double>& f);

// Weights for an area-weighted average over impact parameters x = b/R,
// (1 / (pi R^2)) integral 2 pi b F(b) db, by the trapezoid rule on 2x over the
// sampled x (sorted ascending), normalised to sum 1. One value gets weight 1.
std::vector<double> area_weights(const std::vector<double>& x);

}  // namespace dustsim
