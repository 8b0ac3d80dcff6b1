#pragma once
// Aggregation of a study folder into tables (CSV), constants (JSON) and a
// Markdown summary in STUDY/report/ (docs/sweeps.md):
//   runs.csv          one row per finished job
//   by_vb.csv         means and standard errors over seeds per (n, v, b)
//   filling_bavg.csv  filling factor averaged over b, weighted by area (2 b db)
//   fragments.csv     fragment size distributions F(s) in log2 bins, F(1) = 1,
//                     per (n, v, b) and area-averaged over b ("avg")
//   tau.csv           power-law fits F(s) = C s^-tau over the bins centred at
//                     s <= 100 (the bin [64, 127] is one)
//                     (sweep/fragment_statistics.hpp: bins, fit, area weights)
//   constants.json    v_frag, v_sound, the Dominik & Tielens (1997) energies and K
//   summary.md        the above as Markdown
// A study whose jobs vary other keys besides v, b, n and the seed (another
// contact law, a material value: StudyVariant) gets these tables for each
// variant in STUDY/report/<variant>/, and STUDY/report/summary.md lists them.
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "experiments/two_grain.hpp"
#include "sweep/study_results.hpp"

namespace dustsim {

struct ReportSummary {
  std::size_t jobs = 0;      // in the manifest
  std::size_t finished = 0;  // with results
  std::string report_dir;
  std::vector<std::string> table_dirs;  // the folders with tables: report_dir, or one per variant
};

// Writes STUDY/report/ for the study's results: velocities in units of the
// study's report.v_frag, beside dimer_of(settings), the measured break-up of
// the law (of each variant's settings).
ReportSummary write_report(const StudyResults& study, const std::string& study_dir,
                           const std::function<FragmentationVelocity(const Config&)>& dimer_of);

}  // namespace dustsim
