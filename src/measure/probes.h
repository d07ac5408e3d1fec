// probes.h: scalar measurements of the state, sampled by the run driver (MuJoCo sensors).
// Every sum runs serially in particle order, so values do not depend on the thread count.
#pragma once

#include <cstdint>
#include <vector>

#include "core/vec3.h"
#include "model/model.h"
#include "state/state.h"

namespace rheo {

struct EnergySample {
    double translational = 0;  // [J] sum 1/2 m v^2
    double rotational = 0;     // [J] sum 1/2 I w^2
};

// Free spheres and clumps (a clump counts once, 1/2 M V^2 and 1/2 w.L; its members not at all).
EnergySample kinetic_energy(const State& s);

// Mass of the particles [kg]: free spheres and clumps.
double total_mass(const State& s);

// Contacts interacting this step: particle pairs, particle-wall.
std::int64_t pair_contacts(const State& s);
std::int64_t wall_contacts(const State& s);

// Force of the particles on each wall this step [N] (minus the walls' force on the particles).
void wall_loads(const State& s, std::vector<Vec3>& out);

// Linear momentum sum m v [kg m/s] (free spheres and clumps).
Vec3 linear_momentum(const State& s);

// Diameter of every particle: free spheres 2 R, clumps their volume-equivalent diameter (of the
// union of the members) [m]. For the sampled size distribution in summary.json (particles/psd_stats.h).
std::vector<double> particle_diameters(const Model& m, const State& s);

// Highest particle top (z + R) [m]; -inf for no particles.
double bed_top(const State& s);

}  // namespace rheo
