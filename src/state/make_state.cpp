// make_state.cpp: allocates every array once (the step never allocates). The first forces are
// computed by step/initial_forces.h.
#include <algorithm>
#include <cmath>

#include <omp.h>

#include "core/vec3_columns.h"
#include "mesh/sphere_mesh_contact.h"
#include "state/clump_pose.h"
#include "state/particle_arrays.h"
#include "state/state.h"

namespace rheo {

namespace {

// Clump c's arrays, and its members appended to the particle arrays after the free spheres.
void add_clumps(const Model& m, const ParticleSet& ps, State& s) {
    Clumps& c = s.clumps;
    const int nb = static_cast<int>(ps.clumps.size());
    c.nb = nb;
    for (auto* v : {&c.mass, &c.inv_mass, &c.i1, &c.i2, &c.i3, &c.x, &c.y, &c.z, &c.vx, &c.vy,
                    &c.vz, &c.qw, &c.qx, &c.qy, &c.qz, &c.lx, &c.ly, &c.lz, &c.wx, &c.wy, &c.wz,
                    &c.fx, &c.fy, &c.fz, &c.tx, &c.ty, &c.tz})
        v->assign(nb, 0.0);
    c.id.assign(nb, 0);
    c.shape.assign(nb, 0);
    c.material.assign(nb, 0);
    c.member_start.assign(nb + 1, 0);
    c.member.clear();
    c.ox.clear();
    c.oy.clear();
    c.oz.clear();
    std::int64_t next_id = 0;  // member ids follow every free-sphere and clump id
    for (std::int64_t ident : ps.id) next_id = std::max(next_id, ident + 1);
    for (const ClumpInit& ci : ps.clumps) next_id = std::max(next_id, ci.id + 1);
    int i = static_cast<int>(ps.size());
    for (int b = 0; b < nb; ++b) {
        const ClumpInit& ci = ps.clumps[b];
        const ClumpShape& sh = m.clump_shapes[ci.shape];
        const double rho = m.material_density[ci.material];
        c.id[b] = ci.id;
        c.shape[b] = ci.shape;
        c.material[b] = ci.material;
        c.mass[b] = rho * sh.volume;
        c.inv_mass[b] = 1.0 / c.mass[b];
        c.i1[b] = rho * sh.inertia_per_density.x;
        c.i2[b] = rho * sh.inertia_per_density.y;
        c.i3[b] = rho * sh.inertia_per_density.z;
        set_vec3(c.x, c.y, c.z, b, ci.position);
        set_vec3(c.vx, c.vy, c.vz, b, ci.velocity);
        const Quat q = normalized(ci.orientation);
        c.qw[b] = q.w;
        c.qx[b] = q.x;
        c.qy[b] = q.y;
        c.qz[b] = q.z;
        // L = R I R^T w unless given; w is always derived from L (as in the step).
        const Vec3 wb = rotate_inverse(q, ci.angular_velocity);
        const Vec3 L = ci.has_angular_momentum
                           ? ci.angular_momentum
                           : rotate(q, {c.i1[b] * wb.x, c.i2[b] * wb.y, c.i3[b] * wb.z});
        c.lx[b] = L.x;
        c.ly[b] = L.y;
        c.lz[b] = L.z;
        const Vec3 w = clump_angular_velocity(s, b);
        c.wx[b] = w.x;
        c.wy[b] = w.y;
        c.wz[b] = w.z;
        double member_volume = 0;
        for (double r : sh.radii) member_volume += r * r * r;
        for (std::size_t k = 0; k < sh.radii.size(); ++k, ++i) {
            const double r = sh.radii[k];
            c.member.push_back(i);
            c.ox.push_back(sh.offsets[k].x);
            c.oy.push_back(sh.offsets[k].y);
            c.oz.push_back(sh.offsets[k].z);
            s.id[i] = next_id++;
            s.material[i] = ci.material;
            s.radius[i] = r;
            s.body[i] = b;
            s.mass[i] = m.clump_damping_mass == ClumpDampingMass::body
                            ? c.mass[b]
                            : c.mass[b] * r * r * r / member_volume;
            s.inv_mass[i] = 0.0;  // members are moved by their clump
            s.inv_inertia[i] = 0.0;
        }
        c.member_start[b + 1] = static_cast<int>(c.member.size());
        place_clump_members(s, b);
    }
}

}  // namespace

bool spatial_sort_enabled(const Model& m, int n) {
    return m.sort_interval > 0 && n >= kParallelMinParticles &&
           m.history_stride <= SortScratch::kMaxHistory;
}

std::vector<Motion> case_drives(const Model& m) {
    std::vector<Motion> drives;
    for (const MeshBody& b : m.meshes) drives.push_back(b.motion);
    return drives;
}

State make_state(const Model& m, const ParticleSet& ps) { return make_state(m, ps, case_drives(m)); }

State make_state(const Model& m, const ParticleSet& ps, std::vector<Motion> drives) {
    State s;
    const int n_free = static_cast<int>(ps.size());
    int n = n_free;
    for (const ClumpInit& ci : ps.clumps)
        n += static_cast<int>(m.clump_shapes[ci.shape].radii.size());
    s.n = n;
    s.id = ps.id;
    s.material = ps.material;
    s.radius = ps.radius;
    s.id.resize(n, 0);
    s.material.resize(n, 0);
    s.radius.resize(n, 0.0);
    s.body.assign(n, -1);
    auto arr = [n](std::vector<double>& v) { v.assign(n, 0.0); };
    for (auto* v : {&s.mass, &s.inv_mass, &s.inv_inertia, &s.x, &s.y, &s.z, &s.vx, &s.vy, &s.vz,
                    &s.wx, &s.wy, &s.wz, &s.fx, &s.fy, &s.fz, &s.tx, &s.ty, &s.tz,
                    &s.row_max_overlap, &s.boundary_max_overlap})
        arr(*v);
    s.pair_sum.assign(6 * static_cast<std::size_t>(n), 0.0);
    for (int i = 0; i < n_free; ++i) {
        const double r = ps.radius[i];
        const double mass = m.material_density[ps.material[i]] * (4.0 / 3.0) * M_PI * r * r * r;
        s.mass[i] = mass;
        s.inv_mass[i] = 1.0 / mass;
        s.inv_inertia[i] = 1.0 / (0.4 * mass * r * r);
        set_vec3(s.x, s.y, s.z, i, ps.position[i]);
        set_vec3(s.vx, s.vy, s.vz, i, ps.velocity[i]);
        set_vec3(s.wx, s.wy, s.wz, i, ps.angular_velocity[i]);
    }
    add_clumps(m, ps, s);

    // Neighbour list with explicit capacity (neighbor.capacity_per_particle).
    NeighborList& nl = s.nbr;
    const int stride = m.history_stride;
    nl.capacity = std::max<std::int64_t>(64, static_cast<std::int64_t>(m.capacity_per_particle) * n);
    const auto cap = static_cast<std::size_t>(nl.capacity);
    nl.start.assign(n + 1, 0);
    nl.start_old.assign(n + 1, 0);
    nl.j.assign(cap, 0);
    nl.j_old.assign(cap, 0);
    nl.hist.assign(cap * stride, 0.0);
    nl.hist_old.assign(cap * stride, 0.0);
    nl.touching.assign(cap, 0);
    nl.result.assign(cap * NeighborList::kResultSize, 0.0);
    nl.rev_start.assign(n + 1, 0);
    nl.rev_entry.assign(cap, 0);
    nl.row_count.assign(n, 0);
    nl.x0.assign(n, 0.0);
    nl.y0.assign(n, 0.0);
    nl.z0.assign(n, 0.0);

    s.grid.max_cells = std::max<std::int64_t>(4096, 8 * static_cast<std::int64_t>(n));
    s.grid.cell_start.assign(s.grid.max_cells + 2, 0);
    s.grid.cell_particles.assign(n, 0);
    s.grid.particle_cell.assign(n, 0);

    s.n_walls = static_cast<int>(m.walls.size());
    const std::size_t nw = static_cast<std::size_t>(n) * s.n_walls;
    s.wall_hist.assign(nw * stride, 0.0);
    s.wall_touch.assign(nw, 0);
    s.wall_near.assign(n, 1);  // until the first build: every particle is tested
    for (auto* v : {&s.wall_fx, &s.wall_fy, &s.wall_fz, &s.wall_tx, &s.wall_ty, &s.wall_tz})
        v->assign(nw, 0.0);

    // Mesh bodies and per-particle mesh contact slots.
    s.bodies.assign(m.meshes.size(), MeshBodyState{});
    drives.resize(m.meshes.size());  // one per body (callers pass exactly that many)
    s.drives = std::move(drives);
    MeshContacts& mc = s.mesh;
    mc.slots = m.mesh_slots;
    const std::size_t ms = m.meshes.empty() ? 0 : static_cast<std::size_t>(n) * mc.slots;
    mc.count.assign(n, 0);
    mc.body.assign(ms, 0);
    mc.triangle.assign(ms, 0);
    mc.hist.assign(ms * stride, 0.0);
    for (auto* v : {&mc.fx, &mc.fy, &mc.fz, &mc.tx, &mc.ty, &mc.tz, &mc.bx, &mc.by, &mc.bz,
                    &mc.px, &mc.py, &mc.pz})
        v->assign(ms, 0.0);
    std::size_t max_tris = 0;
    for (const auto& b : m.meshes) max_tris = std::max(max_tris, b.mesh.triangles.size());
    const int threads = std::max(1, omp_get_max_threads());
    mc.scratch.assign(static_cast<std::size_t>(threads), {});
    s.team.first.assign(static_cast<std::size_t>(threads) + 1, 0);
    s.team.next.assign(static_cast<std::size_t>(threads) + 1, 0);
    s.team.busy.assign(static_cast<std::size_t>(threads) * TeamSplit::kStride, 0.0);
    s.team.queue.assign(static_cast<std::size_t>(TeamSplit::kQueues) * threads * TeamSplit::kStride, 0);
    s.team.capacity = threads;
    for (MeshThreadScratch& t : mc.scratch) {
        t.candidates.reserve(max_tris);
        t.contacts.assign(64, MeshContact{});
        t.hist.assign(static_cast<std::size_t>(mc.slots) * std::max(stride, 1), 0.0);
        t.ids.assign(2 * static_cast<std::size_t>(mc.slots), 0);
    }
    const std::size_t lists = static_cast<std::size_t>(n) * m.meshes.size();
    mc.cache_slots = kMeshCandidateSlots;
    mc.cache_margin = m.skin;
    mc.cache_ref.assign(3 * lists, 0.0);
    mc.cache_count.assign(lists, -1);
    mc.cache_ids.assign(lists * mc.cache_slots, 0);

    // Spatial sort scratch (collide/spatial_sort.h): one block of the widest per-particle array
    // per particle, only where the sort runs.
    if (spatial_sort_enabled(m, n)) {
        std::size_t widest = 0;
        for_each_particle_array(s, [&](const char*, const auto& v) {
            widest = std::max(widest, v.size() / n * sizeof(v[0]));
        });
        s.sort.key.assign(n, 0);
        s.sort.order.assign(n, 0);
        s.sort.inv.assign(n, 0);
        s.sort.block.assign(static_cast<std::size_t>(n) * widest, 0);
    }
    return s;
}

}  // namespace rheo
