// bench.h: `rheodem bench`: the FT4 benchmark (docs/performance.md).
//
// A bench case is an FT4 case (vessel, blade, fill, contact models). Its settled bed is prepared
// once and cached under `cache_dir`, keyed by a hash of the case text and `case_overrides`, so
// every later bench starts from the same bits: fill and settle (the case's program fill + settle
// steps, with the case's own blade) -> bed_settled.csv.
//
// Whole test (the default): a fresh state from bed_settled.csv (as `rheodem run --from-bed`
// builds it) and the case's first downward test traverse (run/ft4_case.h first_test_traverse:
// the blade from bed top + start clearance, angle 0, down the test helix to the stop height;
// the very traverse `rheodem export-liggghts` writes for LIGGGHTS), timed as three consecutive
// segments of the one run loop: the top, middle and bottom thirds of the tip's travel (equal
// step counts, since the axial speed is constant; splitting the loop changes no bit).
//
// Window (`window`): as before issue 24, the blade driven `approach_depth` into the bed along
// the test helix at 10x its axial speed (cached: start_bed*.csv, start_pose*.json), then timed
// for `steps` steps on the test helix from that pose.
//
// Printed (and written to `json_path` when given): stage times (whole and per third), neighbour
// builds, particle-steps/s, memory per particle at the start and the end (the command fails if
// it grew) and the process's peak resident memory, and the state checksum.
// `liggghts_dir` (optional) also writes the same start (data file, blade STL at the start pose,
// and the variables of the run, the thirds' step counts among them) for the LIGGGHTS decks in
// bench/liggghts/.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

namespace rheo {

struct BenchOptions {
    std::string case_path = "bench/ft4-bench.toml";
    int threads = 1;                 // 0 = all cores
    bool window = false;             // time the short window instead of the whole test
    std::int64_t steps = 0;          // window: timed steps (0 = 10000); whole test: must stay 0
    std::string cache_dir = "out/bench";
    double approach_depth = -1;      // window: [m] blade tip below the bed top at the start (< 0: 0.010)
    std::string blade_stl;           // the blade mesh of the timed part (both modes); "" = the case's
    double blade_scale = 0.001;      // its length unit [m] (mm, as `rheodem blade` writes)
    std::string json_path;           // every figure as JSON here ("" = no)
    std::string liggghts_dir;        // write the LIGGGHTS inputs here ("" = no)
    int liggghts_every = 100;        // steps per row of the LIGGGHTS blade loads (in.ft4-test)
    bool quiet = false;              // no preparation progress
    // Overrides (key=value) of the timed part only: the prepared beds are the case's, so an
    // option of the engine can be compared on the same bits (docs/performance.md).
    std::vector<std::string> window_overrides;
    // Overrides of the whole case, the prepared bed included (part of the cache key): a smaller
    // bed for a quick check, e.g. particles.fill.count=300.
    std::vector<std::string> case_overrides;
};

// Steps through the run loop (run/run_loop.h, RunLoopSetup::timed); the blade's motion is its
// drive in the State (State::drives), the compiled Model is not changed.
// Returns the exit code (0, 2 bad input, 3 numerical failure, 130 interrupted). Results go to `out`.
int run_bench(const BenchOptions& options, std::ostream& out);

}  // namespace rheo
