#pragma once
// A collision's run folder knows what it holds: a new run does not start over
// another run's files (results.json, config.toml, checkpoint.bin, ...), which
// it would overwrite in part and leave in part, so that a later --resume mixed
// the two. Such a folder is refused unless the caller asks to go on with it
// (--resume) or to remove that run's files first (--overwrite).
#include <string>
#include <vector>

namespace dustsim {

// Whether `name` (a file name, no folder) is one a collision run writes: its
// results, logs, states, checkpoint, snapshots and pictures, a sweep job's
// error.txt, and the temporary files of an interrupted atomic write.
bool is_run_file(const std::string& name);

// The run files directly in `dir`, sorted (none if it does not exist).
std::vector<std::string> run_files_in(const std::string& dir);

// Makes `dir` ready for a new run: throws InputError (key `key`, e.g. "--out")
// if it is not a folder, or if it holds another run's files and `overwrite` is
// false; with `overwrite`, removes those files (and only those). Creates the
// folder if it does not exist.
void prepare_new_run_folder(const std::string& dir, bool overwrite, const std::string& key = "--out");

}  // namespace dustsim
