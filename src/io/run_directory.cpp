// run_directory.cpp: see run_directory.h.
#include "io/run_directory.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <filesystem>
#include <fstream>
#include <regex>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "core/error.h"

namespace rheo {

namespace fs = std::filesystem;

namespace {

// Files of a run directory with a fixed name (docs/outputs.md).
const char* const kRunFileNames[] = {
    "manifest.json", "summary.json", "series.csv", "checkpoint.ckpt", "checkpoint.json",
    "failure_snapshot.vtp", "failure_state.ckpt", "particles.pvd", "clumps.pvd", "bed_settled.csv",
    "bed_settled.json", "bed_split.csv", "bed_split.json", "compressibility.csv", "shear_cell.csv",
    "shear_trace.csv", "wall_friction.csv", "wall_friction_trace.csv"};

// "<name>.tmp" (AtomicOutput, checkpoints) or "<name>.tmp.<pid>" (write_file_atomic) -> "<name>".
std::string without_temp_suffix(const std::string& rel) {
    static const std::regex tmp(R"((.*)\.tmp(\.[0-9]+)?)");
    std::smatch m;
    return std::regex_match(rel, m, tmp) ? m[1].str() : rel;
}

std::string pid_of_holder(int fd) {
    char buf[64] = {};
    const ssize_t k = ::pread(fd, buf, sizeof buf - 1, 0);
    std::string s = k > 0 ? std::string(buf, static_cast<std::size_t>(k)) : std::string();
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    return s.empty() ? "unknown" : s;
}

}  // namespace

DirectoryLock::DirectoryLock(const std::string& dir, Mode mode, const std::string& what,
                             const std::string& file) {
    const std::string path = (fs::path(dir) / file).string();
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw write_error(path, errno, "cannot create the lock file");
    if (::flock(fd_, (mode == Mode::exclusive ? LOCK_EX : LOCK_SH) | LOCK_NB) != 0) {
        const int err = errno;
        const std::string pid = pid_of_holder(fd_);
        ::close(fd_);
        fd_ = -1;
        if (err != EWOULDBLOCK) throw write_error(path, err, "cannot lock");
        throw InputError(fmt::format(
            "{}: the {} is in use by another rheodem process (pid {}, lock {}); wait for it to end "
            "or stop it, or choose another directory", dir, what, pid, path));
    }
    const std::string pid = std::to_string(static_cast<long>(::getpid())) + "\n";
    if (mode == Mode::exclusive && ::ftruncate(fd_, 0) != 0) return;  // the pid is a courtesy
    if (::pwrite(fd_, pid.data(), pid.size(), 0) < 0) return;
}

DirectoryLock& DirectoryLock::operator=(DirectoryLock&& o) noexcept {
    if (this != &o) {
        if (fd_ >= 0) ::close(fd_);
        fd_ = o.fd_;
        o.fd_ = -1;
    }
    return *this;
}

DirectoryLock::~DirectoryLock() {
    if (fd_ >= 0) ::close(fd_);  // closing releases the flock
}

std::vector<std::string> directory_entries(const std::string& dir) {
    std::vector<std::string> out;
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) return out;
    for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator();
         it.increment(ec)) {
        const std::string rel = fs::relative(it->path(), dir, ec).generic_string();
        if (rel != kLockFileName && rel.rfind(".rheodem-shard-", 0) != 0) out.push_back(rel);
    }
    std::sort(out.begin(), out.end());
    return out;
}

bool is_run_output(const std::string& rel_in, const std::vector<std::string>& all) {
    const std::string rel = without_temp_suffix(rel_in);
    for (const char* n : kRunFileNames)
        if (rel == n) return true;
    static const std::regex traverse(R"(traverse_[0-9]{2,}\.(csv|json))");
    static const std::regex frame(R"(vtk/([A-Za-z0-9_.+-]+)_[0-9]{6}\.vtp)");
    static const std::regex pvd(R"(([^/]+)\.pvd)");
    if (std::regex_match(rel, traverse) || std::regex_match(rel, frame)) return true;
    std::smatch m;
    if (std::regex_match(rel, m, pvd))  // NAME.pvd of a mesh body: its frames are in vtk/
        return std::any_of(all.begin(), all.end(), [&](const std::string& e) {
            return e.rfind("vtk/" + m[1].str() + "_", 0) == 0 && std::regex_match(e, frame);
        });
    return false;
}

bool is_rheodem_run_directory(const std::string& dir) {
    std::ifstream in(fs::path(dir) / "manifest.json");
    if (!in) return false;
    try {
        const auto j = nlohmann::json::parse(in);
        // "software" since session 14; "program" in the manifests of earlier runs.
        return j.is_object() && (j.value("software", "") == "rheodem" || j.value("program", "") == "rheodem");
    } catch (const std::exception&) {
        return false;
    }
}

std::string name_list(const std::vector<std::string>& names, std::size_t show) {
    std::string s;
    for (std::size_t k = 0; k < names.size() && k < show; ++k) s += (k ? ", " : "") + names[k];
    if (names.size() > show) s += fmt::format(" and {} more", names.size() - show);
    return s;
}

void check_new_run_directory(const std::string& dir, bool overwrite, const std::vector<std::string>& inputs) {
    std::error_code ec;
    if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
        throw InputError(fmt::format("{}: exists and is not a directory: choose another output directory", dir));
    const std::vector<std::string> entries = directory_entries(dir);
    if (entries.empty()) return;
    std::vector<std::string> ours;
    for (const auto& e : entries)
        if (is_run_output(e, entries)) ours.push_back(e);
    const bool run_dir = is_rheodem_run_directory(dir);
    if (!overwrite && run_dir)
        throw InputError(fmt::format(
            "{}: the output directory holds a run ({}); rheodem never overwrites a result: give "
            "--overwrite to replace it (only the files rheodem wrote are removed), --resume {} to continue "
            "an interrupted run, or another directory", dir, name_list(entries), dir));
    if (!overwrite && ours.empty())
        throw InputError(fmt::format(
            "{}: the output directory is not empty (it holds {}); choose another directory, or give "
            "--overwrite to write the run beside these files (they are left as they are)", dir,
            name_list(entries)));
    if (!run_dir && !ours.empty())
        throw InputError(fmt::format(
            "{}: not a rheodem run directory (no manifest.json written by rheodem) but it holds {}: "
            "--overwrite removes only files of an earlier rheodem run; move them or choose another "
            "directory", dir, name_list(ours)));
    for (const auto& in : inputs) {
        if (in.empty()) continue;
        const fs::path a = fs::weakly_canonical(fs::absolute(in), ec);
        for (const auto& o : ours)
            if (fs::weakly_canonical(fs::absolute(fs::path(dir) / o), ec) == a)
                throw InputError(fmt::format("{}: --overwrite would remove {}, an input of this run: copy "
                                             "it out of the directory first", dir, in));
    }
}

std::vector<std::string> clear_run_directory(const std::string& dir) {
    const std::vector<std::string> entries = directory_entries(dir);
    std::vector<std::string> left;
    for (const auto& e : entries) {
        const fs::path p = fs::path(dir) / e;
        std::error_code ec;
        if (fs::is_directory(p, ec)) continue;
        if (!is_run_output(e, entries)) {
            left.push_back(e);
            continue;
        }
        if (!fs::remove(p, ec) && ec) throw write_error(p.string(), ec.value(), "cannot remove");
    }
    std::error_code ec;
    if (fs::is_directory(fs::path(dir) / "vtk", ec) && fs::is_empty(fs::path(dir) / "vtk", ec))
        fs::remove(fs::path(dir) / "vtk", ec);
    return left;
}

}  // namespace rheo
