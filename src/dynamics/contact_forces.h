// contact_forces.h: the contact force stages.
//
//   compute_pair_forces  one pass over the neighbour list: geometry, contact law, per-entry
//                        force and torques written to the entry (parallel over rows, no shared
//                        writes); only entries that interact (touching[k] = 1) get results, the
//                        others keep stale values that nothing reads;
//   compute_wall_forces  one pass over particles x analytic walls (parallel over particles);
//                        results only where the wall touches (wall_touch = 1), as above;
//   gather_forces        per particle, in a fixed order: gravity + own row + transposed entries
//                        + walls. The order never depends on the thread count, so results are
//                        bit-identical for any number of threads.
// All three are team functions (step/step.h) and none ends on a barrier: the pair pass splits
// the rows by entry count (contiguous per thread), the wall pass and the gather are
// schedule(static) loops (the gather over [0, n), so a later static loop over [0, n) in the same
// region gives each thread the particles it gathered).
// The contact law is chosen once per call from the model's enums (one indirect call per batch).
#pragma once

#include "model/model.h"
#include "state/state.h"

namespace rheo {

// Rows [begin, end) of the half list.
void compute_pair_forces(const Model& m, State& s, int begin, int end);
// "avx2 x4" when compute_pair_forces uses the four-lane kernel (contact/pair_law_x4.h: the
// case's law has one, run.simd is on and the CPU has AVX2), else "scalar". Same bits either way.
const char* pair_kernel_name(const Model& m);
// Rows [begin, end): also resets their boundary_max_overlap, which the mesh pass then raises.
void compute_wall_forces(const Model& m, State& s, int begin, int end);
void gather_forces(const Model& m, State& s);

}  // namespace rheo
