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

#include "config/config.h"
#include "model/model.h"

namespace rheo {

void write_liggghts_inputs(const std::string& dir, const Config& config, const Model& m,
                           const ParticleSet& particles, int blade, std::int64_t steps);

}  // namespace rheo
