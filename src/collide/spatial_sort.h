// spatial_sort.h: re-orders the particles along a space-filling curve (Morton / Z-order).
//
// Particles come in the order they were created (fill order), so the partners of a particle,
// and the rows one thread works on, are spread over the whole bed: every neighbour access is a
// cache miss and both cores touch the same cache lines. Every `neighbor.sort_interval` steps
// (and at the first build) the particles are sorted by the Morton code of their centre, so that
// particles close in space are close in memory; the neighbour list is rebuilt right after.
//
// What moves: every per-particle array (state/particle_arrays.h), the clumps' member indices and
// the pair contact history, which follows its pair into the new order (a pair stored the other
// way round gets its history mirrored: ContactLaw::mirror_signs). The mesh candidate cache is
// dropped (a cache). Particle ids, and so every output keyed by id, do not change.
//
// Determinism: the sort runs at fixed steps, on positions only, with the old index as tie-break,
// so the same input gives the same order whatever the thread count or the skin. Sums over the
// contacts of a particle follow the new order, so a run with the sort differs from one without
// it in the last bits (the physics is the same; tests/test_spatial_sort.cpp). Systems below
// kParallelMinParticles are not sorted (they fit in cache, and small tests index particles).
#pragma once

#include "model/model.h"
#include "state/state.h"

namespace rheo {

// spatial_sort_enabled(m, n) (state/state.h): whether the model re-sorts n particles at all.

// True if this force pass must start with a sort: the first neighbour build, and every step
// s.step > 0 that is a multiple of the interval (a resumed run keeps the same schedule).
bool spatial_sort_due(const Model& m, const State& s);

// Sorts the particles by Morton code and re-maps everything indexed by particle. The caller
// rebuilds the neighbour list next (the list is left re-mapped but not rebuilt). Never allocates.
void spatial_sort(const Model& m, State& s);

}  // namespace rheo
