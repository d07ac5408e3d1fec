// state_memory.cpp: see state_memory.h.
#include "state/state_memory.h"

namespace rheo {

namespace {

template <class T>
std::size_t bytes(const std::vector<T>& v) {
    return v.capacity() * sizeof(T);
}

template <class T, class... More>
std::size_t bytes(const std::vector<T>& v, const More&... more) {
    return bytes(v) + bytes(more...);
}

std::size_t scratch_bytes(const std::vector<MeshThreadScratch>& vv) {
    std::size_t b = bytes(vv);
    for (const auto& t : vv) b += bytes(t.candidates, t.contacts, t.hist, t.ids);
    return b;
}

}  // namespace

std::size_t state_bytes(const State& s) {
    const NeighborList& nl = s.nbr;
    const CellGrid& g = s.grid;
    const MeshContacts& mc = s.mesh;
    std::size_t b = bytes(s.id, s.material, s.radius, s.mass, s.inv_mass, s.inv_inertia, s.body);
    const Clumps& c = s.clumps;
    b += bytes(c.id, c.shape, c.material, c.member_start, c.member, c.ox, c.oy, c.oz, c.mass, c.inv_mass,
               c.i1, c.i2, c.i3, c.x, c.y, c.z, c.vx, c.vy, c.vz, c.qw, c.qx, c.qy, c.qz);
    b += bytes(c.lx, c.ly, c.lz, c.wx, c.wy, c.wz, c.fx, c.fy, c.fz, c.tx, c.ty, c.tz);
    b += bytes(s.x, s.y, s.z, s.vx, s.vy, s.vz, s.wx, s.wy, s.wz, s.fx, s.fy, s.fz, s.tx, s.ty, s.tz);
    b += bytes(nl.start, nl.j, nl.hist, nl.touching, nl.result, nl.rev_start, nl.rev_entry, nl.start_old, nl.j_old,
               nl.hist_old, nl.row_count, nl.x0, nl.y0, nl.z0);
    b += bytes(g.cell_start, g.cell_particles, g.particle_cell);
    b += bytes(s.wall_hist, s.wall_touch, s.wall_near, s.wall_fx, s.wall_fy, s.wall_fz, s.wall_tx, s.wall_ty,
               s.wall_tz, s.row_max_overlap, s.boundary_max_overlap, s.pair_sum, s.bodies);
    b += bytes(mc.count, mc.body, mc.triangle, mc.hist, mc.fx, mc.fy, mc.fz, mc.tx, mc.ty, mc.tz,
               mc.bx, mc.by, mc.bz, mc.px, mc.py, mc.pz, mc.cache_ref, mc.cache_count, mc.cache_ids);
    b += scratch_bytes(mc.scratch);
    return b;
}

}  // namespace rheo
