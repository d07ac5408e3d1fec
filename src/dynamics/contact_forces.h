// contact_forces.h: the contact force stages.
//
//   compute_pair_forces  rows of the neighbour list: geometry, contact law, per-entry force and
//                        torques written to the entry, and each row's weight + own touching
//                        entries summed in entry order into State::pair_sum (each row and
//                        entry written by the one thread that runs the row); only entries that
//                        interact (touching[k] = 1) get results, the others keep stale values
//                        that nothing reads;
//   compute_wall_forces  rows x analytic walls; results only where the wall touches
//                        (wall_touch = 1), as above;
//   gather_forces        per particle, in a fixed order: pair_sum (gravity + own row), then
//                        the transposed entries, mesh contacts and walls. The order never
//                        depends on the thread count, so results are bit-identical for any
//                        number of threads.
// Each takes a range of rows: step/step.cpp hands out chunks of rows from the team's work
// queues (state/team_rows.h).
// The contact law is chosen once per call from the model's enums (one indirect call per chunk).
#pragma once

#include "model/model.h"
#include "state/state.h"

namespace rheo {

// Rows [begin, end) of the half list.
void compute_pair_forces(const Model& m, State& s, int begin, int end);
// The lane kernel compute_pair_forces uses (contact/pair_law_lanes.h: where the case's law has
// one and run.simd is on): "avx512 x8" where the CPU has AVX-512 F/DQ/VL, else "avx2 x4" where it
// has AVX2, as limited by the environment variable RHEO_PAIR_KERNEL (docs/performance.md);
// else "scalar". Same bits either way.
const char* pair_kernel_name(const Model& m);
// Rows [begin, end): also resets their boundary_max_overlap, which the mesh pass then raises.
void compute_wall_forces(const Model& m, State& s, int begin, int end);
// After a neighbour build (team code, ends on a barrier): State::wall_near of every particle,
// clearing the wall slots of those that left the walls' reach + skin. The wall pass and the
// gather skip the particles far from every wall; the results are those of testing them all.
void mark_particles_near_walls(const Model& m, State& s);
// Rows [begin, end), after the pair, wall and mesh passes of every row.
void gather_forces(State& s, int begin, int end);

}  // namespace rheo
