// rigid_body.cpp: see rigid_body.h. Clumps are independent of each other: parallel over clumps,
// each one summed over its members in member order, so results do not depend on the thread count.
#include "dynamics/rigid_body.h"

#include "core/quat.h"
#include "core/vec3_columns.h"
#include "state/clump_pose.h"

namespace rheo {

namespace {

// Rotation about body axis k by angle phi = dt pi_k / I_k: the body turns by +phi about its own
// axis k (q <- q (x) rot_k(phi)), the body-frame momentum pi by -phi about the same axis.
void rotate_about_principal(int k, double dt, const Vec3& I, Quat& q, Vec3& pi) {
    const double comp[3] = {pi.x, pi.y, pi.z};
    const double inertia[3] = {I.x, I.y, I.z};
    const double phi = dt * comp[k] / inertia[k];
    const double c = std::cos(phi), s = std::sin(phi);
    const double hc = std::cos(0.5 * phi), hs = std::sin(0.5 * phi);
    Quat r{hc, 0, 0, 0};
    // pi' = rot_k(-phi) pi
    if (k == 0) {
        r.x = hs;
        pi = {pi.x, c * pi.y + s * pi.z, -s * pi.y + c * pi.z};
    } else if (k == 1) {
        r.y = hs;
        pi = {c * pi.x - s * pi.z, pi.y, s * pi.x + c * pi.z};
    } else {
        r.z = hs;
        pi = {c * pi.x + s * pi.y, -s * pi.x + c * pi.y, pi.z};
    }
    q = q * r;
}

}  // namespace

Quat free_rotation(const Quat& q0, const Vec3& L, const Vec3& I, double dt) {
    Quat q = q0;
    Vec3 pi = rotate_inverse(q, L);
    const double h = 0.5 * dt;
    rotate_about_principal(0, h, I, q, pi);
    rotate_about_principal(1, h, I, q, pi);
    rotate_about_principal(2, dt, I, q, pi);
    rotate_about_principal(1, h, I, q, pi);
    rotate_about_principal(0, h, I, q, pi);
    return normalized(q);
}

void reduce_clump_loads(const Model& m, State& s) {
    Clumps& c = s.clumps;
#pragma omp for schedule(static)
    for (int b = 0; b < c.nb; ++b) {
        const Vec3 X{c.x[b], c.y[b], c.z[b]};
        Vec3 f = c.mass[b] * m.gravity, t;
        for (int k = c.member_start[b]; k < c.member_start[b + 1]; ++k) {
            const int i = c.member[k];
            const Vec3 fi{s.fx[i], s.fy[i], s.fz[i]};
            f += fi;
            t += cross(Vec3{s.x[i], s.y[i], s.z[i]} - X, fi) + Vec3{s.tx[i], s.ty[i], s.tz[i]};
        }
        set_vec3(c.fx, c.fy, c.fz, b, f);
        set_vec3(c.tx, c.ty, c.tz, b, t);
    }
}

namespace {

void kick(Clumps& c, int b, double h) {
    const double im = c.inv_mass[b];
    c.vx[b] += h * c.fx[b] * im;
    c.vy[b] += h * c.fy[b] * im;
    c.vz[b] += h * c.fz[b] * im;
    c.lx[b] += h * c.tx[b];
    c.ly[b] += h * c.ty[b];
    c.lz[b] += h * c.tz[b];
}

void set_angular_velocity(State& s, int b) {
    const Vec3 w = clump_angular_velocity(s, b);
    s.clumps.wx[b] = w.x;
    s.clumps.wy[b] = w.y;
    s.clumps.wz[b] = w.z;
}

}  // namespace

void integrate_clumps_first_half(const Model& m, State& s) {
    Clumps& c = s.clumps;
    const double h = 0.5 * m.dt, dt = m.dt;
#pragma omp for schedule(static) nowait
    for (int b = 0; b < c.nb; ++b) {
        kick(c, b, h);
        c.x[b] += dt * c.vx[b];
        c.y[b] += dt * c.vy[b];
        c.z[b] += dt * c.vz[b];
        const Quat q = free_rotation(clump_orientation(c, b), {c.lx[b], c.ly[b], c.lz[b]},
                                     {c.i1[b], c.i2[b], c.i3[b]}, dt);
        c.qw[b] = q.w;
        c.qx[b] = q.x;
        c.qy[b] = q.y;
        c.qz[b] = q.z;
        set_angular_velocity(s, b);
        place_clump_members(s, b);
    }
}

void integrate_clumps_second_half(const Model& m, State& s) {
    Clumps& c = s.clumps;
    const double h = 0.5 * m.dt;
#pragma omp for schedule(static) nowait
    for (int b = 0; b < c.nb; ++b) {
        kick(c, b, h);
        set_angular_velocity(s, b);
        set_clump_member_velocities(s, b);
    }
}

}  // namespace rheo
