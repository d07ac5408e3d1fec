// python_api.cpp: see python_api.h.
#include "python/python_api.h"

#include <fcntl.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <thread>

#include <nlohmann/json.hpp>

#include "config/load_config.h"
#include "core/error.h"
#include "core/memory.h"
#include "core/stop_flag.h"
#include "study/analyze.h"
#include "study/results.h"
#include "study/run_study.h"
#include "study/study_file.h"

namespace rheo::py {

namespace {

// fd 2 through a pipe for the life of the object: a thread copies every byte on to the stderr
// that was there before and keeps it (the message of a failed call is its last "error: " lines).
class StderrTee {
public:
    explicit StderrTee(bool echo) : echo_(echo) {
        std::cerr.flush();
        std::fflush(stderr);
        int fds[2];
        if (::pipe(fds) != 0) return;
        saved_ = ::dup(2);
        if (saved_ < 0 || ::dup2(fds[1], 2) < 0) {
            ::close(fds[0]);
            ::close(fds[1]);
            if (saved_ >= 0) ::close(saved_);
            saved_ = -1;
            return;
        }
        ::close(fds[1]);
        ::fcntl(saved_, F_SETFD, FD_CLOEXEC);  // a study's case processes get the pipe, not this copy
        ::fcntl(fds[0], F_SETFD, FD_CLOEXEC);
        reader_ = std::thread([this, r = fds[0]] {
            char buf[4096];
            while (true) {
                const ssize_t n = ::read(r, buf, sizeof buf);
                if (n < 0 && errno == EINTR) continue;
                if (n <= 0) break;
                text_.append(buf, static_cast<std::size_t>(n));
                for (ssize_t done = 0; echo_ && done < n;) {
                    const ssize_t w = ::write(saved_, buf + done, static_cast<std::size_t>(n - done));
                    if (w < 0 && errno == EINTR) continue;
                    if (w <= 0) break;
                    done += w;
                }
            }
            ::close(r);
        });
    }
    StderrTee(const StderrTee&) = delete;
    StderrTee& operator=(const StderrTee&) = delete;
    // Restores fd 2 (the pipe's last writer closes: the reader sees its end) and returns the text.
    std::string finish() {
        if (saved_ < 0) return text_;
        std::cerr.flush();
        std::fflush(stderr);
        ::dup2(saved_, 2);
        if (reader_.joinable()) reader_.join();
        ::close(saved_);
        saved_ = -1;
        return text_;
    }
    ~StderrTee() { finish(); }

private:
    bool echo_;
    int saved_ = -1;
    std::thread reader_;
    std::string text_;
};

// SIGINT/SIGTERM request the clean stop for the life of the object (the run loop and the study
// read g_stop_requested); the earlier handlers (Python's) come back at the end.
class StopOnSignal {
public:
    StopOnSignal() {
        g_stop_requested.store(false);
        struct sigaction sa {};
        sa.sa_handler = [](int) { g_stop_requested.store(true); };
        sigemptyset(&sa.sa_mask);
        sa.sa_flags = SA_RESTART;
        sigaction(SIGINT, &sa, &old_int_);
        sigaction(SIGTERM, &sa, &old_term_);
    }
    StopOnSignal(const StopOnSignal&) = delete;
    StopOnSignal& operator=(const StopOnSignal&) = delete;
    ~StopOnSignal() {
        sigaction(SIGINT, &old_int_, nullptr);
        sigaction(SIGTERM, &old_term_, nullptr);
        g_stop_requested.store(false);
        g_stop_cooperative.store(false);
    }

private:
    struct sigaction old_int_ {};
    struct sigaction old_term_ {};
};

// The message the command line printed: its last "error: " line and the lines after it (an
// error line may be followed by indented detail lines), without the prefix; without one (an
// interrupted run or study), the last line.
std::string error_message(const std::string& log) {
    std::string t = log;
    while (!t.empty() && (t.back() == '\n' || t.back() == '\r')) t.pop_back();
    std::size_t at = t.rfind("\nerror: ");
    if (at != std::string::npos) return t.substr(at + 8);
    if (t.compare(0, 7, "error: ") == 0) return t.substr(7);
    const std::size_t nl = t.rfind('\n');
    return nl == std::string::npos ? t : t.substr(nl + 1);
}

// Runs f (returning an exit code) as main() would: InputError 2, IoError 4, anything else 1,
// each printed as "error: ..." on the teed stderr (passed on to the real one with `echo`).
// `stoppable` (run, study): SIGINT/SIGTERM request the clean stop while f runs; otherwise
// (validate, resolved, analyze: nothing to stop cleanly) Python's handlers stay, and a Ctrl-C
// raises KeyboardInterrupt in Python when the call returns.
template <class F>
Outcome call(F&& f, bool echo = true, bool stoppable = false) {
    Outcome o;
    std::optional<StopOnSignal> stop;
    if (stoppable) stop.emplace();
    StderrTee tee(echo);
    try {
        o.code = f(o);
    } catch (const InputError& e) {
        std::cerr << "error: " << e.what() << "\n";
        o.code = kExitBadInput;
    } catch (const IoError& e) {
        std::cerr << "error: " << e.what() << "\n";
        o.code = kExitIo;
    } catch (const std::exception& e) {
        std::cerr << "error: " << e.what() << "\n";
        o.code = 1;
    }
    o.log = tee.finish();
    if (o.code != kExitOk) o.message = error_message(o.log);
    return o;
}

}  // namespace

Outcome validate(const std::string& case_path, const std::vector<std::string>& overrides,
                 const std::string& from_bed, const std::string& max_memory) {
    return call([&](Outcome& o) {
        const std::uint64_t limit = max_memory.empty() ? 0 : parse_bytes(max_memory, "max_memory");
        const nlohmann::ordered_json r = validate_report(case_path, overrides, from_bed, limit);
        for (const auto& w : r["warnings"]) std::cerr << "warning: " << w.get<std::string>() << "\n";
        o.json = r.dump();
        return kExitOk;
    });
}

Outcome resolved(const std::string& case_path, const std::vector<std::string>& overrides,
                 const std::string& from_bed) {
    return call([&](Outcome& o) {
        LoadedConfig c = load_config_file(case_path, overrides, !from_bed.empty());
        if (!from_bed.empty()) c.resolved["from_bed"] = std::filesystem::absolute(from_bed).string();
        o.json = c.resolved.dump();
        return kExitOk;
    }, false);
}

Outcome run(const RunOptions& options, const std::string& max_memory) {
    return call([&](Outcome&) {
        RunOptions o = options;
        if (!max_memory.empty()) o.max_memory = parse_bytes(max_memory, "max_memory");
        return run_case(o);
    }, true, true);
}

Outcome study(const StudyCall& c) {
    return call([&](Outcome&) {
        const study::Study st = study::load_study(c.study_file);
        if (c.overwrite && c.resume)
            throw InputError("rheodem study: --overwrite starts the study again: not with --resume");
        study::StudyRunOptions o;
        o.out_dir = c.out_dir;
        o.jobs = c.jobs;
        o.threads_per_job = c.threads_per_job;
        o.resume = c.resume;
        o.overwrite = c.overwrite;
        o.quiet = c.quiet;
        if (!c.max_memory.empty()) parse_bytes(c.max_memory, "max_memory");
        o.max_memory = c.max_memory;
        o.exe = c.exe;
        if (o.jobs < 1 || o.jobs > 4096)
            throw InputError("rheodem study: jobs = " + std::to_string(o.jobs) + " is out of range [1, 4096]");
        if (o.threads_per_job < 1 || o.threads_per_job > 4096)
            throw InputError("rheodem study: threads_per_job = " + std::to_string(o.threads_per_job) +
                             " is out of range [1, 4096]");
        g_stop_cooperative.store(true);
        return study::run_study(st, o);
    }, true, true);
}

Outcome analyze(const std::string& study_dir, const std::string& model) {
    return call([&](Outcome& o) {
        if (model != "auto" && model != "linear" && model != "interaction" && model != "quadratic")
            throw InputError("rheodem analyze: model = '" + model +
                             "' is not one of auto, linear, interaction, quadratic");
        study::AnalyzeOptions opt;
        opt.model = model;
        const study::Study st = study::study_of_dir(study_dir);
        const study::Results r = study::collect_results(st, study_dir);
        o.json = study::analyze_results(r, (std::filesystem::path(study_dir) / "analysis").string(), opt).dump();
        return kExitOk;
    });
}

}  // namespace rheo::py
