// cmd_calibrate.cpp: `rheodem calibrate CAL.toml -o DIR [--jobs N] [--threads-per-job T]
// [--resume] [-q]` (docs/calibration.md).
#include <iostream>
#include <memory>

#include <fmt/format.h>

#include "app/command.h"
#include "calibrate/calibrate.h"
#include "calibrate/calibration_file.h"
#include "calibrate/study_model.h"
#include "core/error.h"
#include "core/memory.h"
#include "core/stop_flag.h"
#include "study/mpi_dispatch.h"

namespace rheo::app {

namespace {

struct CalibrateArgs {
    std::string file, out_dir, max_memory;
    int jobs = 1, threads_per_job = 1;
    bool resume = false, quiet = false;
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
    return {cmd, [a] {
                if (study::mpi_world_launched())
                    throw InputError("rheodem calibrate: not under mpirun (each round is a small study: use --jobs)");
                if (!a->max_memory.empty()) parse_bytes(a->max_memory, "--max-memory");
                const calibrate::CalibrationSpec spec = calibrate::load_calibration(a->file);
                calibrate::StudyModelOptions mo;
                mo.dir = a->out_dir;
                mo.jobs = a->jobs;
                mo.threads_per_job = a->threads_per_job;
                mo.quiet = a->quiet;
                mo.max_memory = a->max_memory;
                calibrate::StudyModel model(spec, mo);
                calibrate::CalibrationOptions co;
                co.out_dir = a->out_dir;
                co.resume = a->resume;
                co.quiet = a->quiet;
                g_stop_cooperative.store(true);  // the rounds stop their cases and record them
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
                    if (e.exit_code == kExitIo)
                        std::cerr << "error: a case stopped on an I/O error (see its log.txt); make room and rerun "
                                     "with --resume\n";
                    else
                        std::cerr << "interrupted: rerun with --resume to continue the calibration\n";
                    return e.exit_code;
                }
            }};
}

}  // namespace rheo::app
