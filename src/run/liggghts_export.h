// liggghts_export.h: the start of a bench window as LIGGGHTS 3.8 inputs (bench/liggghts/).
//
// Writes into `dir`: bed.data (read_data, atom_style granular: id type diameter density x y z,
// and the velocities and spins), blade.stl (the blade mesh at its start pose, world frame,
// metres, ASCII), materials.in (fix property/global per atom type, one type per material, in
// the model's material order) and params.in (dt, steps, vessel, blade motion, skin). The deck
// bench/liggghts/in.ft4-bench reads them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "config/config.h"
#include "model/model.h"

namespace rheo {

// `drive`: the blade's (mesh body `blade`'s) drive in the window, its start pose and its first
// segment (the helix); the Model's own motion of the blade is not read. `extra_params`: more
// `variable` lines appended to params.in.
void write_liggghts_inputs(const std::string& dir, const Config& config, const Model& m,
                           const ParticleSet& particles, int blade, const Motion& drive,
                           std::int64_t steps, const std::string& extra_params = "");

// `rheodem export-liggghts`: the first downward test traverse of the FT4 program case
// `case_path` (with `overrides`) started from the saved bed `bed`, as a run of the deck
// bench/liggghts/in.ft4-test: the inputs above with the blade at the test's start pose (tip at
// bed top + program.start_clearance, angle 0, as `rheodem run --from-bed` starts it), the
// number of steps to the stop height, the row interval `output_every` (steps) of the blade's
// load file, and DIR/test.json (heights, speeds, the tip radius and tan|alpha| that turn the
// LIGGGHTS loads into the FT4 energy; docs/validation-liggghts.md). Returns test.json's content.
nlohmann::ordered_json export_liggghts_test(const std::string& case_path,
                                            const std::vector<std::string>& overrides,
                                            const std::string& bed, const std::string& dir,
                                            int output_every);

}  // namespace rheo
