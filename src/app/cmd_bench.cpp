// cmd_bench.cpp: `rheodem bench [--case FILE] [--threads N] [--window [--steps N] [--depth M]]
// [--blade STL] [--json FILE]`: the FT4 benchmark (docs/performance.md).
#include <iostream>
#include <memory>

#include "app/command.h"
#include "run/bench.h"

namespace rheo::app {

Command add_bench_command(CLI::App& app) {
    auto o = std::make_shared<BenchOptions>();
    auto* cmd = app.add_subcommand(
        "bench", "Time the FT4 bench case: the whole downward test from a settled bed (default) or a "
                 "short window with the blade in the bed (--window); stage times (whole and per third), "
                 "memory per particle, particle_steps_per_s");
    cmd->add_option("--case", o->case_path, "Bench case (TOML, an FT4 case)")->capture_default_str();
    cmd->add_option("--threads", o->threads, "Threads (0 = all cores)")->capture_default_str()->check(CLI::Range(0, 4096));
    cmd->add_flag("--window", o->window,
                  "Time a short window (--steps steps from the blade --depth deep in the bed) instead of "
                  "the whole test");
    cmd->add_option("--steps", o->steps, "--window: timed steps (default 10000)")->check(CLI::Range(1, 100000000));
    cmd->add_option("--depth", o->approach_depth, "--window: blade tip depth below the bed top at the start (m, "
                                                  "default 0.010)")->check(CLI::Range(0.0, 0.2));
    cmd->add_option("--cache", o->cache_dir, "Where the prepared beds are kept")->capture_default_str();
    cmd->add_option("--blade", o->blade_stl,
                    "Blade mesh of the timed part (STL; the prepared bed stays the case's), e.g. one written "
                    "by `rheodem blade`");
    cmd->add_option("--blade-scale", o->blade_scale, "Length unit of --blade (m)")->capture_default_str()
        ->check(CLI::Range(1e-6, 1e3));
    cmd->add_option("--json", o->json_path, "Also write every figure to this JSON file");
    cmd->add_option("--liggghts", o->liggghts_dir,
                    "Also write the start of the timed part as LIGGGHTS inputs into this directory");
    cmd->add_option("--liggghts-every", o->liggghts_every,
                    "Steps per row of LIGGGHTS's blade loads (out_every of in.ft4-test)")->capture_default_str()
        ->check(CLI::Range(1, 100000000));
    cmd->add_option("--set", o->window_overrides,
                    "Override a case key in the timed part only (the prepared beds stay those of "
                    "the case): --set key=value (repeatable), e.g. neighbor.sort_interval=0");
    cmd->add_option("--case-set", o->case_overrides,
                    "Override a case key everywhere, the prepared bed included (its own cache entry): "
                    "--case-set key=value (repeatable), e.g. particles.fill.count=300");
    cmd->add_flag("-q,--quiet", o->quiet, "No preparation progress");
    return {cmd, [o] { return run_bench(*o, std::cout); }};
}

}  // namespace rheo::app
