// scenarios.h: shared scenario builders for the engine-level tests.
//
// Every scenario goes through the real input path: it writes a TOML case string and builds the
// simulation with make_simulation_from_toml, then steps it with rheo::step. Builders:
//   * two-sphere impact along x (Chung & Ooi tests 1, 7, 8);
//   * sphere-on-plane impact, plane z = 0 with normal +z (tests 2-6);
//   * random dense packings of polydisperse spheres, optionally inside a box of six plane walls,
//     and a rotation helper that turns a whole scene (tests of conservation laws, neighbour list,
//     frame invariance, thread determinism).
// Units SI throughout. Numbers are written with 17 significant digits so that the TOML text
// round-trips every double exactly.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/vec3.h"
#include "run/simulation.h"

namespace rheo::scenarios {

// ---------------------------------------------------------------- threads

// Sets the OpenMP thread count for its lifetime and restores the previous one. Small scenes run
// on one thread: with a few particles the fork/join cost of a parallel region per stage
// dominates, and on a loaded machine spinning worker threads slow a step down by 10-100x.
class OmpThreads {
public:
    explicit OmpThreads(int n);
    ~OmpThreads();
    OmpThreads(const OmpThreads&) = delete;
    OmpThreads& operator=(const OmpThreads&) = delete;

private:
    int saved_;
};

// ---------------------------------------------------------------- TOML helpers

// A number with 17 significant digits (round-trips a double exactly).
std::string num(double v);
// "[x, y, z]" with 17 significant digits.
std::string vec(const Vec3& v);

struct Material {
    std::string name;
    double youngs = 0;    // [Pa]
    double poisson = 0;   // [-]
    double density = 0;   // [kg/m^3]
};

// A rigid wall material: E = 1e30 Pa, nu = 0, so that Y* = E_p / (1 - nu_p^2) to 1e-18 and
// G* is the particle's alone.
Material rigid_wall_material(const std::string& name = "wall");

// "[materials.NAME]" table.
std::string material_toml(const Material& m);
// "[pairs.A-B]" table with restitution and friction.
std::string pair_toml(const std::string& a, const std::string& b, double restitution,
                      double friction);
// "[run]" table with dt, gravity (steps is irrelevant: tests step by hand).
std::string run_toml(double dt, const Vec3& gravity = {});
// "[contact]" table.
std::string contact_toml(bool limit_force, bool tangential_damping = true);
// One "[[walls]]" plane.
std::string plane_wall_toml(const Vec3& point, const Vec3& normal, const std::string& material);
// One "[[particles.spheres]]".
std::string sphere_toml(const Vec3& x, const Vec3& v, const Vec3& w, double radius,
                        const std::string& material);

// ---------------------------------------------------------------- Hertz closed forms

// Elastic Hertz impact at relative normal speed v (benchmarks.md section 1.5).
struct HertzPrediction {
    double y_eff = 0;        // [Pa] E* = 1/((1-nu1^2)/E1 + (1-nu2^2)/E2)
    double r_eff = 0;        // [m]  R*
    double m_eff = 0;        // [kg] m*
    double k = 0;            // [N/m^1.5] (4/3) E* sqrt(R*)
    double max_overlap = 0;  // [m]  (5 m* V^2 / (4 k))^(2/5)
    double peak_force = 0;   // [N]  k delta_max^(3/2)
    double contact_time = 0; // [s]  2.868 (m*^2 / (R* E*^2 V))^(1/5)
};
HertzPrediction hertz_prediction(double y_eff, double r_eff, double m_eff, double v);

double effective_modulus(const Material& a, const Material& b);
double sphere_mass(const Material& m, double radius);

// ---------------------------------------------------------------- impact scenarios

// What one recorded impact gives. Normal force is the component of the contact force on body 1
// along the contact normal (positive = repulsive).
struct ImpactRecord {
    bool contact = false;      // the bodies touched
    bool separated = false;    // ... and separated again before max_steps
    double peak_force = 0;     // [N]  largest normal force sampled
    double max_overlap = 0;    // [m]  largest overlap sampled
    double contact_time = 0;   // [s]  first to last overlap, end points linearly interpolated
    std::int64_t steps = 0;    // steps taken
    std::int64_t contact_steps = 0;  // steps during which the pair/wall contact was touching
    // Final state (after separation, free flight) of body 1 and (pair impacts) body 2:
    Vec3 v1, w1, v2, w2;
};

// What both impacts below share: the pair's contact parameters, the step and the approach.
struct ImpactSettings {
    double restitution = 1.0, friction = 0.0;
    bool limit_force = false;
    bool tangential_damping = true;    // [contact] tangential_damping (LIGGGHTS default on)
    double dt = 0;                     // [s]
    double gap = -1;                   // [m]; < 0: 3 steps of approach
    std::int64_t max_steps = 2000000;
};

// Two spheres on the x axis: sphere 1 (index 0) on the left, sphere 2 on the right, gap between
// the surfaces `gap` (default: what they close in about three steps).
struct PairImpact : ImpactSettings {
    Material mat1, mat2;
    double r1 = 0, r2 = 0;             // [m]
    Vec3 v1, v2;                       // [m/s] initial centre velocities
    Vec3 w1, w2;                       // [rad/s] initial spins
};
ImpactRecord run_pair_impact(const PairImpact& c);

// Sphere (index 0) above the rigid plane z = 0 (normal +z), its lowest point `gap` above it.
struct WallImpact : ImpactSettings {
    Material sphere;
    Material wall = rigid_wall_material();
    double radius = 0;                 // [m]
    Vec3 velocity;                     // [m/s] v.z < 0
    Vec3 spin;                         // [rad/s]
};
ImpactRecord run_wall_impact(const WallImpact& c);

// ---------------------------------------------------------------- many-particle scenes

struct Plane {
    Vec3 point, normal;
};

struct Scene {
    std::vector<Vec3> x, v, w;
    std::vector<double> r;
    std::vector<Plane> walls;
    Vec3 gravity;
};

// A jittered simple-cubic packing of nx*ny*nz spheres starting at `origin`, lattice spacing
// `spacing`, radii uniform in r_mean*(1 +- r_spread), positions jittered by up to `jitter`
// (absolute, per component), velocities normal with standard deviation v_rms per component plus
// `drift`, spins normal with standard deviation w_rms. Deterministic in `seed`.
struct PackingSpec {
    int nx = 6, ny = 6, nz = 6;
    Vec3 origin;
    double spacing = 2e-3;
    double r_mean = 1e-3;
    double r_spread = 0.1;
    double jitter = 0;
    double v_rms = 0;
    Vec3 drift;
    double w_rms = 0;
    std::uint64_t seed = 1;
};
Scene random_packing(const PackingSpec& spec);

// Six inward-facing planes bounding [lo, hi].
std::vector<Plane> box_walls(const Vec3& lo, const Vec3& hi);

// Rotation matrix (rows) and its application.
struct Rotation {
    double m[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    Vec3 apply(const Vec3& a) const;
};
// A rotation by `angle` about the unit `axis` (Rodrigues).
Rotation rotation_about(const Vec3& axis, double angle);
// Rotates every position, velocity, spin, wall point and normal, and gravity.
Scene rotated(const Scene& s, const Rotation& q);

// Material and pair setup of a scene: one particle material "grain" and a rigid "wall".
struct SceneMaterial {
    Material grain{"grain", 1e7, 0.25, 2500};
    Material wall = rigid_wall_material();
    double restitution = 0.5, friction = 0.3;
    bool limit_force = false;
    double dt = 1e-6;
    double skin = 0;                   // [m]; 0 = engine default
    int capacity_per_particle = 24;
    int sort_interval = -1;            // [neighbor] sort_interval; < 0 = engine default
    std::string tangential = "history";
};
std::string scene_toml(const Scene& s, const SceneMaterial& m);
Simulation make_scene(const Scene& s, const SceneMaterial& m);

// ---------------------------------------------------------------- measurements

// Sum of the Hertz elastic energies (8/15) Y* sqrt(R*) delta^(5/2) over touching pairs and
// particle-plane contacts, from the current positions [J].
double hertz_potential_energy(const Simulation& sim);

// Sorted list of touching pairs (i < j, encoded i * n + j) from the neighbour list's touching
// flags, and by brute force over all pairs (overlap = R_i + R_j - |x_i - x_j| > 0).
std::vector<std::int64_t> touching_pairs_from_list(const State& s);
std::vector<std::int64_t> touching_pairs_brute_force(const State& s);

}  // namespace rheo::scenarios
