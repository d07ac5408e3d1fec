// particle_sources.h: the initial particles of a case, from explicit lists, particle files and
// generators (lattice, random non-overlapping placement). Called by compile().
#pragma once

#include <functional>
#include <string>

#include "config/config.h"
#include "model/clump_library.h"
#include "model/model.h"

namespace rheo {

// Resolves a material name to its index; throws InputError naming `where` if unknown.
using MaterialLookup = std::function<int(const std::string& name, const std::string& where)>;

// Finds the compiled clump shape of a bed file row: (shape name, shape_diameter) -> index.
using ShapeLookup = std::function<int(const std::string& name, double diameter, const std::string& where)>;

// Appends every particle the case describes, in order: spheres, files, clumps, lattice, random.
// Random placement avoids all particles placed before it (clumps by their bounding sphere) and
// gives clumps uniformly random orientations. Uses config.run.seed. Clump shapes are compiled
// into `lib` on first use.
void build_particles(const Config& config, const MaterialLookup& lookup, ClumpLibrary& lib,
                     ParticleSet& out);

// Reads a particle file (CSV or whitespace separated, '#' comments, a header naming the columns:
// x y z and radius or diameter required; id, material, vx vy vz, wx wy wz optional), scaling
// lengths by `scale`. Relative paths are resolved by the caller.
// With a `shape` column (bed files with clumps, io/bed_file.h) rows whose shape is not "-" are
// clumps, resolved by `shapes` (required then).
void read_particle_file(const std::string& path, double scale, const MaterialLookup& lookup,
                        int default_material, ParticleSet& out, const ShapeLookup& shapes = {});

}  // namespace rheo
