// state.h: everything that changes during a run (MuJoCo's mjData), structure-of-arrays.
//
// make_state() allocates every array once, with explicit capacities; step() writes only here and
// never allocates. Arrays are grouped by what they depend on. Per-particle arrays have n entries;
// neighbour-list arrays have `capacity` entries of which nbr.start[n] are in use.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "model/model.h"

namespace rheo {

// Half neighbour list (pairs i < j) in CSR form, with per-entry contact history and results.
// Rows are sorted by j, so history is carried across rebuilds by merging old and new rows.
struct NeighborList {
    std::vector<std::int64_t> start;   // (n+1) first entry of row i
    std::vector<int> j;                // (capacity) partner of each entry, j > i
    std::vector<double> hist;          // (capacity x stride) contact history
    std::vector<char> touching;        // (capacity) 1 if the entry interacted this step
    // Per-entry results of the force pass (force on i; torques on i and j):
    std::vector<double> fx, fy, fz;    // [N]   (capacity)
    std::vector<double> ti_x, ti_y, ti_z;  // [N m] (capacity)
    std::vector<double> tj_x, tj_y, tj_z;  // [N m] (capacity)
    // Transposed index: for particle j, the entries (of rows i < j) whose partner is j.
    std::vector<std::int64_t> rev_start;   // (n+1)
    std::vector<std::int64_t> rev_entry;   // (capacity)
    // Back buffers for the rebuild (swapped with the above; same capacity).
    std::vector<std::int64_t> start_old;
    std::vector<int> j_old;
    std::vector<double> hist_old;
    std::vector<std::int64_t> row_count;   // (n) scratch for the rebuild
    std::int64_t capacity = 0;
    // Reference positions at the last build, for the skin criterion.
    std::vector<double> x0, y0, z0;        // [m] (n)
    std::int64_t builds = 0;               // number of builds so far
};

// Cell grid for the broad phase, rebuilt with the neighbour list (counting sort, deterministic).
struct CellGrid {
    double cell = 0;                     // [m] edge length
    Vec3 origin;                         // [m] corner of cell (0,0,0)
    int nx = 0, ny = 0, nz = 0;
    std::vector<std::int64_t> cell_start;  // (cells + 1)
    std::vector<int> cell_particles;       // (n) particle indices, sorted by cell then index
    std::vector<std::int64_t> particle_cell;  // (n)
    std::int64_t max_cells = 0;
};

// Counted numerical anomalies (tier c of the error policy): the run driver decides to stop.
struct Diagnostics {
    bool failed = false;
    std::string failure;             // what, which particle, which step, likely cause
    std::int64_t fail_particle = -1; // particle id
    std::int64_t fail_step = -1;
    double max_overlap_ratio = 0;    // deepest overlap / smaller radius seen in the last step
};

// Time per stage [s], accumulated over the run (Box2D b2Profile).
struct Profile {
    double neighbor = 0, pair_forces = 0, wall_forces = 0, gather = 0, integrate = 0, checks = 0;
    double total = 0;
};

struct State {
    int n = 0;  // number of particles

    //---- identity (cold)
    std::vector<std::int64_t> id;   // particle id from the input (stable, for output)
    std::vector<int> material;      // material index
    //---- constant per particle (warm)
    std::vector<double> radius;     // [m]
    std::vector<double> mass;       // [kg]
    std::vector<double> inv_mass;   // [1/kg]
    std::vector<double> inv_inertia;// [1/(kg m^2)] sphere: 1 / (0.4 m R^2)
    //---- position dependent (hot)
    std::vector<double> x, y, z;    // [m] centre
    //---- velocity dependent (hot)
    std::vector<double> vx, vy, vz; // [m/s]
    std::vector<double> wx, wy, wz; // [rad/s] angular velocity
    //---- force dependent (hot): totals from the last force pass, gravity included
    std::vector<double> fx, fy, fz; // [N]
    std::vector<double> tx, ty, tz; // [N m]

    //---- contacts
    NeighborList nbr;
    CellGrid grid;
    int n_walls = 0;
    std::vector<double> wall_hist;   // (n x n_walls x stride) particle-wall history
    std::vector<char> wall_touch;    // (n x n_walls) 1 if touching this step
    std::vector<double> wall_fx, wall_fy, wall_fz;  // [N] (n x n_walls) force of the wall on i
    std::vector<double> wall_tx, wall_ty, wall_tz;  // [N m] (n x n_walls) torque of the wall on i
    std::vector<double> row_max_overlap;            // (n) deepest overlap / smaller radius, this step

    //---- time
    double time = 0;                 // [s]
    std::int64_t step = 0;

    //---- diagnostics
    Diagnostics diag;
    Profile profile;
};

// Allocates every array for the model and the initial particles; computes initial forces.
State make_state(const Model& m, const ParticleSet& particles);

}  // namespace rheo
