// bench.h: `rheodem bench`: the FT4 benchmark (docs/performance.md).
//
// A bench case is an FT4 case (vessel, blade, fill, contact models). Preparation, cached under
// `cache_dir` keyed by a hash of the case text, so every later bench starts from the same bits:
//   1. fill and settle (the case's program fill + settle steps)      -> bed_settled.csv
//   2. the blade descends from the bed top into the bed, `approach_depth` deep, along the test
//      helix's rotation but 10x faster axially (to get there in few steps)   -> start_bed.csv
//      and start_pose.json (blade tip height and angle at the start of the timed window).
// Timed: a fresh state from start_bed.csv, the blade on the test helix (tip speed and helix
// angle of the case's first test step) from that pose, `steps` steps. Printed: the stage times
// per step, memory per particle at the start and the end, and `particle_steps_per_s: N`.
// `liggghts_dir` (optional) also writes the same start (data file, blade STL at the start pose,
// and the variables of the run) for the LIGGGHTS deck in bench/liggghts/.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace rheo {

struct BenchOptions {
    std::string case_path = "bench/ft4-bench.toml";
    int threads = 1;                 // 0 = all cores
    std::int64_t steps = 10000;
    std::string cache_dir = "out/bench";
    double approach_depth = 0.010;   // [m] blade tip below the bed top at the start of timing
    std::string liggghts_dir;        // write the LIGGGHTS inputs here ("" = no)
    bool quiet = false;              // no preparation progress
    // Overrides (key=value) of the timed window only: the prepared beds are the case's, so an
    // option of the engine can be compared on the same bits (docs/performance.md).
    std::vector<std::string> window_overrides;
};

// Steps through the run loop (run/run_loop.h, RunLoopSetup::timed); the blade's motion is its
// drive in the State (State::drives), the compiled Model is not changed.
// Returns the exit code (0, 2 bad input, 3 numerical failure, 130 interrupted). Results go to `out`.
int run_bench(const BenchOptions& options, std::ostream& out);

}  // namespace rheo
