// read_population.h: the case keys of particle populations (docs/config.md "Particle
// populations"): size distributions of generated particles, clump templates, explicitly placed
// clumps, the clump damping mass and grain coarsening. Called by load_config.cpp.
#pragma once

#include <string>

#include "config/config.h"
#include "config/toml_reader.h"

namespace rheo {

// A generator's shape and sizes, from `shape` and either a single size (`size_key`: "radius" or
// "diameter", handled by the caller and passed as `mono_diameter` > 0) or a [SECTION.size] table.
// `size_required`: error if neither is given.
PopulationConfig read_population(const Section& s, double mono_diameter, bool size_required);

// [[particles.templates]], [[particles.clumps]], particles.clump_damping_mass,
// [particles.coarse_grain].
void read_clump_keys(const Section& particles, ParticlesConfig& pc);

// A size distribution with every length multiplied by `factor` (coarse graining).
SizeDistribution scaled(const SizeDistribution& d, double factor);

// Mean volume of one generated particle [m^3] (spheres: pi/6 E[d^3]; clumps: the union volume of
// the template at its volume-equivalent diameter) and the radius of the sphere that bounds one
// (the largest sphere, or the clump's bounding sphere) [m].
double population_mean_volume(const PopulationConfig& p, const ParticlesConfig& pc);
double population_bounding_radius(const PopulationConfig& p, const ParticlesConfig& pc);

// Applies [particles.coarse_grain] to the generated populations and the cohesion of the pairs of
// the particle material (called after every key is read).
void apply_coarse_grain(Config& c);

}  // namespace rheo
