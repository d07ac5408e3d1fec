// cmd_bench.cpp: `rheodem bench [--case FILE] [--threads N] [--steps N]`: the FT4 benchmark.
#include <iostream>
#include <memory>

#include "app/command.h"
#include "run/bench.h"

namespace rheo::app {

Command add_bench_command(CLI::App& app) {
    auto o = std::make_shared<BenchOptions>();
    auto* cmd = app.add_subcommand(
        "bench", "Time the FT4 bench case (settled bed, blade entering it): stage times per step, "
                 "memory per particle, particle_steps_per_s");
    cmd->add_option("--case", o->case_path, "Bench case (TOML, an FT4 case)")->capture_default_str();
    cmd->add_option("--threads", o->threads, "Threads (0 = all cores)")->capture_default_str()->check(CLI::Range(0, 4096));
    cmd->add_option("--steps", o->steps, "Timed steps")->capture_default_str()->check(CLI::Range(1, 100000000));
    cmd->add_option("--cache", o->cache_dir, "Where the prepared beds are kept")->capture_default_str();
    cmd->add_option("--depth", o->approach_depth, "Blade tip depth below the bed top at the start (m)")->capture_default_str()
        ->check(CLI::Range(0.0, 0.2));
    cmd->add_option("--liggghts", o->liggghts_dir,
                    "Also write the start of the window as LIGGGHTS inputs into this directory");
    cmd->add_option("--set", o->window_overrides,
                    "Override a case key in the timed window only (the prepared beds stay those of "
                    "the case): --set key=value (repeatable), e.g. neighbor.sort_interval=0");
    cmd->add_flag("-q,--quiet", o->quiet, "No preparation progress");
    return {cmd, [o] { return run_bench(*o, std::cout); }};
}

}  // namespace rheo::app
