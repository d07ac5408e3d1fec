// config.h: the case, as plain structs with SI units and defaults.
//
// A Config is what a case file says after defaults are filled in and values are range-checked
// (config/load_config.cpp). It is plain data: compile() (model/compile.cpp) turns it into the
// immutable Model, deriving everything the step needs. Every field maps to one dotted key of the
// case file, listed with unit, default and allowed range in docs/config.md.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "contact/models.h"
#include "core/vec3.h"

namespace rheo {

struct MaterialConfig {
    std::string name;
    double youngs_modulus = 0;  // [Pa]     Y > 0
    double poisson_ratio = 0;   // [-]      -1 < nu < 0.5
    double density = 0;         // [kg/m^3] > 0
};

// Per material pair; no mixing (the paper's Table 1 gives each pair).
struct PairConfig {
    std::string a, b;                     // material names (order-insensitive)
    double restitution = 0.5;             // [-]      0 < e <= 1
    double friction = 0.5;                // [-]      mu >= 0
    double rolling_friction = 0.0;        // [-]      mu_r >= 0
    double rolling_damping = 0.3;         // [-]      eta_r >= 0 (epsd, epsd3)
    double rolling_stiffness = 2.25;      // [-]      k_rs > 0 (epsd3)
    double cohesion_energy_density = 0.0; // [J/m^3]  k >= 0 (sjkr, sjkr2)
    double surface_energy = 0.0;          // [J/m^2]  gamma >= 0 (jkr)
};

enum class WallKind { plane, cylinder };

// An analytic wall. Plane: infinite, particles live on the side the normal points to.
// Cylinder: inner surface of a finite vertical (z) cylinder, particles inside.
struct WallConfig {
    std::string name;
    WallKind kind = WallKind::plane;
    std::string material;
    Vec3 point;              // [m] plane: a point on it
    Vec3 normal{0, 0, 1};    // [-] plane: normal towards the particles (normalised in compile)
    Vec3 velocity;           // [m/s] plane: in-plane velocity of the wall surface (shear)
    double center_x = 0;     // [m] cylinder axis position
    double center_y = 0;     // [m]
    double radius = 0;       // [m] cylinder inner radius
    double z_min = 0;        // [m] cylinder extent
    double z_max = 0;        // [m]
};

struct SphereConfig {  // one explicitly listed particle
    Vec3 position, velocity, angular_velocity;
    double radius = 0;
    std::string material;
};

struct ParticleFileConfig {
    std::string path;        // CSV or whitespace text with a header naming the columns
    double scale = 1.0;      // multiplies positions and radii (e.g. 1e-3 for a file in mm)
};

struct LatticeConfig {
    bool enabled = false;
    Vec3 origin;                     // [m] centre of the first sphere
    std::array<int, 3> count{0, 0, 0};
    double spacing = 0;              // [m] centre-to-centre; default 2 radius (touching)
    double radius = 0;               // [m]
    double jitter = 0;               // [-] random offset, as a fraction of (spacing - 2 radius)
};

enum class RegionKind { box, cylinder };

struct RandomFillConfig {
    bool enabled = false;
    RegionKind region = RegionKind::box;
    Vec3 box_min, box_max;                 // [m] box region (centres stay radius inside)
    double center_x = 0, center_y = 0;     // [m] cylinder region
    double cylinder_radius = 0;            // [m]
    double z_min = 0, z_max = 0;           // [m]
    int count = 0;                         // number of spheres
    double radius = 0;                     // [m]
    int max_attempts = 1000;               // placement tries per sphere before giving up
};

struct ParticlesConfig {
    std::string material = "particle";     // default material of generated particles
    std::vector<SphereConfig> spheres;
    std::vector<ParticleFileConfig> files;
    LatticeConfig lattice;
    RandomFillConfig random;
    Vec3 initial_velocity;                 // [m/s] added to generated particles (lattice, random)
};

struct RunConfig {
    std::uint64_t seed = 1;
    double dt = 0;                  // [s] > 0; 0 = from rayleigh_fraction
    double rayleigh_fraction = 0.2; // [-] dt = fraction * T_R when dt is not given
    double duration = 0;            // [s] simulated time to run (run.duration or run.steps)
    std::int64_t steps = 0;         // number of steps (if > 0, overrides duration)
    int threads = 0;                // 0 = all cores
    Vec3 gravity{0, 0, -9.81};      // [m/s^2]
};

struct ContactConfig {
    ContactModels models;
    bool limit_force = false;
    bool tangential_damping = true;
    bool tangential_reduce = false;
};

struct NeighborConfig {
    double skin = 0;                 // [m] > 0; 0 = 0.1 x the smallest particle diameter... see docs
    double skin_fraction = 0.25;     // [-] skin = fraction x smallest radius when skin is not given
    int capacity_per_particle = 24;  // average neighbour-list entries per particle (half list)
};

struct OutputConfig {
    double series_interval = 0;     // [s] series.csv row interval; 0 = 200 rows over the run
    double vtk_interval = 0;        // [s] ParaView snapshots; 0 = off
    bool vtk_binary = true;         // base64 binary arrays (false: ASCII)
};

struct ChecksConfig {
    double max_initial_overlap = 0.05;  // [-] of the smaller radius; deeper is bad input
    double max_overlap = 0.5;           // [-] of the smaller radius during the run: blow-up
    double max_speed = 100.0;           // [m/s] speed bound: blow-up
};

struct Config {
    std::string source;            // the case file path (for messages)
    RunConfig run;
    ContactConfig contact;
    std::vector<MaterialConfig> materials;
    std::vector<PairConfig> pairs;
    std::vector<WallConfig> walls; // explicit walls plus those the vessel preset adds
    ParticlesConfig particles;
    NeighborConfig neighbor;
    OutputConfig output;
    ChecksConfig checks;
};

}  // namespace rheo
