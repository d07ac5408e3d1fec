// triangle_loads.cpp: see triangle_loads.h.
#include "measure/triangle_loads.h"

#include <algorithm>

namespace rheo {

void triangle_loads(const State& s, int body, std::size_t triangles, TriangleLoads& out) {
    for (auto* v : {&out.fx, &out.fy, &out.fz})
        if (v->size() != triangles) v->resize(triangles);
    if (out.contacts.size() != triangles) out.contacts.resize(triangles);
    std::fill(out.fx.begin(), out.fx.end(), 0.0);
    std::fill(out.fy.begin(), out.fy.end(), 0.0);
    std::fill(out.fz.begin(), out.fz.end(), 0.0);
    std::fill(out.contacts.begin(), out.contacts.end(), 0);
    const MeshContacts& mc = s.mesh;
    if (mc.slots == 0) return;
    for (int i = 0; i < s.n; ++i) {
        for (int c = 0; c < mc.count[i]; ++c) {
            const std::size_t slot = static_cast<std::size_t>(i) * mc.slots + c;
            if (mc.body[slot] != body) continue;
            const auto t = static_cast<std::size_t>(mc.triangle[slot]);
            if (t >= triangles) continue;
            out.fx[t] -= mc.fx[slot];  // the slot holds the force of the mesh on the particle
            out.fy[t] -= mc.fy[slot];
            out.fz[t] -= mc.fz[slot];
            ++out.contacts[t];
        }
    }
}

void particle_contact_counts(const State& s, std::vector<int>& out) {
    if (out.size() != static_cast<std::size_t>(s.n)) out.resize(s.n);
    std::fill(out.begin(), out.end(), 0);
    const NeighborList& nb = s.nbr;
    if (nb.start.size() == static_cast<std::size_t>(s.n) + 1)
        for (int i = 0; i < s.n; ++i)
            for (std::int64_t k = nb.start[i]; k < nb.start[i + 1]; ++k)
                if (nb.touching[k]) {
                    ++out[i];
                    ++out[nb.j[k]];
                }
    if (s.n_walls > 0 && s.wall_touch.size() >= static_cast<std::size_t>(s.n) * s.n_walls)
        for (int i = 0; i < s.n; ++i)
            for (int w = 0; w < s.n_walls; ++w) out[i] += s.wall_touch[static_cast<std::size_t>(i) * s.n_walls + w];
    if (s.mesh.slots > 0)
        for (int i = 0; i < s.n; ++i) out[i] += s.mesh.count[i];
}

}  // namespace rheo
