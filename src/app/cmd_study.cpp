// cmd_study.cpp: `rheodem study STUDY.toml -o DIR [--jobs N] [--threads-per-job T] [--resume]
// [--shard I/N] [--dry-run]`, also under `mpirun -np N` (docs/studies.md).
#include <iostream>
#include <memory>

#include "app/command.h"
#include "core/error.h"
#include "core/memory.h"
#include "core/stop_flag.h"
#include "run/run_case.h"
#include "study/print_plan.h"
#include "study/run_study.h"
#include "study/study_file.h"

namespace rheo::app {

namespace {

struct StudyArgs {
    std::string file;
    std::string shard;
    bool dry_run = false;
    study::StudyRunOptions run;
};

}  // namespace

Command add_study_command(CLI::App& app) {
    auto a = std::make_shared<StudyArgs>();
    auto* cmd = app.add_subcommand("study", "Run a parametric study (design of simulations) into DIR");
    cmd->add_option("study", a->file, "Study file (TOML)")->required();
    cmd->add_option("-o,--out", a->run.out_dir, "Study directory (required unless --dry-run)");
    cmd->add_option("--jobs", a->run.jobs, "Cases run at once (per MPI rank)")->check(CLI::Range(1, 4096));
    cmd->add_option("--threads-per-job", a->run.threads_per_job, "OpenMP threads of each case")
        ->check(CLI::Range(1, 4096));
    cmd->add_flag("--resume", a->run.resume, "Continue a stopped study: run only its unfinished cases");
    cmd->add_option("--shard", a->shard,
                    "Run only the cases with index % N == I (I/N, 0 <= I < N; e.g. a Slurm job array)");
    cmd->add_flag("-q,--quiet", a->run.quiet, "No progress lines");
    cmd->add_flag("--overwrite", a->run.overwrite,
                  "Replace the study in a non-empty -o DIR (only the files rheodem wrote are removed)");
    cmd->add_option("--max-memory", a->run.max_memory,
                    "Memory each case's run may use (bytes or e.g. 16GiB; default: MemAvailable)");
    cmd->add_flag("--dry-run", a->dry_run,
                  "Check the study file and every design point through the case reader, print the plan, run nothing");
    return {cmd, [a] {
                if (!a->shard.empty()) study::parse_shard(a->shard, a->run.shard_index, a->run.shard_count);
                const study::Study st = study::load_study(a->file);
                if (a->run.out_dir.empty() && !a->dry_run)
                    throw InputError("rheodem study: -o/--out DIR is required (the study directory)");
                if (a->run.overwrite && (a->run.resume || a->run.shard_count > 1))
                    throw InputError("rheodem study: --overwrite starts the study again: not with --resume "
                                     "or --shard (overwrite once, then start the shards)");
                if (!a->run.max_memory.empty()) parse_bytes(a->run.max_memory, "--max-memory");
                if (a->dry_run) {
                    study::print_plan(st, std::cout);
                    return 0;
                }
                g_stop_cooperative.store(true);  // the study stops its cases and records them
                return study::run_study(st, a->run);
            }};
}

}  // namespace rheo::app
