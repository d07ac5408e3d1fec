// mesh_forces.cpp: see mesh_forces.h. The batch loop is mesh_batch<Law> (dynamics/mesh_batch.h),
// instantiated here for the built-in combinations (contact/registry.h); a combination registered
// at run time brings its own (dynamics/law_kernels.h).
#include "dynamics/mesh_forces.h"

#include <cmath>

#include "contact/registry.h"
#include "dynamics/law_kernels.h"
#include "dynamics/mesh_batch.h"

namespace rheo {

void update_kinematics(const Model& m, State& s, double t) {
    for (std::size_t b = 0; b < m.meshes.size(); ++b) {
        MeshBodyState& bs = s.bodies[b];
        s.drives[b].pose(t, bs.origin, bs.theta);
        s.drives[b].velocity(t, bs.velocity, bs.omega);
        bs.cos_theta = std::cos(bs.theta);
        bs.sin_theta = std::sin(bs.theta);
        bs.cos_neg = std::cos(-bs.theta);
        bs.sin_neg = std::sin(-bs.theta);
    }
}

void compute_mesh_forces(const Model& m, State& s, int begin, int end) {
    if (m.meshes.empty()) return;
    BatchFn fn = nullptr;
    if (!dispatch_law(m.models, [&](auto tag) { fn = &mesh_batches::mesh_batch<typename decltype(tag)::type>; }))
        fn = registered_kernels(m.models)->mesh;
    fn(m, s, begin, end);
}

void sum_body_loads(const Model& m, State& s) {
    for (auto& bs : s.bodies) {
        bs.force = {};
        bs.torque = {};
        bs.contacts = 0;
    }
    if (m.meshes.empty()) return;
    const MeshContacts& mc = s.mesh;
    for (int i = 0; i < s.n; ++i) {
        for (int c = 0; c < mc.count[i]; ++c) {
            const std::size_t slot = static_cast<std::size_t>(i) * mc.slots + c;
            MeshBodyState& bs = s.bodies[mc.body[slot]];
            const Vec3 f{-mc.fx[slot], -mc.fy[slot], -mc.fz[slot]};  // on the body
            const Vec3 p{mc.px[slot], mc.py[slot], mc.pz[slot]};
            bs.force += f;
            bs.torque += cross(p - bs.origin, f) + Vec3{mc.bx[slot], mc.by[slot], mc.bz[slot]};
            ++bs.contacts;
        }
    }
    for (std::size_t b = 0; b < m.meshes.size(); ++b) {
        MeshBodyState& bs = s.bodies[b];
        const MeshBody& mb = m.meshes[b];
        const Vec3& a = mb.axis;
        const double v_ax = dot(bs.velocity, a);
        const double f_a = dot(bs.force, a), t_a = dot(bs.torque, a);
        bs.f_axial = v_ax > 0 ? -f_a : f_a;
        bs.t_resist = bs.omega < 0 ? t_a : -t_a;
        bs.power = -(dot(bs.force, bs.velocity) + t_a * bs.omega);
    }
}

void integrate_body_energy(const Model& m, State& s) {
    for (std::size_t b = 0; b < m.meshes.size(); ++b) {
        MeshBodyState& bs = s.bodies[b];
        const MeshBody& mb = m.meshes[b];
        bs.work += bs.power * m.dt;
        const Motion& drive = s.drives[b];
        const int k = drive.segment_at(s.time);
        if (k >= 0 && drive.segments[k].helix) {
            // dE/dh = T/(R tan|alpha|) + F, with dh = |v_ax| dt (ft4.md section 3.2).
            const double v_ax = dot(bs.velocity, mb.axis);
            const double tan_a = std::tan(std::fabs(drive.segments[k].helix_angle_deg) * M_PI / 180.0);
            bs.ft4_energy += (bs.t_resist / (mb.tip_radius * tan_a) + bs.f_axial) * std::fabs(v_ax) * m.dt;
        }
    }
}

}  // namespace rheo
