// mesh_batch.h: the batch function of the mesh contact stage, a template over the contact law
// (contact/contact_law.h): mesh_batch<Law> over rows [begin, end), with the signature of
// LawKernels (dynamics/law_kernels.h). dynamics/mesh_forces.cpp instantiates it for the
// built-in combinations (compute_mesh_forces, mesh_forces.h says what it does);
// dynamics/register_contact_law.h for a law registered at run time.
#pragma once

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <span>
#include <vector>

#include <fmt/format.h>

#include "core/vec3_columns.h"
#include "mesh/liggghts_features.h"
#include "mesh/sphere_mesh_contact.h"
#include "model/model.h"
#include "state/state.h"

namespace rheo::mesh_batches {

// True if triangles ta and tb of a body lie in one plane and share a vertex: a contact moving
// from one to the other keeps its history.
inline bool coplanar_neighbours(const MeshBody& mb, int ta, int tb) {
    if (!mb.topology.coplanar_normals(mb.topology.normals[ta], mb.topology.normals[tb])) return false;
    const auto& a = mb.mesh.triangles[ta];
    const auto& b = mb.mesh.triangles[tb];
    for (int u : a)
        for (int v : b)
            if (u == v) return true;
    return false;
}

// LIGGGHTS's rule for a new face contact in the per-triangle mode (fix_contact_history_mesh
// handleContact, docs/validation-liggghts.md rule 2): it is not made when a coplanar triangle
// through one of its vertices already has a contact handled in this step, i.e. one of the
// earlier candidates (ascending ids, as LIGGGHTS loops over the triangles) that was kept: so
// which of two coplanar face contacts survives depends on the triangle order and on which one
// existed in the previous step (that one is always kept).
inline bool liggghts_drops_new_face(const MeshBody& mb, std::span<const MeshContact> raw, int c) {
    for (int k = 0; k < c; ++k)
        if (raw[k].triangle >= 0 && coplanar_neighbours(mb, raw[k].triangle, raw[c].triangle)) return true;
    return false;
}

// Drops the candidates whose triangle box is farther than r from c (the grid query tests the
// cube around the sphere): such a triangle cannot touch, so the narrow phase's result is the
// same, without its closest-point tests on the cube's corners.
inline void keep_boxes_within(const MeshGrid& grid, const Vec3& c, double r, std::vector<int>& cand) {
    std::size_t k = 0;
    const double r2 = r * r;
    for (const int t : cand) {
        const MeshAabb& b = grid.triangle_box(t);
        const double dx = std::max({b.lo.x - c.x, 0.0, c.x - b.hi.x});
        const double dy = std::max({b.lo.y - c.y, 0.0, c.y - b.hi.y});
        const double dz = std::max({b.lo.z - c.z, 0.0, c.z - b.hi.z});
        if (dx * dx + dy * dy + dz * dz <= r2) cand[k++] = t;
    }
    cand.resize(k);
}

// The triangles whose box is within r of the body-frame centre p, ascending: from the particle's
// cached list, refreshed when p has moved more than the margin h from the list's centre c_ref.
// The list holds the triangles whose box is within r + h of c_ref (the grid query's cube, then
// the same box-distance filter), so by the triangle inequality every triangle whose box is within
// r of any p with |p - c_ref| <= h; the reach is scaled by 1 + 1e-9 so rounding in either
// distance cannot lose one. A ball rather than the query's cube: near the blade's faceted
// surfaces the cube of half-width r + h held about 88 triangles of which 11 were within r of p,
// the ball about a quarter as many (docs/performance.md). A list that would not fit falls back
// to the direct query. Either way the result is exactly that of query_sphere(p, r) filtered by
// keep_boxes_within.
inline void candidates_near(const MeshGrid& grid, const Vec3& p, double r, MeshContacts& mc, std::size_t list,
                     std::vector<int>& cand) {
    int& count = mc.cache_count[list];
    double* ref = mc.cache_ref.data() + 3 * list;
    int* ids = mc.cache_ids.data() + list * static_cast<std::size_t>(mc.cache_slots);
    const double h = mc.cache_margin;
    const double dx = p.x - ref[0], dy = p.y - ref[1], dz = p.z - ref[2];
    // (written so that a NaN centre counts as having moved: the direct query then returns nothing)
    if (count < 0 || !(dx * dx + dy * dy + dz * dz <= h * h)) {
        const double reach = (r + h) * (1.0 + 1e-9);
        grid.query_sphere(p, reach, cand);
        keep_boxes_within(grid, p, reach, cand);
        if (cand.size() > static_cast<std::size_t>(mc.cache_slots)) {
            count = -1;
            grid.query_sphere(p, r, cand);
            keep_boxes_within(grid, p, r, cand);
            return;
        }
        count = static_cast<int>(cand.size());
        std::copy(cand.begin(), cand.end(), ids);
        ref[0] = p.x;
        ref[1] = p.y;
        ref[2] = p.z;
    }
    cand.assign(ids, ids + count);
    keep_boxes_within(grid, p, r, cand);
}

template <class Law>
void mesh_batch(const Model& m, State& s, int begin, int end) {
    MeshContacts& mc = s.mesh;
    const int stride = Law::kHistorySlots;
    const int slots = mc.slots;
    const int tid = omp_get_thread_num();
    MeshThreadScratch& scratch = mc.scratch[static_cast<std::size_t>(tid)];
    std::vector<int>& cand = scratch.candidates;
    std::span<MeshContact> raw(scratch.contacts);
    double* old_hist = scratch.hist.data();
    int* old_ids = scratch.ids.data();  // (body, triangle) pairs
    // Most chunks of a spatially sorted bed lie wholly above or below every body: then no row
    // has a contact, and only the counts of those that had one last step need clearing (what
    // the loop below would do for them).
    bool clear = true;
    for (std::size_t b = 0; b < m.meshes.size() && clear; ++b) {
        const RadialProfile& profile = m.meshes[b].profile;
        const Vec3& origin = s.bodies[b].origin;
        for (int i = begin; i < end && clear; ++i)
            clear = profile.axially_clear(Vec3{s.x[i], s.y[i], s.z[i]} - origin, s.radius[i]);
    }
    if (clear) {
        for (int i = begin; i < end; ++i) mc.count[i] = 0;
        return;
    }
    for (int i = begin; i < end; ++i) {
        const std::size_t base = static_cast<std::size_t>(i) * slots;
        const int old_n = mc.count[i];
        for (int c = 0; c < old_n; ++c) {
            old_ids[2 * c] = mc.body[base + c];
            old_ids[2 * c + 1] = mc.triangle[base + c];
            std::copy_n(mc.hist.data() + (base + c) * stride, stride, old_hist + c * stride);
        }
        const Vec3 x{s.x[i], s.y[i], s.z[i]};
        const double r = s.radius[i];
        double worst = s.boundary_max_overlap[i];
        int nn = 0;
        for (std::size_t b = 0; b < m.meshes.size(); ++b) {
            const MeshBody& mb = m.meshes[b];
            const MeshBodyState& bs = s.bodies[b];
            const Vec3& a = mb.axis;
            if (!mb.profile.may_touch(x - bs.origin, r)) continue;  // rotation-free cull
            const Vec3 p = rotate_cs(a, bs.cos_neg, bs.sin_neg, x - bs.origin);  // body frame
            if (p.x < mb.box.lo.x - r || p.y < mb.box.lo.y - r || p.z < mb.box.lo.z - r ||
                p.x > mb.box.hi.x + r || p.y > mb.box.hi.y + r || p.z > mb.box.hi.z + r)
                continue;
            candidates_near(mb.grid, p, r, mc, static_cast<std::size_t>(i) * m.meshes.size() + b, cand);
            if (cand.empty()) continue;
            const int nc = mb.per_triangle
                               ? collide_sphere_mesh_per_triangle(p, r, mb.mesh, mb.topology, mb.activity, cand, raw)
                               : collide_sphere_mesh(p, r, mb.mesh, mb.topology, cand, raw, mb.two_sided);
            if (nc > static_cast<int>(raw.size()) || nn + nc > slots) {
                // Reported by check_state through the overlap guard is not enough: say why.
#pragma omp critical(rheo_mesh_capacity)
                if (!s.diag.failed) {
                    s.diag.failed = true;
                    s.diag.fail_particle = s.id[i];
                    s.diag.fail_step = s.step;
                    s.diag.failure = fmt::format(
                        "particle {} touches {} mesh triangles at once, more than "
                        "neighbor.mesh_contacts_per_particle = {}: raise it", s.id[i], nn + nc, slots);
                }
                break;
            }
            for (int c = 0; c < nc; ++c) {
                MeshContact& rc = raw[c];
                const std::size_t slot = base + nn;
                double* hist = mc.hist.data() + slot * stride;
                // History: the same triangle, else a coplanar neighbour it slid over from.
                int from = -1;
                for (int o = 0; o < old_n && from < 0; ++o)
                    if (old_ids[2 * o] == static_cast<int>(b) && old_ids[2 * o + 1] == rc.triangle) from = o;
                if (mb.per_triangle) {
                    if (from < 0 && is_face(rc.feature) && liggghts_drops_new_face(mb, raw, c)) {
                        rc.triangle = -1;  // not made: handled contacts are the earlier ones with a triangle
                        continue;
                    }
                    if (from < 0 && is_face(rc.feature))
                        for (int o = 0; o < old_n; ++o)  // the last one, as LIGGGHTS copies each in turn
                            if (old_ids[2 * o] == static_cast<int>(b) &&
                                coplanar_neighbours(mb, old_ids[2 * o + 1], rc.triangle))
                                from = o;
                } else {
                    for (int o = 0; o < old_n && from < 0; ++o)
                        if (old_ids[2 * o] == static_cast<int>(b) &&
                            coplanar_neighbours(mb, old_ids[2 * o + 1], rc.triangle))
                            from = o;
                }
                if (from >= 0) std::copy_n(old_hist + from * stride, stride, hist);
                else std::fill_n(hist, stride, 0.0);

                ContactGeometry g;
                g.n = rotate_cs(a, bs.cos_theta, bs.sin_theta, rc.normal);
                g.overlap = rc.overlap;
                g.r_i = r;
                g.r_eff = r;
                g.m_i = s.mass[i];
                g.m_eff = g.m_i;
                const Vec3 point = bs.origin + rotate_cs(a, bs.cos_theta, bs.sin_theta, rc.point);
                const Vec3 v_wall = bs.velocity + bs.omega * cross(a, point - bs.origin);
                g.v_rel = Vec3{s.vx[i], s.vy[i], s.vz[i]} - v_wall;
                g.w_i = {s.wx[i], s.wy[i], s.wz[i]};
                g.w_j = mb.rolling_relative ? bs.omega * a : Vec3{};
                g.wall = true;
                ContactResult res;
                if (!Law::evaluate(m.pair(s.material[i], mb.material), g, m.dt, hist, res)) continue;
                mc.body[slot] = static_cast<int>(b);
                mc.triangle[slot] = rc.triangle;
                set_vec3(mc.fx, mc.fy, mc.fz, slot, res.force);
                set_vec3(mc.tx, mc.ty, mc.tz, slot, res.torque_i);
                // (a wall's torque_j is the rolling couple's reaction: its lever arm c_j is 0)
                set_vec3(mc.bx, mc.by, mc.bz, slot, mb.rolling_reaction ? res.torque_j : Vec3{});
                set_vec3(mc.px, mc.py, mc.pz, slot, point);
                worst = std::max(worst, rc.overlap / r);
                ++nn;
            }
        }
        mc.count[i] = nn;
        s.boundary_max_overlap[i] = worst;
    }
}

}  // namespace rheo::mesh_batches
