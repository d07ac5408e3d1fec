// coarse_grain.h: grain coarsening (particles s times larger than the real ones), off by default.
//
// Each coarse grain stands for s^3 real particles of the same material. Under the scaling below a
// binary collision of coarse grains is the geometrically similar image of a real one at the same
// impact speed (overlap / radius, restitution, friction angle unchanged), and the granular Bond
// number (cohesive force / weight) is kept when `cohesion = bond_number` (docs/particles.md):
//   diameter x s;  density, Young's modulus, Poisson ratio, restitution, sliding and rolling
//   friction coefficients unchanged (Hertz stiffness ~ E sqrt(R delta) then grows ~ s);
//   SJKR cohesion energy density k: F = k A with A ~ s^2, weight ~ s^3:
//     bond_number: k x s   (Bond number kept)
//     stress:      k x 1   (cohesive force ~ s^2, i.e. cohesive stress kept; Thakur et al. 2016)
//   derived: particle count x s^-3, Rayleigh / Hertz time step x s.
// s = 1 returns the input unchanged.
#pragma once

#include <string>

namespace rheo {

struct GrainParameters {
    double diameter = 0.0;                 // [m]
    double density = 0.0;                  // [kg/m^3]
    double youngs_modulus = 0.0;           // [Pa]
    double poisson_ratio = 0.0;
    double restitution = 0.0;
    double friction = 0.0;                 // sliding
    double rolling_friction = 0.0;
    double cohesion_energy_density = 0.0;  // SJKR k [J/m^3]
};

enum class CohesionScaling { bond_number, stress };

struct CoarseGrained {
    GrainParameters parameters;
    double count_factor = 1.0;      // coarse grains per real particle: s^-3
    double time_step_factor = 1.0;  // coarse / real critical time step: s
};

// Throws InputError naming `key` when s is not finite or s < 1.
CoarseGrained coarse_grain(const GrainParameters& real, double s,
                           CohesionScaling cohesion = CohesionScaling::bond_number,
                           const std::string& key = "particles.coarse_grain.scale");

}  // namespace rheo
