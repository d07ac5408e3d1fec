// state.h: everything that changes during a run (MuJoCo's mjData), structure-of-arrays.
//
// make_state() allocates every array once, with explicit capacities; step() writes only here and
// never allocates. Arrays are grouped by what they depend on. Per-particle arrays have n entries;
// neighbour-list arrays have `capacity` entries of which nbr.start[n] are in use.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mesh/sphere_mesh_contact.h"
#include "model/model.h"
#include "state/clumps.h"

namespace rheo {

// Half neighbour list (pairs i < j) in CSR form, with per-entry contact history and results.
// Rows are sorted by j, so history is carried across rebuilds by merging old and new rows.
struct NeighborList {
    std::vector<std::int64_t> start;   // (n+1) first entry of row i
    std::vector<int> j;                // (capacity) partner of each entry, j > i
    std::vector<double> hist;          // (capacity x stride) contact history
    std::vector<char> touching;        // (capacity) 1 if the entry interacted this step
    // Per-entry results of the force pass, valid where touching[k] = 1 (other entries hold
    // stale values): one record of kResultSize doubles per entry, result[kResultSize k + ...]:
    // force on i [N] at kForce (x, y, z), torque on i [N m] at kTorqueI, torque on j at kTorqueJ.
    // A record rather than nine arrays: the force gather reads entries through the transposed
    // index (rev_entry) in no order, and one record is two cache lines where nine arrays were
    // six (docs/performance.md, "Result records").
    static constexpr int kResultSize = 9, kForce = 0, kTorqueI = 3, kTorqueJ = 6;
    std::vector<double> result;        // (capacity x kResultSize)
    double* result_of(std::int64_t k) noexcept { return result.data() + kResultSize * k; }
    const double* result_of(std::int64_t k) const noexcept { return result.data() + kResultSize * k; }
    void set_result(std::int64_t k, const Vec3& force, const Vec3& torque_i, const Vec3& torque_j) noexcept {
        double* rec = result_of(k);
        rec[kForce] = force.x;
        rec[kForce + 1] = force.y;
        rec[kForce + 2] = force.z;
        rec[kTorqueI] = torque_i.x;
        rec[kTorqueI + 1] = torque_i.y;
        rec[kTorqueI + 2] = torque_i.z;
        rec[kTorqueJ] = torque_j.x;
        rec[kTorqueJ + 1] = torque_j.y;
        rec[kTorqueJ + 2] = torque_j.z;
    }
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
    bool overflowed = false;               // the last build ran out of capacity (and was undone)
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

// Pose and loads of one mesh body (the blade). Loads are those of the particles on the body in
// the last force pass, in the world frame; the torque is about the body origin (on its axis).
struct MeshBodyState {
    Vec3 origin;          // [m] body origin (world)
    double theta = 0;     // [rad] rotation about the axis since t = 0
    double cos_theta = 1, sin_theta = 0;  // cos, sin of theta (set with the pose)
    double cos_neg = 1, sin_neg = 0;      // cos, sin of -theta (world -> body frame)
    Vec3 velocity;        // [m/s] origin velocity
    double omega = 0;     // [rad/s] about the axis
    Vec3 force;           // [N] of the particles on the body
    Vec3 torque;          // [N m] of the particles on the body, about the origin
    int contacts = 0;     // particle-triangle contacts this step
    // Measurement (docs/mesh.md): resisting loads and energy, positive against the motion.
    double f_axial = 0;   // [N] axial force resisting the traverse: -sign(v_ax) F.a (down if v_ax = 0)
    double t_resist = 0;  // [N m] torque resisting the rotation: -sign(omega) T.a (+ if omega = 0)
    double power = 0;     // [W] delivered to the particles: -(F.V + T.(omega a))
    double work = 0;      // [J] running integral of power dt
    double ft4_energy = 0;// [J] running FT4 integral of (T/(R tan a) + F) dh over helix segments
};

// Length of a particle's cached candidate-triangle list per mesh body (MeshContacts::cache_*).
inline constexpr int kMeshCandidateSlots = 384;

// One thread's scratch for the mesh pass (allocated once): candidate triangles, raw contacts,
// saved old slots. Aligned to a cache line: the vectors' headers change as the pass runs, and
// two threads' headers in one line made it ping-pong between the cores (docs/performance.md).
struct alignas(64) MeshThreadScratch {
    std::vector<int> candidates;
    std::vector<MeshContact> contacts;
    std::vector<double> hist;
    std::vector<int> ids;  // (body, triangle) pairs
};

// Mesh contacts of each particle: up to Model::mesh_slots (body, triangle) partners with their
// history, rebuilt every step (a partner not seen this step is dropped; its history is copied to
// a coplanar neighbour triangle that takes over the contact).
struct MeshContacts {
    int slots = 0;                       // per particle
    std::vector<int> count;              // (n) contacts in use
    std::vector<int> body, triangle;     // (n x slots)
    std::vector<double> hist;            // (n x slots x stride)
    std::vector<double> fx, fy, fz;      // [N] (n x slots) force of the mesh on the particle
    std::vector<double> tx, ty, tz;      // [N m] (n x slots) torque on the particle
    std::vector<double> bx, by, bz;      // [N m] (n x slots) couple on the body (rolling), world
    std::vector<double> px, py, pz;      // [m] (n x slots) contact point on the triangle, world
    std::vector<MeshThreadScratch> scratch;  // one per thread
    // Candidate triangles per (particle, body), cached in the body frame (docs/performance.md):
    // the triangles whose box is within r + cache_margin of centre c_ref, valid while the
    // body-frame centre stays within cache_margin of c_ref (Euclidean; mesh_batch.h). A cache, not state: any entry may be
    // dropped (count -1) at any time without changing a result.
    int cache_slots = 0;                 // triangles per list
    double cache_margin = 0;             // [m]
    std::vector<double> cache_ref;       // [m] (n x bodies x 3) body-frame centre of the list
    std::vector<int> cache_count;        // (n x bodies) triangles in the list; -1 = none
    std::vector<int> cache_ids;          // (n x bodies x cache_slots) ascending triangle ids
};

// Scratch of the spatial sort (collide/spatial_sort.h), allocated once by make_state.
struct SortScratch {
    static constexpr int kMaxHistory = 16;  // history doubles per pair the row sort can hold
    std::vector<std::uint64_t> key;   // (n) Morton code << 32 | index before the sort
    std::vector<int> order;           // (n) position after the sort -> index before it
    std::vector<int> inv;             // (n) index before the sort -> position after it
    std::vector<unsigned char> block; // (n x widest block of for_each_particle_array) bytes
    std::int64_t sorts = 0;           // number of sorts so far in this process
};

// Counted numerical anomalies (tier c of the error policy): the run driver decides to stop.
struct Diagnostics {
    bool failed = false;
    std::string failure;             // what, which particle, which step, likely cause
    std::int64_t fail_particle = -1; // particle id
    std::int64_t fail_step = -1;
    double max_overlap_ratio = 0;    // deepest overlap / smaller radius seen in the last step
    // Suspicious but not failing (warnings in summary.json, step/checks.cpp): the deepest overlap
    // above half of checks.max_overlap, and the fastest spin whose surface speed |w| R exceeds
    // checks.max_speed, since this state was made; particle id -1: none yet.
    double peak_overlap_ratio = 0;        // [-] of the smaller radius
    std::int64_t peak_overlap_particle = -1;
    std::int64_t peak_overlap_step = -1;
    double peak_overlap_time = 0;         // [s]
    Vec3 peak_overlap_position;           // [m]
    double peak_spin_speed = 0;           // [m/s] surface speed |w| R
    double peak_spin = 0;                 // [rad/s] |w|
    std::int64_t peak_spin_particle = -1;
    std::int64_t peak_spin_step = -1;
    double peak_spin_time = 0;            // [s]
    Vec3 peak_spin_position;              // [m]
};

// Time per stage [s], accumulated over the run (Box2D b2Profile).
struct alignas(64) Profile {  // own cache lines: thread 0 writes it at every stage
    double neighbor = 0, pair_forces = 0, wall_forces = 0, mesh_forces = 0, gather = 0;
    double integrate = 0, checks = 0, kinematics = 0;
    double total = 0;
};

// How the step's team splits the rows (state/team_rows.h): each thread's first row, and the
// busy time each thread measured in the step's second region, fed back to even them out
// (step/team_balance.h). Never changes a result; not part of a checkpoint.
struct alignas(64) TeamSplit {
    static constexpr int kStride = 8;  // busy[] doubles per thread: one cache line each
    // busy[t * kStride + k]: k = 0 the cost of t's rows since the last rebalance (its own time on
    // them plus the time others spent on them); k = 1, 2, 3 since the split was made, for
    // `rheodem bench`: t's time on its own rows, on other threads' rows, and at barriers.
    static constexpr int kBusy = 0, kOwnTotal = 1, kHelpTotal = 2, kWaitTotal = 3;
    int threads = 0;                   // team size `first` is for (0: none yet)
    std::int64_t sorts = -1;           // spatial sorts done when it was made (a sort re-orders rows)
    std::vector<int> first;            // (threads + 1) first row of each thread, then n
    std::vector<int> next;             // (capacity + 1) scratch for the rebalance
    std::vector<double> busy;          // (capacity x kStride) [s] since the last rebalance
    // Work queues of the step's second region (state/team_rows.h): per queue and thread, one
    // word every kStride words: the thread's next chunk (low 32 bits) and its end (high 32).
    static constexpr int kQueues = 2;  // 0: the force pass (pair, walls, mesh bodies); 1: the
                                       // gather, the second half kick and the checks
    std::vector<std::uint64_t> queue;  // (kQueues x capacity x kStride)
    int capacity = 0;                  // threads the arrays are sized for
    int steps = 0;                     // steps since the last rebalance
    std::int64_t since_made = 0;       // steps since the split was made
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
    std::vector<double> inv_inertia;// [1/(kg m^2)] sphere: 1 / (0.4 m R^2); 0 for clump members
    std::vector<int> body;          // clump index of a member sphere, -1 for a free sphere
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
    std::vector<char> wall_near;     // (n) 1 if a wall was within reach + skin at the last
                                     // neighbour build; 0: every wall slot of i is clear
                                     // (history 0, not touching) and the wall pass skips i
    // Results valid where wall_touch = 1 (others stale):
    std::vector<double> wall_fx, wall_fy, wall_fz;  // [N] (n x n_walls) force of the wall on i
    std::vector<double> wall_tx, wall_ty, wall_tz;  // [N m] (n x n_walls) torque of the wall on i
    std::vector<double> row_max_overlap;            // (n) deepest overlap / smaller radius, this step,
                                                    // of the pair entries in i's row (pair pass)
    std::vector<double> pair_sum;                   // (n x 6) weight + the touching entries of i's
                                                    // own row, force [N] then torque [N m], summed
                                                    // in entry order by the pair pass; the gather
                                                    // goes on from it (contact_forces.cpp)
    std::vector<double> boundary_max_overlap;       // (n) the same of i's walls and mesh contacts
                                                    // (their pass; a second array so the two
                                                    // passes run at once, step/step.cpp)
    MeshContacts mesh;
    std::vector<MeshBodyState> bodies;              // (meshes)
    // (meshes) The prescribed motion each mesh body follows (its drive): make_state starts it as
    // the case's (MeshBody::motion) or as given; a run driver may replace it between steps (an
    // FT4 program moves the blade this way), never during one. The Model stays as compiled.
    std::vector<Motion> drives;
    SortScratch sort;                               // spatial re-ordering scratch

    //---- rigid clumps (their members are particles with body >= 0)
    Clumps clumps;

    //---- time
    double time = 0;                 // [s]
    std::int64_t step = 0;

    //---- diagnostics
    Diagnostics diag;
    Profile profile;
    TeamSplit team;
};

// Allocates every array for the model and the initial particles. Forces are zero and the mesh
// bodies unposed: a State to be stepped gets its first forces from compute_initial_forces()
// (step/initial_forces.h). The mesh bodies' drives are the case's (case_drives), or `drives`
// (one per mesh body).
State make_state(const Model& m, const ParticleSet& particles);
State make_state(const Model& m, const ParticleSet& particles, std::vector<Motion> drives);

// The drives the case prescribes, one per mesh body (MeshBody::motion): what a run driver
// starts from when it moves a body its own way (the FT4 program's blade, the bench's descent).
std::vector<Motion> case_drives(const Model& m);

// True if the model re-sorts a system of n particles at all (collide/spatial_sort.h); only then
// does make_state allocate SortScratch.
bool spatial_sort_enabled(const Model& m, int n);

}  // namespace rheo
