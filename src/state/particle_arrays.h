// particle_arrays.h: the one list of State's arrays indexed by particle (n rows of a fixed width).
//
// for_each_particle_array(s, f) calls f(name, vector) for every array whose entries are blocks of
// vector.size() / n values, one block per particle, in particle order: the particle data, the
// per-particle contact history and results of the walls and the mesh bodies. Re-ordering the
// particles (collide/spatial_sort.h) moves every block of these arrays, so an array of this kind
// added to State is re-ordered by adding one line here (tests/test_spatial_sort.cpp checks that
// every per-particle field of state/state_fields.h is either listed here or rebuilt).
//
// Not listed, on purpose: the neighbour list (pair-indexed; re-mapped by spatial_sort), its
// reference positions nbr.x0..z0 and row scratch, the cell grid (rebuilt with the list right
// after a sort) and the mesh candidate cache (a cache: dropped by a sort).
#pragma once

#include "state/state.h"

namespace rheo {

// The three groups, in the order state/state_fields.h (checkpoints) lists them.
template <class S, class F>
void for_each_particle_core_array(S& s, F&& f) {
    f("id", s.id);
    f("material", s.material);
    f("radius", s.radius);
    f("mass", s.mass);
    f("inv_mass", s.inv_mass);
    f("inv_inertia", s.inv_inertia);
    f("body", s.body);
    f("x", s.x);
    f("y", s.y);
    f("z", s.z);
    f("vx", s.vx);
    f("vy", s.vy);
    f("vz", s.vz);
    f("wx", s.wx);
    f("wy", s.wy);
    f("wz", s.wz);
    f("fx", s.fx);
    f("fy", s.fy);
    f("fz", s.fz);
    f("tx", s.tx);
    f("ty", s.ty);
    f("tz", s.tz);
}

template <class S, class F>
void for_each_particle_wall_array(S& s, F&& f) {
    f("wall_hist", s.wall_hist);
    f("wall_touch", s.wall_touch);
    f("wall_near", s.wall_near);
    f("wall_fx", s.wall_fx);
    f("wall_fy", s.wall_fy);
    f("wall_fz", s.wall_fz);
    f("wall_tx", s.wall_tx);
    f("wall_ty", s.wall_ty);
    f("wall_tz", s.wall_tz);
    f("row_max_overlap", s.row_max_overlap);
    f("boundary_max_overlap", s.boundary_max_overlap);
    f("pair_sum", s.pair_sum);
}

template <class S, class F>
void for_each_particle_mesh_array(S& s, F&& f) {
    f("mesh.count", s.mesh.count);
    f("mesh.body", s.mesh.body);
    f("mesh.triangle", s.mesh.triangle);
    f("mesh.hist", s.mesh.hist);
    f("mesh.fx", s.mesh.fx);
    f("mesh.fy", s.mesh.fy);
    f("mesh.fz", s.mesh.fz);
    f("mesh.tx", s.mesh.tx);
    f("mesh.ty", s.mesh.ty);
    f("mesh.tz", s.mesh.tz);
    f("mesh.bx", s.mesh.bx);
    f("mesh.by", s.mesh.by);
    f("mesh.bz", s.mesh.bz);
    f("mesh.px", s.mesh.px);
    f("mesh.py", s.mesh.py);
    f("mesh.pz", s.mesh.pz);
}

template <class S, class F>
void for_each_particle_array(S& s, F&& f) {
    for_each_particle_core_array(s, f);
    for_each_particle_wall_array(s, f);
    for_each_particle_mesh_array(s, f);
}

}  // namespace rheo
