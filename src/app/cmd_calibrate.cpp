// cmd_calibrate.cpp: `rheodem calibrate CAL.toml -o DIR [--jobs N] [--threads-per-job T]
// [--resume] [-q] [--shard I/N [--shard-takeover S] [--shard-wait S]]`, also under
// `mpirun -np N` (docs/calibration.md, "Clusters").
#include <iostream>
#include <memory>
#include <optional>

#include <fmt/format.h>

#include "app/command.h"
#include "calibrate/calibrate.h"
#include "calibrate/calibration_file.h"
#include "calibrate/study_model.h"
#include "core/error.h"
#include "core/memory.h"
#include "core/stop_flag.h"
#include "study/mpi_dispatch.h"
#include "study/run_study.h"

namespace rheo::app {

namespace {

struct CalibrateArgs {
    std::string file, out_dir, max_memory, shard;
    int jobs = 1, threads_per_job = 1;
    bool resume = false, quiet = false;
    double shard_takeover_s = 600, shard_wait_s = 86400;
};

// Rank 0 of an MPI calibration: the other ranks' end message, however the calibration ends.
struct EndMessage {
    bool send = false;
    ~EndMessage() {
        if (send) study::announce_study("", true);
    }
};

}  // namespace

Command add_calibrate_command(CLI::App& app) {
    auto a = std::make_shared<CalibrateArgs>();
    auto* cmd = app.add_subcommand("calibrate", "Find the parameters that reproduce measured targets (Bayesian, "
                                                "GP surrogates) into DIR");
    cmd->add_option("calibration", a->file, "Calibration file (TOML)")->required();
    cmd->add_option("-o,--out", a->out_dir, "Calibration directory")->required();
    cmd->add_option("--jobs", a->jobs, "Cases run at once")->check(CLI::Range(1, 4096));
    cmd->add_option("--threads-per-job", a->threads_per_job, "OpenMP threads of each case")->check(CLI::Range(1, 4096));
    cmd->add_flag("--resume", a->resume, "Continue a stopped calibration: finished rounds and cases are kept");
    cmd->add_flag("-q,--quiet", a->quiet, "No progress lines");
    cmd->add_option("--max-memory", a->max_memory, "Memory each case's run may use (bytes or e.g. 16GiB)");
    cmd->add_option("--shard", a->shard,
                    "One of N processes on one shared DIR (I/N, 0 <= I < N; e.g. a Slurm job array): each runs "
                    "its share of every round");
    cmd->add_option("--shard-takeover", a->shard_takeover_s,
                    "Seconds a shard with unfinished cases may go without a process before another takes it "
                    "over (default 600)")
        ->check(CLI::Range(0.0, 1e9));
    cmd->add_option("--shard-wait", a->shard_wait_s,
                    "Longest wait in seconds for the other shards' cases of one round (default 86400)")
        ->check(CLI::Range(0.0, 1e9));
    return {cmd, [a] {
                if (!a->max_memory.empty()) parse_bytes(a->max_memory, "--max-memory");
                int shard_index = 0, shard_count = 1;
                if (!a->shard.empty()) study::parse_shard(a->shard, shard_index, shard_count);
                const bool mpi = study::mpi_world_launched();
                if (mpi && shard_count > 1)
                    throw InputError("rheodem calibrate: --shard and mpirun are two ways to spread the rounds: give "
                                     "one of them");
                const calibrate::CalibrationSpec spec = calibrate::load_calibration(a->file);
                calibrate::StudyModelOptions mo;
                mo.dir = a->out_dir;
                mo.jobs = a->jobs;
                mo.threads_per_job = a->threads_per_job;
                mo.quiet = a->quiet;
                mo.max_memory = a->max_memory;
                mo.shard_index = shard_index;
                mo.shard_count = shard_count;
                mo.shard_takeover_s = a->shard_takeover_s;
                mo.shard_wait_s = a->shard_wait_s;
                calibrate::StudyModel model(spec, mo);  // (checks the base case on every rank before MPI)
                calibrate::CalibrationOptions co;
                co.out_dir = a->out_dir;
                co.resume = a->resume;
                co.quiet = a->quiet;
                co.shard_index = shard_index;
                co.shard_count = shard_count;
                g_stop_cooperative.store(true);  // the rounds stop their cases and record them
                std::optional<study::MpiSession> session;
                if (mpi) session.emplace();
                if (session && session->rank() > 0) {  // a worker: runs the rounds rank 0 announces
                    try {
                        model.serve_mpi_rounds();
                    } catch (const std::exception& e) {  // rank 0 would wait for this rank for good
                        std::cerr << fmt::format("error: rank {}: {}\n", session->rank(), e.what());
                        study::mpi_abort(kExitBadInput);
                    }
                    return static_cast<int>(g_stop_requested.load() ? kExitInterrupted : kExitOk);
                }
                EndMessage end;
                if (session && session->size() > 1) {
                    end.send = true;
                    model.set_mpi(true);
                }
                try {
                    const calibrate::CalibrationResult r = calibrate::run_calibration(spec, model, co);
                    if (!a->quiet) {
                        std::cout << fmt::format("calibration '{}': {} ({} simulations of {}); results in {}\n",
                                                 spec.name, r.stop_reason, r.simulations, spec.budget, a->out_dir);
                        for (std::size_t k = 0; k < spec.parameters.size(); ++k) {
                            const auto& p = r.posterior.parameters[k];
                            std::cout << fmt::format("  {}: {:.4g} [{:.4g}, {:.4g}] (MAP {:.4g}, width/prior {:.2f})\n",
                                                     spec.parameters[k].label, p.q50, p.q05, p.q95, p.map,
                                                     p.width_ratio);
                        }
                    }
                    return static_cast<int>(kExitOk);
                } catch (const calibrate::Interrupted& e) {
                    if (!e.message.empty())
                        std::cerr << "error: " << e.message << "\n";
                    else if (e.exit_code == kExitIo)
                        std::cerr << "error: a case stopped on an I/O error (see its log.txt); make room and rerun "
                                     "with --resume\n";
                    else
                        std::cerr << "interrupted: rerun with --resume to continue the calibration\n";
                    return e.exit_code;
                }
            }};
}

}  // namespace rheo::app
