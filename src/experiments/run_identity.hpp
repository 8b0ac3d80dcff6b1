#pragma once
// What a checkpoint must agree with to be continued: the settings that
// determine a run's trajectory, its initial state and the version of the law's
// arithmetic and of the checkpoint's contents. A checkpoint records them
// ("trajectory" in its metadata); --resume compares them with the run folder's
// config.toml (and any --set given with it) and its initial.grains, and
// refuses, naming what differs, when they disagree.
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/config.hpp"

namespace dustsim {

// The version of what a checkpoint's trajectory means: raised when the law's
// arithmetic or the checkpoint's contents change, so that a checkpoint is
// never continued under other rules. Not the code version: a study resumes
// across commits that leave both as they are.
inline constexpr int kTrajectoryVersion = 1;

// Whether a configuration key (a full key) determines the trajectory: every
// key but the output section (what is written, and how often: the checkpoint
// cadence among it), engine.threads (a run may go on at another count: the
// same count gives the same bits, another agrees to round-off,
// docs/robustness.md), collision.duration (a run may be extended) and the
// report section (how a study presents its results). output.energy_by_mechanism
// is in: the checkpoint carries the booked losses only when it was on.
bool determines_trajectory(const std::string& key);

// Every key that determines the trajectory, with its value as TOML text.
std::map<std::string, std::string> trajectory_keys(const Config& c);

// The record a checkpoint carries: {"version", "keys", "digest" (FNV-1a of
// the version and the keys, hex), "initial_grains" (FNV-1a of the run's
// initial.grains, hex; "" if unknown)}.
nlohmann::json trajectory_record(const Config& c, const std::string& initial_grains_digest);

// FNV-1a of a file's bytes as 16 hex digits; "" if it cannot be read.
std::string file_digest(const std::string& path);

// The trajectory keys whose values differ between `config` and a recorded
// record, each as "key = <config's> (<config_source>), <recorded> (<record_source>)".
// A key the record lacks (added after it was written) differs only if
// `config` gives it a value other than its default.
std::vector<std::string> trajectory_differences(const nlohmann::json& record, const Config& config,
                                                const std::string& config_source, const std::string& record_source);

// The same between two configurations.
std::vector<std::string> trajectory_differences(const Config& a, const Config& b, const std::string& a_source,
                                                const std::string& b_source);

}  // namespace dustsim
