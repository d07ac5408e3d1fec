// run_directory.h: who may write into a run or study directory (docs/outputs.md "Run directory",
// docs/reliability.md "Run directories: overwrite and concurrency").
//
// - A lock: DIR/.rheodem.lock, held with flock() for the whole run (or study). A second process
//   on the same directory is refused (InputError, exit 2) with the holder's pid, which the lock
//   file holds. Shared mode is for the shards of one study (they run at once on one directory);
//   an exclusive holder excludes them and they exclude it.
// - A new run goes only into a missing or empty directory (the lock file aside). `--overwrite`
//   first removes the files an earlier run wrote, and only those: the directory must hold a
//   manifest.json written by rheodem, and only the names rheodem's runs write are removed
//   (kRunFileNames, traverse_NN.csv with its sidecar traverse_NN.json, NAME.pvd with its vtk/NAME_NNNNNN.vtp frames, their .tmp
//   and .tmp.PID temporaries); anything else stays and is named. A directory without a rheodem
//   manifest that holds one of those names is refused even with --overwrite (it is not ours).
#pragma once

#include <string>
#include <vector>

namespace rheo {

inline constexpr const char* kLockFileName = ".rheodem.lock";

class DirectoryLock {
public:
    enum class Mode { exclusive, shared };
    DirectoryLock() = default;
    // Creates DIR/.rheodem.lock if needed and takes the lock without waiting. InputError naming
    // the directory and the holder's pid when another process holds it; `what` names the
    // directory's kind in the message ("run directory", "study directory"); `file` the lock
    // file's name in DIR.
    DirectoryLock(const std::string& dir, Mode mode, const std::string& what,
                  const std::string& file = kLockFileName);
    DirectoryLock(DirectoryLock&& o) noexcept : fd_(o.fd_) { o.fd_ = -1; }
    DirectoryLock& operator=(DirectoryLock&& o) noexcept;
    DirectoryLock(const DirectoryLock&) = delete;
    DirectoryLock& operator=(const DirectoryLock&) = delete;
    ~DirectoryLock();
    bool held() const { return fd_ >= 0; }

private:
    int fd_ = -1;
};

// The entries of `dir` (relative names, recursively; the lock file left out); empty when the
// directory does not exist.
std::vector<std::string> directory_entries(const std::string& dir);

// Whether `rel` (a path relative to a run directory) is a name rheodem's runs write.
bool is_run_output(const std::string& rel, const std::vector<std::string>& all_entries);

// Whether DIR/manifest.json is a manifest written by rheodem (JSON with "software": "rheodem",
// or "program": "rheodem" as runs before session 14 wrote it).
bool is_rheodem_run_directory(const std::string& dir);

// Checks that a new run may be written into `dir`: missing, empty, or with `overwrite` a rheodem
// run directory (or one that holds none of rheodem's names). `inputs` (the case file, the bed)
// must not be among the files an overwrite removes. InputError otherwise, saying what to do.
void check_new_run_directory(const std::string& dir, bool overwrite, const std::vector<std::string>& inputs);

// Removes the earlier run's files from `dir` (is_run_output) and empty vtk/; returns the entries
// it left (not rheodem's). Throws IoError when a file cannot be removed.
std::vector<std::string> clear_run_directory(const std::string& dir);

// "a, b, c and 4 more".
std::string name_list(const std::vector<std::string>& names, std::size_t show = 5);

}  // namespace rheo
