// ft4_case.h: what the bench and the LIGGGHTS export read off an FT4 case: its blade, its first
// test step's helix, the case compiled on a saved bed (use_bed, also `rheodem run --from-bed`'s),
// and the bed's top.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "config/config.h"
#include "model/model.h"
#include "state/state.h"

namespace rheo {

struct TestHelix {
    double tip_speed = 0.1;     // [m/s]
    double angle_deg = -5.0;    // [deg]
    double start_height = -1;   // [m] above the floor; < 0: bed top + program.start_clearance
    double stop_height = -1;    // [m] above the floor; < 0: program.stop_height
};

// The first "test" step of the program (the defaults above when there is none).
TestHelix first_test_helix(const Config& c);

// Index of the mesh body named "blade"; InputError naming `source` when there is none.
int blade_index(const Model& m, const std::string& source);

// Replaces every particle source of the case by the saved bed file `bed` (its fill settings
// still size the vessel, so the geometry is the one the bed was prepared in): `--from-bed`.
void use_bed(Config& c, const std::string& bed);

// The case read with its overrides and its particles replaced by the bed file, as
// `rheodem run --from-bed` does, and compiled (immutable: a driver moves the blade by its drive
// in the State, State::drives).
struct CaseOnBed {
    Config config;
    const CompiledCase compiled;
};
CaseOnBed compile_with_bed(const std::string& case_path, const std::string& bed,
                           const std::vector<std::string>& overrides = {});

// Highest sphere top inside the bore [m, absolute z] (floor_z for an empty bed).
double bed_top(const State& s, double floor_z, double vessel_r);

// The case's first downward test traverse from its bed (`particles`, as compiled into `m`): the
// blade (mesh body `blade`) from the start height (the step's, or bed top + program.start_clearance)
// at angle 0 down the test helix to the stop height, as `rheodem run --from-bed` drives it;
// `rheodem export-liggghts` and `rheodem bench` both take it from here. Heights [m] above the
// floor; InputError naming `source` when the traverse would not go down.
struct TestTraverse {
    double bed_top = 0;       // [m] above the floor
    double start_height = 0;  // [m] tip height at the first step
    double stop_height = 0;   // [m] tip height after the last step (to rounding of the step count)
    std::int64_t steps = 0;
    double axial_speed = 0;   // [m/s]
    Motion drive;             // the blade's: start pose and the helix segment
};
TestTraverse first_test_traverse(const Config& c, const Model& m, const ParticleSet& particles, int blade,
                                 const std::string& source);

}  // namespace rheo
