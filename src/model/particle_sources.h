// particle_sources.h: the initial particles of a case, from explicit lists, particle files and
// generators (lattice, random non-overlapping placement). Called by compile().
#pragma once

#include <functional>
#include <string>

#include "config/config.h"
#include "model/model.h"

namespace rheo {

// Resolves a material name to its index; throws InputError naming `where` if unknown.
using MaterialLookup = std::function<int(const std::string& name, const std::string& where)>;

// Appends every particle the case describes, in order: spheres, files, lattice, random.
// Random placement avoids all particles placed before it. Uses config.run.seed.
void build_particles(const Config& config, const MaterialLookup& lookup, ParticleSet& out);

// Reads a particle file (CSV or whitespace separated, '#' comments, a header naming the columns:
// x y z and radius or diameter required; id, material, vx vy vz, wx wy wz optional), scaling
// lengths by `scale`. Relative paths are resolved by the caller.
void read_particle_file(const std::string& path, double scale, const MaterialLookup& lookup,
                        int default_material, ParticleSet& out);

}  // namespace rheo
