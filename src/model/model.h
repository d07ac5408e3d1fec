// model.h: the compiled, immutable description of a run (MuJoCo's mjModel).
//
// compile() (model/compile.cpp) turns a Config into a Model once: it validates, resolves material
// names to indices, precomputes every per-pair contact constant (PairParams), derives the time
// step and the neighbour skin, and picks the contact kernels for the selected models from the
// registry. Nothing in a Model changes during a run; every stage takes `const Model&`.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "config/config.h"
#include "config/range.h"
#include "contact/contact_types.h"
#include "contact/models.h"
#include "core/quat.h"
#include "core/vec3.h"
#include "model/clump_shape.h"
#include "model/mesh_body.h"

namespace rheo {

struct State;

struct Wall {
    std::string name;
    WallKind kind = WallKind::plane;
    int material = 0;        // index into Model::material_*
    Vec3 point;              // [m] plane point
    Vec3 normal{0, 0, 1};    // [-] plane unit normal, towards the particles
    Vec3 velocity;           // [m/s] plane surface velocity
    double center_x = 0, center_y = 0, radius = 0, z_min = 0, z_max = 0;  // cylinder [m]
};

struct Model {
    // ---- run options
    double dt = 0;                 // [s] time step
    double rayleigh_time = 0;      // [s] T_R of the softest/smallest particle material
    std::int64_t steps = 0;        // number of steps to run
    Vec3 gravity;                  // [m/s^2]
    int threads = 1;               // OpenMP threads for the step
    bool simd = true;              // four-lane pair kernel when available (dynamics/contact_forces)
    std::uint64_t seed = 1;

    // ---- contact
    ContactModels models;
    int history_stride = 0;        // doubles of history per contact (all sub-models)
    std::vector<double> history_mirror;  // (history_stride) sign of a slot when i, j swap
    bool limit_force = false;

    // ---- materials (n_materials entries) and pairs (n_materials^2, symmetric)
    int n_materials = 0;
    std::vector<std::string> material_name;
    std::vector<double> material_youngs;   // [Pa]
    std::vector<double> material_poisson;  // [-]
    std::vector<double> material_density;  // [kg/m^3]
    std::vector<PairParams> pair_params;   // [a * n_materials + b]
    std::vector<char> pair_defined;        // 1 where the case (or defaults) defines the pair
    const PairParams& pair(int a, int b) const { return pair_params[a * n_materials + b]; }

    // ---- walls
    std::vector<Wall> walls;

    // ---- mesh bodies (blade, mesh walls)
    std::vector<MeshBody> meshes;
    int mesh_slots = 8;            // mesh contacts one particle may hold at once

    // ---- multisphere clump templates (particles/clump_template.h, compiled)
    std::vector<ClumpShape> clump_shapes;
    ClumpDampingMass clump_damping_mass = ClumpDampingMass::body;

    // ---- neighbour search
    double skin = 0;               // [m] Verlet skin; rebuild when a particle moved > skin/2
    double interaction_range = 0;  // [m] largest separation at which a contact may still act
    int capacity_per_particle = 24;
    int sort_interval = 1000;     // steps between spatial re-sorts (collide/spatial_sort.h); 0 = off

    // ---- checks and output
    ChecksConfig checks;
    Vec3 domain_lo, domain_hi;     // [m] a particle outside this box is a numerical failure
    OutputConfig output;

};

// One clump to create: a shape (Model::clump_shapes) at a pose.
struct ClumpInit {
    int shape = 0;
    Vec3 position, velocity, angular_velocity;  // centre of mass [m], [m/s], [rad/s] (world)
    Quat orientation;                           // body (principal) frame -> world
    // Angular momentum about the centre of mass [kg m^2/s] (world): when set (a saved bed), it is
    // used as is and angular_velocity is ignored, so a reloaded clump continues bit-identically.
    bool has_angular_momentum = false;
    Vec3 angular_momentum;
    int material = 0;
    std::int64_t id = 0;
};

// Initial particles, as compile() resolved them from the case (lists, files, generators):
// free spheres, and clumps whose member spheres make_state() appends after them.
struct ParticleSet {
    std::vector<Vec3> position, velocity, angular_velocity;
    std::vector<double> radius;
    std::vector<int> material;
    std::vector<std::int64_t> id;
    std::vector<ClumpInit> clumps;
    std::size_t size() const { return radius.size(); }  // free spheres
    void add(const Vec3& x, const Vec3& v, const Vec3& w, double r, int mat, std::int64_t ident) {
        position.push_back(x);
        velocity.push_back(v);
        angular_velocity.push_back(w);
        radius.push_back(r);
        material.push_back(mat);
        id.push_back(ident);
    }
};

struct CompiledCase {
    Model model;
    ParticleSet particles;
    std::vector<std::string> warnings;  // e.g. dt above 0.3 T_R
};

// Validates and derives. Throws InputError (exit 2) naming the key, value and allowed range.
CompiledCase compile(const Config& config);

// The most time steps a run (or one phase of an FT4 program) may ask for: more cannot finish
// (and would overflow the step counters' arithmetic).
inline constexpr double kMaxRunSteps = plausible::kMaxSteps;  // config/range.h

// The contact constants of one material pair: the pair's [pairs] keys (contact/models.h) and
// the mixed elastic constants, beta from the restitution, the [contact] switches.
PairParams make_pair_params(const MaterialConfig& a, const MaterialConfig& b, const PairConfig& pc,
                            const ContactConfig& cc);

// Rayleigh time step T_R = pi R sqrt(rho/G) / (0.1631 nu + 0.8766), G = Y / (2 (1 + nu)).
double rayleigh_time(double radius, double youngs, double poisson, double density);

}  // namespace rheo
