#include "sweep/fragment_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>

namespace dustsim {

double mean(const std::vector<double>& x) {
  if (x.empty()) return 0.0;
  return std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
}

double sample_stdev(const std::vector<double>& x) {
  if (x.size() < 2) return 0.0;
  const double m = mean(x);
  double s = 0;
  for (double v : x) s += (v - m) * (v - m);
  return std::sqrt(s / static_cast<double>(x.size() - 1));
}

double sem(const std::vector<double>& x) {
  if (x.size() < 2) return 0.0;
  return sample_stdev(x) / std::sqrt(static_cast<double>(x.size()));
}

SizeBins::SizeBins(std::size_t max_size) {
  for (std::size_t lo = 1; lo <= std::max<std::size_t>(max_size, 1); lo *= 2) {
    low.push_back(lo);
    high.push_back(2 * lo - 1);
  }
}

std::size_t SizeBins::of(std::size_t size) const {
  const auto k = static_cast<std::size_t>(std::floor(std::log2(static_cast<double>(size))));
  return std::min(k, count() - 1);
}

double SizeBins::centre(std::size_t k) const {
  return std::sqrt(static_cast<double>(low[k]) * static_cast<double>(high[k]));
}

double SizeBins::width(std::size_t k) const { return static_cast<double>(high[k] - low[k] + 1); }

std::vector<double> SizeBins::centres() const {
  std::vector<double> c(count());
  for (std::size_t k = 0; k < c.size(); ++k) c[k] = centre(k);
  return c;
}

std::vector<double> number_per_unit_size(const nlohmann::json& fragment_sizes, const SizeBins& bins) {
  std::vector<double> h(bins.count(), 0.0);
  for (const auto& s : fragment_sizes) {
    const auto size = s.get<std::size_t>();
    if (size >= 1) h[bins.of(size)] += 1.0;
  }
  for (std::size_t k = 0; k < h.size(); ++k) h[k] /= bins.width(k);
  return h;
}

std::vector<double> number_per_size(const nlohmann::json& fragment_sizes) {
  const auto largest = static_cast<std::size_t>(kPowerLawFitMaxSize);
  std::vector<double> h(largest, 0.0);
  for (const auto& s : fragment_sizes) {
    const auto size = s.get<std::size_t>();
    if (size >= 1 && size <= largest) h[size - 1] += 1.0;
  }
  return h;
}

std::vector<double> literal_sizes() {
  std::vector<double> n(static_cast<std::size_t>(kPowerLawFitMaxSize));
  for (std::size_t k = 0; k < n.size(); ++k) n[k] = static_cast<double>(k + 1);
  return n;
}

std::vector<double> mass_fraction_per_bin(const nlohmann::json& fragment_sizes, std::size_t total_grains,
                                          const SizeBins& bins, std::size_t without_largest) {
  std::vector<double> m(bins.count(), 0.0);
  if (total_grains == 0) return m;
  std::vector<std::size_t> sizes;
  for (const auto& s : fragment_sizes) sizes.push_back(s.get<std::size_t>());
  std::sort(sizes.begin(), sizes.end(), std::greater<>());
  // Sums of whole grain counts: exact in any order.
  for (std::size_t k = std::min(without_largest, sizes.size()); k < sizes.size(); ++k)
    if (sizes[k] >= 1) m[bins.of(sizes[k])] += static_cast<double>(sizes[k]);
  for (double& v : m) v /= static_cast<double>(total_grains);
  return m;
}

PowerLawFit fit_power_law(const std::vector<double>& sizes, const std::vector<double>& f) {
  std::vector<double> x, y;
  for (std::size_t i = 0; i < sizes.size(); ++i)
    if (sizes[i] <= kPowerLawFitMaxSize && f[i] > 0.0) {
      x.push_back(std::log(sizes[i]));
      y.push_back(std::log(f[i]));
    }
  PowerLawFit fit;
  fit.points = static_cast<int>(x.size());
  if (x.size() < 2) return fit;
  const double n = static_cast<double>(x.size());
  const double mx = mean(x), my = mean(y);
  double sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxx += (x[i] - mx) * (x[i] - mx);
    sxy += (x[i] - mx) * (y[i] - my);
  }
  if (sxx <= 0) return fit;
  const double slope = sxy / sxx;
  fit.tau = -slope;
  fit.c = std::exp(my - slope * mx);
  fit.ok = true;
  if (x.size() >= 3) {
    double ssr = 0;
    for (std::size_t i = 0; i < x.size(); ++i) ssr += std::pow(y[i] - (my + slope * (x[i] - mx)), 2);
    fit.tau_err = std::sqrt(ssr / (n - 2.0) / sxx);  // standard error of the slope
    fit.has_err = true;
  }
  return fit;
}

std::vector<double> area_weights(const std::vector<double>& x) {
  std::vector<double> w(x.size(), 0.0);
  if (x.size() == 1) return {1.0};
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double left = i > 0 ? x[i] - x[i - 1] : 0.0, right = i + 1 < x.size() ? x[i + 1] - x[i] : 0.0;
    w[i] = 2.0 * x[i] * 0.5 * (left + right);
  }
  const double sum = std::accumulate(w.begin(), w.end(), 0.0);
  if (sum > 0)
    for (double& v : w) v /= sum;
  return w;
}

}  // namespace dustsim
