// run_study.cpp: see run_study.h.
#include "study/run_study.h"

#include <atomic>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <thread>

#include <fmt/format.h>

#include "core/error.h"
#include "core/stop_flag.h"
#include "study/case_runner.h"
#include "study/mpi_dispatch.h"
#include "study/results.h"
#include "study/study_dir.h"

namespace rheo::study {

namespace fs = std::filesystem;

namespace {

std::mutex g_print_mu;
std::atomic<bool> g_case_io_error{false};  // a case of this process ended with exit 4

}  // namespace

StudyLocks lock_and_prepare_study_dir(const Study& st, const StudyRunOptions& opt) {
    std::error_code ec;
    fs::create_directories(opt.out_dir, ec);
    if (ec) throw InputError(fmt::format("cannot create the study directory {}: {}", opt.out_dir, ec.message()));
    StudyLocks locks;
    const bool sharded = opt.shard_count > 1;
    const fs::path dir(opt.out_dir);
    if (!fs::exists(dir / kLockFileName) && !fs::exists(dir / "study.json") && !opt.overwrite && !opt.resume &&
        !sharded && !directory_entries(opt.out_dir).empty()) {
        prepare_study_dir(st, opt.out_dir, false, false);  // refuses: no lock file in someone's directory
        throw InputError(opt.out_dir + ": not a study directory");
    }
    locks.dir = DirectoryLock(opt.out_dir, sharded ? DirectoryLock::Mode::shared : DirectoryLock::Mode::exclusive,
                              "study directory");
    if (sharded)
        locks.shard = DirectoryLock(opt.out_dir, DirectoryLock::Mode::exclusive,
                                    fmt::format("shard {}/{} of the study directory", opt.shard_index, opt.shard_count),
                                    fmt::format(".rheodem-shard-{}-of-{}.lock", opt.shard_index, opt.shard_count));
    prepare_study_dir(st, opt.out_dir, opt.resume || sharded, opt.overwrite);
    return locks;
}

void watch_interrupts(const std::function<void()>& on_stop, const std::function<void()>& wait) {
    std::atomic<bool> finished{false};
    std::thread watcher([&] {
        while (!finished.load()) {
            if (g_stop_requested.load()) {
                on_stop();
                terminate_running_cases();  // they stop after their current step (exit 130)
                return;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
        }
    });
    wait();
    finished.store(true);
    watcher.join();
}

void parse_shard(const std::string& text, int& index, int& count) {
    const auto slash = text.find('/');
    try {
        if (slash == std::string::npos) throw std::invalid_argument("no slash");
        std::size_t a = 0, b = 0;
        index = std::stoi(text.substr(0, slash), &a);
        count = std::stoi(text.substr(slash + 1), &b);
        if (a != slash || b != text.size() - slash - 1) throw std::invalid_argument("trailing");
    } catch (const std::exception&) {
        throw InputError(fmt::format("--shard '{}': expected I/N with 0 <= I < N (e.g. "
                                     "--shard $SLURM_ARRAY_TASK_ID/8)", text));
    }
    if (count < 1 || index < 0 || index >= count)
        throw InputError(fmt::format("--shard '{}': need 0 <= I < N and N >= 1", text));
}

std::vector<int> unfinished_cases(const Study& st, const StudyRunOptions& opt) {
    std::vector<int> todo;
    for (const auto& c : st.cases)
        if (c.index % opt.shard_count == opt.shard_index && !read_case_status(opt.out_dir, c).finished())
            todo.push_back(c.index);
    return todo;
}

std::vector<int> finished_beds(const Study& st, const std::string& dir) {
    std::vector<int> beds;
    for (const auto& c : st.cases)
        if (read_case_status(dir, c).status == "complete" &&
            fs::exists(fs::path(case_dir(dir, c)) / "bed_settled.csv"))
            beds.push_back(c.index);
    return beds;
}

void work_loop(const Study& st, const StudyRunOptions& opt, CaseSource& source,
               const std::string& rank_label) {
    CaseRunOptions ro{opt.out_dir, opt.exe, opt.threads_per_job, opt.max_memory};
    while (!g_stop_requested.load()) {
        const Assignment a = source.next();
        if (a.kind == Assignment::kDone) return;
        if (a.kind == Assignment::kWait) {
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
            continue;
        }
        const Case& c = st.cases[a.case_index];
        const std::string bed = bed_file_of(st, opt.out_dir, a.bed_source);
        const CaseStatus s = run_one_case(st, c, ro, bed);
        if (s.exit_code == kExitIo) g_case_io_error.store(true);
        const bool bed_written = s.status == "complete" && bed.empty() &&
                                 fs::exists(fs::path(case_dir(opt.out_dir, c)) / "bed_settled.csv");
        source.done(a.case_index, bed_written);
        if (!opt.quiet) {
            std::lock_guard<std::mutex> lock(g_print_mu);
            std::cerr << fmt::format("{}{} {} ({:.1f} s{}{})\n", rank_label, c.id,
                                     s.finished() ? s.status : "interrupted", s.wall_time_s,
                                     bed.empty() ? "" : ", shared bed", s.note.empty() ? "" : ", " + s.note);
        }
    }
}

int finish_study(const Study& st, const StudyRunOptions& opt) {
    const Results r = collect_results(st, opt.out_dir);
    int complete = 0, failed = 0, pending = 0, in_shard = 0;
    for (const auto& row : r.rows) {
        if (st.cases[&row - r.rows.data()].index % opt.shard_count != opt.shard_index) continue;
        ++in_shard;
        if (row.status == "complete") ++complete;
        else if (row.status == "pending") ++pending;
        else ++failed;
    }
    if (!opt.quiet)
        std::cout << fmt::format("study '{}': {} of {} cases complete, {} failed, {} unfinished; results in {}\n",
                                 st.name, complete, in_shard, failed, pending,
                                 (fs::path(opt.out_dir) / "results.csv").string());
    if (g_case_io_error.load()) {
        std::cerr << "error: a case stopped on an I/O error (see its log.txt); make room and rerun with "
                     "--resume to continue it\n";
        return kExitIo;
    }
    if (pending > 0 || g_stop_requested.load()) {
        std::cerr << "interrupted: rerun with --resume to run the unfinished cases\n";
        return kExitInterrupted;
    }
    return failed > 0 ? kExitNumerical : kExitOk;
}

int run_study(const Study& st, const StudyRunOptions& opt) {
    if (mpi_world_launched()) return run_study_mpi(st, opt);
    const StudyLocks locks = lock_and_prepare_study_dir(st, opt);
    CaseQueue queue(st, unfinished_cases(st, opt), finished_beds(st, opt.out_dir));
    QueueSource source(queue);
    std::vector<std::thread> slots;
    for (int j = 0; j < opt.jobs; ++j)
        slots.emplace_back([&] { work_loop(st, opt, source, ""); });
    watch_interrupts([&] { queue.stop(); }, [&] {
        for (auto& t : slots) t.join();
    });
    return finish_study(st, opt);
}

}  // namespace rheo::study
