#pragma once
// A study folder read back: its manifest, the shared configuration and every
// finished job's results (docs/sweeps.md, "Folder"). The report and the
// outcome tables read studies through this.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/config.hpp"

namespace dustsim {

struct StudyRun {
  std::string job;
  // The job's varied keys besides v, b, n and the seed, "key=value, ..." in
  // key order ("" for a study that varies those alone): runs of different
  // variants (another contact law, another material value) are not seeds of
  // one point.
  std::string variant;
  std::size_t n = 0;                  // grains per cluster
  double v = 0.0, b = 0.0;            // speed [m/s], impact parameter b/R
  std::uint64_t seed = 0, rotation_seed = 0;
  nlohmann::json result;              // its results.json
};

// One variant of a study: its label (StudyRun::variant), a folder name made
// of it, and the settings its jobs share (the study's with the variant's keys).
struct StudyVariant {
  std::string label;
  std::string slug;                   // e.g. "rolling-yield-distance-8e-10_contact-jkr-dt" (unique)
  Config base;
  std::size_t jobs = 0;               // in the manifest
};

// A job's results.json that is there but cannot be used: unreadable, not
// JSON, or without what a collision's results hold.
struct DamagedRun {
  std::string job;
  std::string path;  // relative to the study folder: jobs/<id>/results.json
  std::string why;
};

struct StudyResults {
  nlohmann::json manifest;
  std::size_t jobs = 0;               // in the manifest
  std::vector<StudyRun> runs;         // those with results, in manifest order
  Config base;                        // the settings every job shares
  std::vector<StudyVariant> variants; // in the manifest's order (one, label "", if nothing else varies)
  std::vector<DamagedRun> damaged;    // results.json files there but unusable, in manifest order
};

// Why the results.json at `path` is not a finished collision's results: ""
// if it is (then `out`, if given, holds it); "absent" if there is none.
std::string run_results_problem(const std::string& path, nlohmann::json* out = nullptr);

// Throws InputError naming every damaged results.json of `study` (found by
// load_study_results) unless `skip`: the report and the outcome table would
// silently leave those jobs out.
void check_damaged(const StudyResults& study, const std::string& study_dir, bool skip);

// Throws InputError if STUDY has no readable manifest.json. Damaged
// results.json files are listed, not read (StudyResults::damaged).
StudyResults load_study_results(const std::string& study_dir);

}  // namespace dustsim
