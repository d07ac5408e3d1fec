// python_api.h: what the Python package `rheodem` calls (src/python/module.cpp binds it with
// pybind11; python/rheodem/ wraps it): the command line's own functions (run/run_case.h,
// study/run_study.h, config/load_config.h) with the command line's exit codes and messages, so
// that the package raises the errors `rheodem` prints (docs/python.md).
//
// The top layer beside app/: nothing here knows of Python. Every call
//   - returns the exit code of the command it stands for (0, 2, 3, 4, 130) and the message the
//     command line prints after "error: " (Outcome::message; "" on success);
//   - copies what the call writes to stderr (progress lines, warnings) through to stderr as it
//     comes and keeps it (Outcome::log);
//   - while run() or study() runs, SIGINT and SIGTERM request a clean stop (core/stop_flag.h)
//     instead of Python's handlers: a run stops after its current step with a checkpoint
//     (resumable), a study stops its cases; the handlers in place before are restored at the
//     end. validate(), resolved() and analyze() leave the handlers as they are.
// Not thread-safe: one call at a time per process (the stop flag and stderr are the process's).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "run/run_case.h"

namespace rheo::py {

struct Outcome {
    int code = 0;
    std::string message;  // the command line's error message (without "error: "), or ""
    std::string log;      // everything written to stderr during the call
    std::string json;     // the call's result as JSON text (validate, resolved), or ""
};

// `rheodem validate CASE [--set ...] [--from-bed BED]` as JSON (run/run_case.h validate_report).
Outcome validate(const std::string& case_path, const std::vector<std::string>& overrides,
                 const std::string& from_bed, const std::string& max_memory);

// `rheodem validate --resolved`: the resolved configuration (a run's manifest "config"), read and
// checked without compiling the case (no particles placed). Its stderr is kept, not passed on
// (Case.set calls it for every override; the error is the exception's message).
Outcome resolved(const std::string& case_path, const std::vector<std::string>& overrides,
                 const std::string& from_bed);

// `rheodem run` (options.resume_dir for `run --resume`); `max_memory` as --max-memory takes it
// ("" = options.max_memory).
Outcome run(const RunOptions& options, const std::string& max_memory = "");

struct StudyCall {
    std::string study_file;
    std::string out_dir;
    int jobs = 1;
    int threads_per_job = 1;
    bool resume = false;
    bool overwrite = false;
    bool quiet = false;
    std::string max_memory;
    std::string exe;  // the rheodem executable that runs each case (a child process per case)
};

// `rheodem study STUDY -o DIR [--jobs N] [--threads-per-job T] [--resume] [--overwrite]`.
Outcome study(const StudyCall& call);

// `rheodem analyze DIR [--model M]`: results refreshed from the case directories, then
// DIR/analysis/; the JSON is analysis.json's content.
Outcome analyze(const std::string& study_dir, const std::string& model);

}  // namespace rheo::py
