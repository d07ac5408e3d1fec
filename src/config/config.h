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
#include "core/quat.h"
#include "core/vec3.h"
#include "particles/size_distribution.h"

namespace rheo {

struct MaterialConfig {
    std::string name;
    double youngs_modulus = 0;  // [Pa]     Y > 0
    double poisson_ratio = 0;   // [-]      -1 < nu < 0.5
    double density = 0;         // [kg/m^3] > 0
};

// Per material pair; no mixing (the paper's Table 1 gives each pair). The values are the
// [pairs.A-B] keys of the contact model table (contact/models.h kPairKeys), at its defaults
// unless the case or the default pair table (config/load_config.h default_pairs) says otherwise.
struct PairConfig : PairKeys {
    std::string a, b;                     // material names (order-insensitive)
    PairConfig() : PairKeys(contact_table().defaults()) {}
    PairConfig(std::string name_a, std::string name_b) : PairConfig() {
        a = std::move(name_a);
        b = std::move(name_b);
    }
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

// One segment of a mesh body's prescribed motion (docs/config.md, [[meshes.motion]]).
enum class MotionKind { move, helix, pause };

struct MotionSegmentConfig {
    MotionKind kind = MotionKind::move;
    std::string label;           // free text carried into outputs (e.g. "test", "conditioning")
    double duration = 0;         // [s]  (move, pause; helix if distance/to_height not given)
    Vec3 velocity;               // [m/s] move: velocity of the body origin
    double angular_velocity = 0; // [rad/s] move: rotation rate about the body axis
    bool down = true;            // helix: traverse direction along -axis (down) or +axis (up)
    double tip_speed = 0.1;      // [m/s] helix: blade tip speed v_tip = omega R
    double helix_angle_deg = -5; // [deg] helix: tan(alpha) = v_axial / v_tip, signed (FT4 sense)
    double distance = 0;         // [m]  helix: axial travel (> 0), or
    double to_height = 0;        // [m]  helix: target height of the body origin along the axis
    bool has_to_height = false;
};

// A load-controlled mesh body ([meshes.servo], docs/config.md, docs/mesh.md "Servo bodies").
struct ServoConfig {
    bool enabled = false;
    double stress = 0;             // [Pa] target normal stress
    double area = 0;               // [m^2]; 0: pi R^2, R the body's largest radius about its axis
    double max_speed = 0.01;       // [m/s]
    double gain = 1.0;             // [-]
    double ramp_time = 0;          // [s]
    double omega = 0;              // [rad/s]
};

// A triangle-mesh body: the FT4 blade, a vessel given as a mesh, or any STL.
struct MeshConfig {
    std::string name;
    std::string preset = "none";   // "ft4-48mm", "ft4-23.5mm", "ft4-vessel-25mm", ... or "none"
    std::string stl;               // STL file (relative to the case file) when preset = "none"
    double scale = 1.0;            // STL length unit [m] (1e-3 for mm)
    double blade_diameter = 0;     // [m] blade presets: override the tip diameter (scales all);
                                   // vessel preset: the bore
    double vessel_height = 0;      // [m] vessel preset: wall height
    double vessel_floor_z = 0;     // [m] vessel preset: floor height
    int blade_count = 2;           // blade presets: number of arms
    std::string material = "blade";
    Vec3 position;                 // [m] world position of the mesh origin at t = 0
    Vec3 axis{0, 0, 1};            // rotation axis through the origin (world)
    bool two_sided = false;        // contacts from both sides of each triangle (open sheets)
    std::vector<MotionSegmentConfig> motion;
    ServoConfig servo;             // [meshes.servo]: load-controlled instead of `motion`
    // FT4 module heads (presets "ft4-piston", "ft4-wall-head", "ft4-shear-head": mesh/ft4_heads.h,
    // added by the module program presets); the diameter is blade_diameter.
    double head_thickness = 0;     // [m] disc thickness
    int vanes = 0;                 // shear head
    double vane_height = 0, vane_thickness = 0, vane_inner_radius = 0;  // [m] shear head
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

// A user clump template: member spheres (any frame; compile() moves them to the principal frame).
struct TemplateConfig {
    std::string name;
    std::vector<Vec3> offsets;    // [m]
    std::vector<double> radii;    // [m]
    std::string file;             // CSV with columns x,y,z,r (instead of spheres)
    double scale = 1.0;           // length unit of the file / the spheres, in m
    double sphericity = -1;       // ideal-shape sphericity to report (< 0: none)
    std::string where;            // key path for messages
};

// One explicitly placed clump.
struct ClumpConfig {
    std::string shape;            // built-in (cylinder, cube, tetrahedron, sphere) or a template name
    double diameter = 0;          // [m] volume-equivalent diameter; 0 = the template's own size
    Vec3 position, velocity, angular_velocity;  // centre of mass (world)
    Quat orientation;             // principal frame -> world
    std::string material;
    std::string where;
};

// What a generator (random placement, FT4 fill) makes: spheres of a size distribution, or
// clumps of one shape (monosized: one volume-equivalent diameter).
struct PopulationConfig {
    std::string shape = "sphere";   // "sphere" = plain spheres; else a clump shape/template
    SizeDistribution size;          // diameters (volume-equivalent for clumps) [m]
    std::string where;              // key path of the size table (messages)
};

enum class RegionKind { box, cylinder };

struct RandomFillConfig {
    bool enabled = false;
    RegionKind region = RegionKind::box;
    Vec3 box_min, box_max;                 // [m] box region (centres stay radius inside)
    double center_x = 0, center_y = 0;     // [m] cylinder region
    double cylinder_radius = 0;            // [m]
    double z_min = 0, z_max = 0;           // [m]
    int count = 0;                         // number of particles (spheres or clumps)
    double radius = 0;                     // [m] monosized spheres (size.kind = mono)
    PopulationConfig population;           // shape and size distribution
    int max_attempts = 1000;               // placement tries per particle before giving up
};

struct CoarseGrainConfig {
    double scale = 1.0;                    // s >= 1; 1 = off
    std::string cohesion = "bond_number";  // bond_number (k x s) | stress (k unchanged)
};

struct ParticlesConfig {
    std::string material = "particle";     // default material of generated particles
    std::vector<SphereConfig> spheres;
    std::vector<TemplateConfig> templates;
    std::vector<ClumpConfig> clumps;
    std::string clump_damping_mass = "body";  // body | member
    CoarseGrainConfig coarse_grain;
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
    bool simd = true;               // four-lane pair kernel where the CPU has AVX2 (same bits)
    Vec3 gravity{0, 0, -9.81};      // [m/s^2]
};

struct ContactConfig {
    ContactModels models;
    bool limit_force = false;
    bool tangential_damping = true;
    bool tangential_reduce = false;
    double mesh_coplanar_tolerance = 1e-9;  // [-] mesh triangles with n1.n2 >= 1 - this are coplanar
    // Mesh contact semantics (docs/config.md, docs/validation-liggghts.md): "rheodem" or
    // "liggghts", the preset of the three keys below (and of mesh_coplanar_tolerance's default).
    std::string mesh_semantics = "rheodem";
    bool mesh_liggghts_features = false;  // mesh_features = "liggghts": every active feature a contact
    bool mesh_rolling_relative = true;    // mesh_rolling_spin = "relative": rolling rate w_i - w_wall
    bool mesh_rolling_reaction = true;    // the rolling couple's reaction is part of the body torque
};

struct NeighborConfig {
    double skin = 0;                 // [m] > 0; 0 = 0.1 x the smallest particle diameter... see docs
    double skin_fraction = 0.25;     // [-] skin = fraction x smallest radius when skin is not given
    int capacity_per_particle = 24;  // average neighbour-list entries per particle (half list)
    int mesh_contacts_per_particle = 8;  // mesh-triangle contacts one particle may have at once
    int sort_interval = 1000;        // steps between spatial re-sorts of the particles; 0 = off
};

struct OutputConfig {
    double series_interval = 0;     // [s] series.csv row interval; 0 = 200 rows over the run
    double vtk_interval = 0;        // [s] ParaView snapshots; 0 = off
    bool vtk_binary = true;         // base64 binary arrays (false: ASCII)
    double checkpoint_interval = 0; // [s] simulated time between checkpoints; 0 = off
    double checkpoint_wall_interval = 600;  // [s] wall time between checkpoints; 0 = off
};

struct ChecksConfig {
    double max_initial_overlap = 0.05;  // [-] of the smaller radius; deeper is bad input
    double max_overlap = 0.5;           // [-] of the smaller radius during the run: blow-up
    double max_speed = 100.0;           // [m/s] speed bound: blow-up
    double domain_margin = 0.5;         // [m] the domain is the initial extent grown by this
    bool allow_fast_blade = false;      // blade tip or axial speeds above 1 m/s (else bad input)
};

// Filling the vessel for an FT4 test (issue 5): spheres placed at random without overlap in a tall
// cylinder above the floor, then left to fall and settle.
struct FillConfig {
    bool enabled = false;
    int count = 0;                  // spheres (one of count, mass, bed_height)
    double mass = 0;                // [kg]
    double bed_height = 0;          // [m] target settled bed height
    double packing_fraction = 0.58; // [-] assumed settled solid fraction for mass/bed_height -> count
    double insertion_fraction = 0.25;// [-] solid fraction of the random insertion region
    double diameter = 0;            // [m] sphere diameter (mean of the size distribution)
    PopulationConfig population;    // shape and size distribution
    bool cohesion = false;          // cohesion on while filling (false: switched on after settling)
    double settle_speed = 2e-3;     // [m/s] settled when the RMS particle speed falls below this
    double settle_min_time = 0.05;  // [s]
    double settle_max_time = 3.0;   // [s] give up settling (reported) after this
};

// compress, consolidate, shear, wall_shear: the load-controlled steps of the FT4 modules
// (compressibility, shear cell, wall friction; docs/ft4.md section 12, run/module_steps.h).
enum class ProgramStepKind { fill, settle, condition, split, test, traverse, pause, compress, consolidate, shear, wall_shear };

struct ProgramStepConfig {
    ProgramStepKind kind = ProgramStepKind::test;
    std::string label;
    bool down = true;               // traverse direction
    double tip_speed = 0.1;         // [m/s]
    double helix_angle_deg = -5;    // [deg]
    double start_height = -1;       // [m] tip height above the floor; < 0: automatic (bed top + clearance)
    double stop_height = -1;        // [m] < 0: program.stop_height (down) / automatic (up)
    double duration = 0;            // [s] pause
    int test_number = 0;            // FT4 test number (1..11) for test steps, 0 otherwise
    bool return_up = true;          // test steps: the blade returns upward (measured, "test-up")
    // Module steps: the normal stress of the step [Pa] (compress, consolidate, wall_shear: the
    // head's target; shear: the shear point's normal stress, 0 for the initial pre-shear alone).
    double stress = 0;
};

// The heads of the FT4 modules (docs/ft4.md section 12): generated meshes (mesh/ft4_heads.h).
// Every geometry value is an unverified FT4 value.
struct HeadsConfig {
    double piston_diameter = 0;       // [m] vented piston; 0 = the bore - 0.5 mm
    double piston_thickness = 2e-3;   // [m]
    double shear_head_diameter = 0;   // [m] 0 = the bore - 1 mm (24 mm head of the 25 mm vessel)
    double shear_disc_thickness = 2e-3;  // [m]
    int vanes = 18;                   // radial vanes under the disc
    double vane_height = 5e-3;        // [m] below the disc face (default 10/48 of the head diameter)
    double vane_thickness = 0.5e-3;   // [m]
    double vane_inner_radius = 0;     // [m] 0 = 1/8 of the head radius (3 of 24 mm on the 48 mm head)
    double wall_head_diameter = 0;    // [m] 0 = the bore - 1 mm
    double wall_head_thickness = 2e-3;// [m]
    std::string wall_material = "blade";  // the coupon's material ([materials])
    std::string material = "blade";   // the piston's and the shear head's material
};

// The load control of the heads (model/motion.h ServoDrive) and the samples the steps take.
struct ModuleServoConfig {
    double max_speed = 0.02;          // [m/s]
    double gain = 1.0;                // [-]
    double ramp_time = 0.05;          // [s] 0 -> stress; a step from sigma_a to sigma_b ramps over (b - a)/b of it
    double clearance = 5e-4;          // [m] the head face is placed this far above the bed top
    double sample_interval = 1e-3;    // [s] one sample (means of the step values) per interval
};

// A head held at a normal stress until the bed height is steady (compress, consolidate, and the
// loading before each shear and wall-shear rotation).
struct HoldConfig {
    double steady_rate = 2e-4;        // [m/s] |dh/dt| over steady_window below this: steady
    double steady_window = 0.02;      // [s]
    double min_hold = 0.05;           // [s]
    double max_hold = 1.0;            // [s] steady = false when reached
    double stress_tolerance = 0.1;    // [-] and the window's mean stress within this fraction of the target
};

struct CompressibilityConfig {
    std::vector<double> stresses{500, 1000, 2000, 4000, 6000, 8000, 10000, 12000, 15000};  // [Pa]
};

struct ShearCellConfig {
    double pre_shear_stress = 9000;   // [Pa]
    std::vector<double> stresses{7000, 6000, 5000, 4000, 3000};  // [Pa] shear points, each < pre_shear_stress
    bool consolidate = true;          // piston at pre_shear_stress, then the split (ft4-modules.md section 0)
    double rotation_speed = 0.5;      // [rad/s] (the FT4's 18 deg/min is too slow for DEM)
    double steady_window_deg = 4;     // [deg] pre-shear: plateau test over this rotation
    double steady_tolerance = 0.05;   // [-] |mean(2nd half) - mean(1st half)| / mean over the window
    double min_angle_deg = 4;         // [deg] pre-shear rotation before the plateau test
    double max_angle_deg = 30;        // [deg] pre-shear gives up (steady = false)
    double relax_time = 0.02;         // [s] at sigma_i, not rotating, before the shear
    double failure_drop = 0.05;       // [-] failure: tau (smoothed) falls this fraction below its running maximum
    double failure_window_deg = 1;    // [deg] smoothing of tau for the failure test
    double max_failure_angle_deg = 15;// [deg] the shear ends here (failed = false)
    // The bury before the first load (docs/ft4.md 12.3): the head driven down at bury_speed until
    // its vane tips are bury_depth below the bed top or the normal stress reaches bury_max_stress.
    bool bury = true;
    double bury_depth = 5e-3;         // [m] default: the vane height (the disc face at the bed top)
    double bury_speed = 0.01;         // [m/s]
    double bury_max_stress = 27000;   // [Pa] the bury also ends at this normal stress (default 3 x pre_shear_stress)
    double bury_rotation_speed = 0.5; // [rad/s] the head turns while it descends (default rotation_speed)
};

struct WallFrictionConfig {
    std::vector<double> stresses{15000, 12000, 9000, 6000, 3000};  // [Pa], descending
    bool consolidate = true;          // piston at the first stress, then the split
    double rotation_speed = 0.5;      // [rad/s]
    double slide_angle_deg = 12;      // [deg] rotation at each stress
    double average_from_deg = 6;      // [deg] tau_w averaged from this angle of the step to its end
};

struct ProgramConfig {
    std::string preset = "none";    // none | paper | stability-variable-flow-rate | specific-energy | custom
                                    // | compressibility | shear-cell | wall-friction
    double start_clearance = 0.002; // [m] gap between the bed top and the blade tip at a traverse start
    double stop_height = 0.004;     // [m] lowest tip height above the floor (unverified FT4 value)
    double test_tip_speed = 0.1;    // [m/s]
    double test_helix_angle_deg = -5;
    double up_helix_angle_deg = 5;  // upward traverses (test cycle return, SE)
    double conditioning_tip_speed = 0.06;        // unverified FT4 value
    double conditioning_helix_angle_deg = 5;     // slicing sense
    int conditioning_cycles = 1;    // before the split and before each test
    double split_height = 0;        // [m] 0 = the vessel preset's nominal volume height
    int stability_tests = 7;
    std::vector<double> vfr_tip_speeds{0.1, 0.07, 0.04, 0.01};
    int se_tests = 7;               // specific-energy preset: test cycles; SE from the last two up traverses
    double pause = 0;               // [s] pause after each traverse
    double row_spacing = 2.5e-4;    // [m] traverse CSV row spacing in blade height
    // Instrument limits on the row-mean |F| and |T| of a traverse (unverified FT4 values): one
    // reached ends the traverse and the program (docs/ft4.md section 10).
    double max_force = 50.0;        // [N] axial
    double max_torque = 0.9;        // [N m]
    std::vector<ProgramStepConfig> steps;  // expanded program (presets fill this in)
    // The FT4 modules (presets compressibility, shear-cell, wall-friction; docs/ft4.md section 12).
    HeadsConfig heads;
    ModuleServoConfig servo;
    HoldConfig hold;
    CompressibilityConfig compressibility;
    ShearCellConfig shear_cell;
    WallFrictionConfig wall_friction;
};

struct BladeConfig {
    std::string preset = "none";    // none | auto | ft4-23.5mm | ft4-48mm | stl
};

struct Config {
    std::string source;            // the case file path (for messages)
    RunConfig run;
    ContactConfig contact;
    std::vector<MaterialConfig> materials;
    std::vector<PairConfig> pairs;
    std::vector<WallConfig> walls; // explicit walls plus those the vessel preset adds
    std::vector<MeshConfig> meshes;// mesh bodies (blade, mesh vessel, STL)
    ParticlesConfig particles;
    NeighborConfig neighbor;
    OutputConfig output;
    ChecksConfig checks;
    FillConfig fill;
    ProgramConfig program;
    double vessel_diameter = 0;    // [m] of the [vessel] (0: none)
    double vessel_floor_z = 0;     // [m]
    double vessel_nominal_height = 0;  // [m] split height of the preset (25 mL / 160 mL)
    bool vessel_height_given = false;
    // Suspicious but valid input found while reading (a [pairs] key no selected model reads):
    // compile() passes them on with its own (CompiledCase::warnings, summary.json "warnings").
    std::vector<std::string> warnings;
};

}  // namespace rheo
