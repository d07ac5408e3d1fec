// case_runner.cpp: see case_runner.h.
#include "study/case_runner.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <mutex>
#include <set>
#include <vector>

#include <fmt/format.h>

#include "core/error.h"
#include "core/stop_flag.h"
#include "run/run_case.h"

extern char** environ;

namespace rheo::study {

namespace fs = std::filesystem;

namespace {

std::mutex g_children_mu;
std::set<pid_t> g_children;

}  // namespace

std::string self_exe() {
    std::error_code ec;
    const fs::path p = fs::read_symlink("/proc/self/exe", ec);
    return ec ? std::string("rheodem") : p.string();
}

void terminate_running_cases() {
    std::lock_guard<std::mutex> lock(g_children_mu);
    for (pid_t p : g_children) ::kill(p, SIGTERM);
}

CaseStatus run_one_case(const Study& st, const Case& c, const CaseRunOptions& opt,
                        const std::string& bed_file) {
    const std::string dir = case_dir(opt.study_dir, c);
    fs::create_directories(dir);
    fs::remove(fs::path(dir) / "case_status.json");
    // An interrupted run of this very case with a usable checkpoint is continued, not restarted
    // (a study of hour-long cases loses at most a checkpoint interval per interruption).
    RunOptions probe;
    probe.case_path = st.base_case;
    probe.out_dir = dir;
    probe.overrides = c.overrides;
    probe.from_bed = bed_file;
    // A run that completed after the study was killed (before it wrote the case's status) is
    // recorded, not run again.
    CaseStatus s;
    s.from_bed = bed_file;
    if (has_complete_run(probe, &s.wall_time_s)) {
        s.status = "complete";
        s.exit_code = 0;
        s.note = "its run had completed: recorded, not rerun";
        write_case_status(opt.study_dir, c, s);
        return s;
    }
    std::string why;
    const bool resume = can_resume(probe, &why);
    const std::string exe = opt.exe.empty() ? self_exe() : opt.exe;
    std::vector<std::string> args = {exe, "run"};
    if (resume) {
        args.insert(args.end(), {"--resume", dir});
    } else {
        // --overwrite: the directory holds log.txt (opened below for the child), and a case
        // restarted here (no usable checkpoint: `why`) the earlier run's files.
        args.insert(args.end(), {st.base_case, "-o", dir, "--overwrite"});
        for (const auto& o : c.overrides) args.insert(args.end(), {"--set", o});
        if (!bed_file.empty()) args.insert(args.end(), {"--from-bed", bed_file});
    }
    args.insert(args.end(), {"-q", "--threads", std::to_string(opt.threads)});
    if (!opt.max_memory.empty()) args.insert(args.end(), {"--max-memory", opt.max_memory});
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);

    const std::string log = (fs::path(dir) / "log.txt").string();
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | (resume ? O_APPEND : O_TRUNC),
                                     0644);
    posix_spawn_file_actions_adddup2(&fa, 1, 2);
    posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);

    const auto t0 = std::chrono::steady_clock::now();
    pid_t pid = -1;
    int rc = -1;
    {
        std::lock_guard<std::mutex> lock(g_children_mu);
        rc = posix_spawn(&pid, argv[0], &fa, nullptr, argv.data(), environ);
        if (rc == 0) g_children.insert(pid);
        // Interrupted while it was being started: it missed terminate_running_cases().
        if (rc == 0 && g_stop_requested.load()) ::kill(pid, SIGTERM);
    }
    posix_spawn_file_actions_destroy(&fa);
    if (resume) s.note = "resumed from its checkpoint";
    else if (fs::exists(fs::path(dir) / "checkpoint.ckpt")) s.note = "restarted: " + why;
    if (rc != 0) {
        s.status = "error";
        s.exit_code = 127;
        write_case_status(opt.study_dir, c, s);
        return s;
    }
    int wstatus = 0;
    while (::waitpid(pid, &wstatus, 0) < 0 && errno == EINTR) {
    }
    {
        std::lock_guard<std::mutex> lock(g_children_mu);
        g_children.erase(pid);
    }
    s.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    s.exit_code = WIFEXITED(wstatus) ? WEXITSTATUS(wstatus) : 128 + WTERMSIG(wstatus);
    if (s.exit_code == 0 && fs::exists(fs::path(dir) / "summary.json")) s.status = "complete";
    else if (s.exit_code == 3) s.status = "failed";
    else if (s.exit_code == 2 || s.exit_code == 1 || s.exit_code == 127) s.status = "error";
    else {  // interrupted, killed or an I/O error (exit 4): stays pending, rerun on --resume
        if (s.exit_code == kExitIo) s.note = "I/O error (see log.txt): --resume continues it";
        return s;
    }
    write_case_status(opt.study_dir, c, s);
    return s;
}

}  // namespace rheo::study
