#include "sweep/report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <numeric>
#include <tuple>

#include "contact/derived_constants.hpp"
#include "core/error.hpp"
#include "core/material.hpp"
#include "experiments/two_grain.hpp"
#include "io/atomic_file.hpp"
#include "io/config.hpp"
#include "io/config_keys.hpp"
#include "io/json_report.hpp"
#include "sweep/fragment_statistics.hpp"
#include "sweep/study_results.hpp"

namespace dustsim {

namespace fs = std::filesystem;

namespace {

using Point = std::tuple<std::size_t, double, double>;  // (n, v, b)
using Groups = std::map<Point, std::vector<const StudyRun*>>;
using BValues = std::map<std::pair<std::size_t, double>, std::vector<double>>;  // (n, v) -> b ascending

// The reading of the reference (reference_reading) of the material a run's
// results.json records in its configuration (every collision job records it
// whole); "" where it records none.
std::string run_reading(const nlohmann::json& result) {
  const auto config = result.find("config");
  if (config == result.end() || !config->contains("material")) return "";
  // Each recorded [material] number through the key table's setter (a key a
  // run did not record keeps its default).
  const nlohmann::json& recorded = config->at("material");
  Config c;
  for (const ConfigKey& k : config_keys())
    if (k.section() == "material" && k.kind == KeyKind::real && recorded.contains(k.name()))
      k.set(c, recorded.at(k.name()).get<double>());
  return reference_reading(c.material);
}

// A filling-factor reading of results.json's "filling_factor_readings" as a
// CSV cell ("" for runs made before it was recorded).
std::string reading_cell(const nlohmann::json& result, const char* key) {
  const auto it = result.find("filling_factor_readings");
  if (it == result.end() || !it->contains(key)) return "";
  return fmt::format("{:.6g}", it->at(key).get<double>());
}

std::string runs_csv(const std::vector<StudyRun>& runs) {
  std::string text =
      "job,n,v,b,seed,rotation_seed,cluster_radius,impact_offset,n1,n2,n_s,x,outcome,filling_factor,fragment_count,"
      "material_reading,filling_factor_significant,filling_factor_all\n";
  for (const StudyRun& r : runs)
    text += fmt::format("{},{},{:g},{:g},{},{},{:.6g},{:.6g},{},{},{:.6g},{:.6g},{},{:.6g},{},{},{},{}\n", r.job, r.n,
                        r.v, r.b, r.seed, r.rotation_seed, r.result.value("cluster_radius", 0.0),
                        r.result.value("impact_offset", 0.0), r.result["n1"].get<std::size_t>(),
                        r.result["n2"].get<std::size_t>(), r.result["n_s"].get<double>(), r.result["x"].get<double>(),
                        r.result["outcome"].get<std::string>(), r.result["filling_factor"].get<double>(),
                        r.result["fragment_count"].get<std::size_t>(), run_reading(r.result),
                        reading_cell(r.result, "significant_fragments"), reading_cell(r.result, "all_grains"));
  return text;
}

// Statistics over the seeds of one (n, v, b).
struct PointStats {
  std::size_t runs;
  double n_s, n_s_sem, x, x_sem, phi, phi_sem, sticking_fraction;
};

std::map<Point, PointStats> point_statistics(const Groups& groups) {
  std::map<Point, PointStats> stats;
  for (const auto& [p, g] : groups) {
    std::vector<double> ns, x, phi;
    double sticking = 0;
    for (const StudyRun* r : g) {
      ns.push_back(r->result["n_s"].get<double>());
      x.push_back(r->result["x"].get<double>());
      phi.push_back(r->result["filling_factor"].get<double>());
      sticking += r->result["outcome"] == "sticking";
    }
    stats[p] = {g.size(), mean(ns), sem(ns), mean(x), sem(x), mean(phi), sem(phi),
                sticking / static_cast<double>(g.size())};
  }
  return stats;
}

std::string by_vb_csv(const std::map<Point, PointStats>& stats) {
  std::string text = "n,v,b,runs,n_s_mean,n_s_sem,x_mean,x_sem,filling_factor_mean,filling_factor_sem,sticking_fraction\n";
  for (const auto& [p, st] : stats)
    text += fmt::format("{},{:g},{:g},{},{:.6g},{:.3g},{:.6g},{:.3g},{:.6g},{:.3g},{:.6g}\n", std::get<0>(p),
                        std::get<1>(p), std::get<2>(p), st.runs, st.n_s, st.n_s_sem, st.x, st.x_sem, st.phi,
                        st.phi_sem, st.sticking_fraction);
  return text;
}

// The filling factor averaged over b with area weights, per (n, v).
std::string filling_bavg_csv(const BValues& b_values, const std::map<Point, PointStats>& stats) {
  std::string text = "n,v,filling_factor_mean,filling_factor_sem\n";
  for (const auto& [nv, bs] : b_values) {
    const std::vector<double> w = area_weights(bs);
    double m = 0, var = 0;
    for (std::size_t k = 0; k < bs.size(); ++k) {
      const PointStats& st = stats.at({nv.first, nv.second, bs[k]});
      m += w[k] * st.phi;
      var += w[k] * w[k] * st.phi_sem * st.phi_sem;
    }
    text += fmt::format("{},{:g},{:.6g},{:.3g}\n", nv.first, nv.second, m, std::sqrt(var));
  }
  return text;
}

// fragments.csv and tau.csv: F(s) per (n, v, b) and averaged over b, F(1) = 1,
// with power-law fits; v over the report's unit v_unit. tau_runs.csv: the
// same fit of each run's own F(s), and tau.csv's seed columns the mean and
// sample standard deviation over seeds of those fits (per b, not for "avg").
// tau.csv's and tau_runs.csv's last columns: the literal reading's fit
// (number_per_size: the fragments of each size n = 1..100, no bins, F(1) = 1,
// sizes without fragments left out; docs/sweeps.md).
struct FragmentTables {
  std::string fragments = "n,v,b,bin_low,bin_high,size_centre,F,F_err\n";
  std::string tau =
      "n,v,b,v_over_vfrag,tau,tau_err,C,points,seed_fits,tau_seed_mean,tau_seed_sd,"
      "tau_literal,tau_literal_err,literal_points\n";
  std::string tau_runs = "job,n,v,b,seed,tau,tau_err,points,tau_literal,tau_literal_err,literal_points\n";
};

// The divisor that makes F = 1 in the size-1 bin; 1 for a distribution
// without single grains, which stays per unit size (docs/sweeps.md).
double single_grain_norm(const std::vector<double>& f) { return f[0] > 0 ? f[0] : 1.0; }

// F(s) divided by single_grain_norm.
std::vector<double> normalised_to_single_grains(const std::vector<double>& f) {
  const double norm = single_grain_norm(f);
  std::vector<double> fn(f.size());
  for (std::size_t k = 0; k < f.size(); ++k) fn[k] = f[k] / norm;
  return fn;
}

// A fit's tau, its error and its point count as CSV cells ("" where it has none).
std::string fit_cells(const PowerLawFit& fit) {
  return fmt::format("{},{},{}", fit.ok ? fmt::format("{:.6g}", fit.tau) : "",
                     fit.has_err ? fmt::format("{:.3g}", fit.tau_err) : "", fit.points);
}

// One distribution of a point or of a run, in both readings: log2 bins per
// unit size (F, with its standard error over seeds), and per size (literal).
struct Distribution {
  std::vector<double> f, err, literal;
};

// The distribution of one run: the log2 bins, and the literal reading.
Distribution run_distribution(const nlohmann::json& fragment_sizes, const SizeBins& bins) {
  return {number_per_unit_size(fragment_sizes, bins), {}, number_per_size(fragment_sizes)};
}

// Adds w x `d` to `sum` (errors in quadrature: sum.err holds variances until finished).
void accumulate(Distribution& sum, const Distribution& d, double w) {
  if (sum.f.empty()) sum = {std::vector<double>(d.f.size(), 0.0), std::vector<double>(d.f.size(), 0.0),
                            std::vector<double>(d.literal.size(), 0.0)};
  for (std::size_t k = 0; k < d.f.size(); ++k) {
    sum.f[k] += w * d.f[k];
    sum.err[k] += w * w * d.err[k] * d.err[k];
  }
  for (std::size_t k = 0; k < d.literal.size(); ++k) sum.literal[k] += w * d.literal[k];
}

// The seeds' mean distribution of one point, with the standard error of each bin.
Distribution point_distribution(const std::vector<Distribution>& runs) {
  Distribution out;
  if (runs.empty()) return out;
  const std::size_t bins = runs[0].f.size(), sizes = runs[0].literal.size();
  out.f.resize(bins);
  out.err.resize(bins);
  out.literal.assign(sizes, 0.0);
  for (std::size_t k = 0; k < bins; ++k) {
    std::vector<double> per_run;
    for (const Distribution& r : runs) per_run.push_back(r.f[k]);
    out.f[k] = mean(per_run);
    out.err[k] = sem(per_run);
  }
  for (const Distribution& r : runs)
    for (std::size_t k = 0; k < sizes; ++k) out.literal[k] += r.literal[k] / static_cast<double>(runs.size());
  return out;
}

FragmentTables fragment_tables(const Groups& groups, const BValues& b_values, std::size_t max_size, double v_unit) {
  FragmentTables out;
  const SizeBins bins(max_size);
  const std::vector<double> centres = bins.centres(), sizes = literal_sizes();
  auto emit = [&](std::size_t n, double v, const std::string& b, const Distribution& d,
                  const std::vector<double>& seed_taus) {
    const double norm = single_grain_norm(d.f);  // F_err scales with F
    const std::vector<double> fn = normalised_to_single_grains(d.f);
    for (std::size_t k = 0; k < d.f.size(); ++k)
      out.fragments += fmt::format("{},{:g},{},{},{},{:.6g},{:.6g},{:.3g}\n", n, v, b, bins.low[k], bins.high[k],
                                   centres[k], fn[k], d.err[k] / norm);
    const PowerLawFit fit = fit_power_law(centres, fn);
    const PowerLawFit literal = fit_power_law(sizes, normalised_to_single_grains(d.literal));
    out.tau += fmt::format("{},{:g},{},{:.6g},{},{},{},{},{},{},{},{}\n", n, v, b, v / v_unit,
                           fit.ok ? fmt::format("{:.6g}", fit.tau) : "",
                           fit.has_err ? fmt::format("{:.3g}", fit.tau_err) : "",
                           fit.ok ? fmt::format("{:.6g}", fit.c) : "", fit.points, seed_taus.size(),
                           seed_taus.empty() ? "" : fmt::format("{:.6g}", mean(seed_taus)),
                           seed_taus.size() < 2 ? "" : fmt::format("{:.3g}", sample_stdev(seed_taus)),
                           fit_cells(literal));
  };
  for (const auto& [nv, bs] : b_values) {
    const std::vector<double> w = area_weights(bs);
    Distribution avg;
    for (std::size_t kb = 0; kb < bs.size(); ++kb) {
      std::vector<Distribution> runs;
      std::vector<double> seed_taus;  // each run's own fit, where it has one
      for (const StudyRun* r : groups.at({nv.first, nv.second, bs[kb]})) {
        runs.push_back(run_distribution(r->result["fragment_sizes"], bins));
        const PowerLawFit own = fit_power_law(centres, normalised_to_single_grains(runs.back().f));
        const PowerLawFit own_literal = fit_power_law(sizes, normalised_to_single_grains(runs.back().literal));
        if (own.ok) seed_taus.push_back(own.tau);
        out.tau_runs += fmt::format("{},{},{:g},{:g},{},{},{}\n", r->job, r->n, r->v, r->b, r->seed, fit_cells(own),
                                    fit_cells(own_literal));
      }
      const Distribution point = point_distribution(runs);
      accumulate(avg, point, w[kb]);
      emit(nv.first, nv.second, fmt::format("{:g}", bs[kb]), point, seed_taus);
    }
    for (double& v : avg.err) v = std::sqrt(v);
    emit(nv.first, nv.second, "avg", avg, {});
  }
  return out;
}

// The constants of the study's law and the Dominik & Tielens (1997) energies
// per cluster size: 5 E_roll, n_c E_roll and 10 n_c E_break, with the speeds at
// which E = (m_cluster / 4) v^2 reaches them.
nlohmann::json constants_json(const std::vector<StudyRun>& runs, const Material& material,
                              const FragmentationVelocity& dimer, double v_unit) {
  const DerivedConstants d = derive(material);
  nlohmann::json constants = {{"v_frag", v_unit},
                              {"v_frag_source", v_unit == dimer.relative
                                                    ? "the measured relative v_frag of the dimer (report.v_frag = 0)"
                                                    : "report.v_frag"},
                              {"v_frag_reference", kReferenceVfrag},
                              {"material_reading", reading_json(material)},
                              {"v_frag_dimer_relative", dimer.relative},
                              {"v_frag_dimer_per_grain", dimer.per_grain},
                              {"e_break", dimer.break_energy},
                              {"grain_mass", d.grain_mass},
                              {"rolling_energy", d.rolling_energy},
                              {"v_frag_definition", kFragmentationVelocityDefinition}};
  // K in E_break = K gamma^(5/3) R_red^(4/3) / M^(2/3).
  constants["dominik_tielens_k"] = dimer.break_energy * std::pow(d.reduced_modulus, 2.0 / 3.0) /
                                   (std::pow(material.surface_energy, 5.0 / 3.0) * std::pow(d.reduced_radius, 4.0 / 3.0));
  std::map<std::size_t, std::vector<double>> contacts, phi0;
  for (const StudyRun& r : runs) {
    double nc = 0;
    for (const auto& c : r.result["clusters"]) {
      nc += c["contacts"].get<double>();
      phi0[r.n].push_back(c["filling_factor"].get<double>());
    }
    contacts[r.n].push_back(nc);
  }
  nlohmann::json by_size = nlohmann::json::array();
  for (const auto& [n, nc_list] : contacts) {
    const double nc = mean(nc_list);
    const double m_cluster = static_cast<double>(n) * d.grain_mass;
    const auto speed_for = [&](double e) { return std::sqrt(4.0 * e / m_cluster); };  // E = (m_cluster / 4) v^2
    by_size.push_back({{"n", n},
                       {"contacts", nc},
                       {"v_sound", sound_speed(material, nc)},
                       {"initial_filling_factor", mean(phi0[n])},
                       {"e_restructure", 5.0 * d.rolling_energy},
                       {"e_max_compaction", nc * d.rolling_energy},
                       {"e_disruption", 10.0 * nc * dimer.break_energy},
                       {"v_restructure", speed_for(5.0 * d.rolling_energy)},
                       {"v_max_compaction", speed_for(nc * d.rolling_energy)},
                       {"v_disruption", speed_for(10.0 * nc * dimer.break_energy)}});
  }
  constants["by_size"] = by_size;
  constants["v_sound"] = by_size.empty() ? nlohmann::json(sound_speed(material, 1e9)) : by_size.back()["v_sound"];
  if (!by_size.empty()) constants["initial_filling_factor"] = by_size.back()["initial_filling_factor"];
  return constants;
}

std::string summary_md(const std::string& title, std::size_t finished, std::size_t jobs,
                       const nlohmann::json& constants, const std::map<Point, PointStats>& stats) {
  std::string md = fmt::format("# Study {}\n\n{} of {} jobs finished.\n\n", title, finished, jobs);
  if (constants["material_reading"].is_string())
    md += fmt::format("Material: the reference study's silica {} (docs/model.md, \"The reference as run\").\n\n",
                      constants["material_reading"].get<std::string>());
  md += fmt::format("Velocities in units of v_frag = {:.4g} m/s ({}; the reference's unit: {:g} m/s). "
                    "This law's dimer break-up speed: {:.4g} m/s relative, {:.4g} m/s per grain "
                    "(E_break = {:.4g} J); Dominik & Tielens K = {:.4g}\n\n",
                    constants["v_frag"].get<double>(), constants["v_frag_source"].get<std::string>(),
                    kReferenceVfrag, constants["v_frag_dimer_relative"].get<double>(),
                    constants["v_frag_dimer_per_grain"].get<double>(), constants["e_break"].get<double>(),
                    constants["dominik_tielens_k"].get<double>());
  md += "| N | contacts n_c | v_sound (m/s) | initial phi | v at 5 E_roll | v at n_c E_roll | v at 10 n_c E_break |\n"
        "|---|---|---|---|---|---|---|\n";
  for (const auto& s : constants["by_size"])
    md += fmt::format("| {} | {:.0f} | {:.4g} | {:.4f} | {:.3g} | {:.3g} | {:.3g} |\n", s["n"].get<std::size_t>(),
                      s["contacts"].get<double>(), s["v_sound"].get<double>(), s["initial_filling_factor"].get<double>(),
                      s["v_restructure"].get<double>(), s["v_max_compaction"].get<double>(), s["v_disruption"].get<double>());
  md += "\n| N | v (m/s) | b/R | runs | N_s | X | filling factor | sticking |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& [p, st] : stats)
    md += fmt::format("| {} | {:g} | {:g} | {} | {:.3f} +- {:.3f} | {:.3f} +- {:.3f} | {:.4f} +- {:.4f} | {:.0f} % |\n",
                      std::get<0>(p), std::get<1>(p), std::get<2>(p), st.runs, st.n_s, st.n_s_sem, st.x, st.x_sem,
                      st.phi, st.phi_sem, 100.0 * st.sticking_fraction);
  md += "\nErrors are standard errors of the mean over seeds (random cluster pairs and rotations).\n"
        "Tables: runs.csv, by_vb.csv, filling_bavg.csv, fragments.csv, tau.csv, tau_runs.csv, constants.json.\n";
  return md;
}

// Every table of one set of runs that share their settings (`base`) into `out`.
void write_tables(const std::vector<StudyRun>& runs, const Config& base, const FragmentationVelocity& dimer,
                  const fs::path& out, const std::string& title, std::size_t jobs) {
  fs::create_directories(out);
  const auto path = [&](const char* name) { return (out / name).string(); };
  const double v_unit = base.report.v_frag > 0 ? base.report.v_frag : dimer.relative;

  Groups groups;
  std::size_t max_size = 1;
  for (const StudyRun& r : runs) {
    groups[{r.n, r.v, r.b}].push_back(&r);
    max_size = std::max(max_size, 2 * r.n);
  }
  BValues b_values;
  for (const auto& [p, g] : groups) b_values[{std::get<0>(p), std::get<1>(p)}].push_back(std::get<2>(p));
  const std::map<Point, PointStats> stats = point_statistics(groups);
  const FragmentTables fragments = fragment_tables(groups, b_values, max_size, v_unit);
  const nlohmann::json constants = constants_json(runs, base.material, dimer, v_unit);

  write_text_atomically(path("runs.csv"), runs_csv(runs));
  write_text_atomically(path("by_vb.csv"), by_vb_csv(stats));
  write_text_atomically(path("filling_bavg.csv"), filling_bavg_csv(b_values, stats));
  write_text_atomically(path("fragments.csv"), fragments.fragments);
  write_text_atomically(path("tau.csv"), fragments.tau);
  write_text_atomically(path("tau_runs.csv"), fragments.tau_runs);
  write_text_atomically(path("constants.json"), constants.dump(2) + "\n");
  write_text_atomically(path("summary.md"), summary_md(title, runs.size(), jobs, constants, stats));
}

}  // namespace

ReportSummary write_report(const StudyResults& study, const std::string& study_dir,
                           const std::function<FragmentationVelocity(const Config&)>& dimer_of) {
  ReportSummary summary{study.jobs, study.runs.size(), (fs::path(study_dir) / "report").string(), {}};
  const fs::path out(summary.report_dir);
  const std::string name = study.manifest.value("name", std::string("?"));
  if (study.variants.size() <= 1) {
    const Config& base = study.variants.empty() ? study.base : study.variants.front().base;
    write_tables(study.runs, base, dimer_of(base), out, name, study.jobs);
    summary.table_dirs.push_back(summary.report_dir);
    return summary;
  }
  // Runs of different variants are not seeds of one point: a report each.
  std::string md = fmt::format(
      "# Study {}\n\n{} of {} jobs finished, in {} variants (the keys the study varies besides v, b, n and the "
      "seed); each has its report of its own runs:\n\n| variant | jobs finished | report |\n|---|---|---|\n",
      name, study.runs.size(), study.jobs, study.variants.size());
  for (const StudyVariant& v : study.variants) {
    std::vector<StudyRun> runs;
    for (const StudyRun& r : study.runs)
      if (r.variant == v.label) runs.push_back(r);
    write_tables(runs, v.base, dimer_of(v.base), out / v.slug, name + " (" + v.label + ")", v.jobs);
    summary.table_dirs.push_back((out / v.slug).string());
    md += fmt::format("| {} | {} of {} | [{}/summary.md]({}/summary.md) |\n", v.label, runs.size(), v.jobs, v.slug,
                      v.slug);
  }
  fs::create_directories(out);
  write_text_atomically((out / "summary.md").string(), md);
  return summary;
}

}  // namespace dustsim
