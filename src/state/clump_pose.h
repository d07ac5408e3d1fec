// clump_pose.h: the members of a multisphere clump (state/clumps.h) from the clump's pose and
// motion, and its angular velocity from its angular momentum. Part of what a State is: make_state
// places the members of a new clump with them, the clump integrator (dynamics/rigid_body.h) after
// every rotation.
#pragma once

#include "core/quat.h"
#include "core/vec3.h"
#include "state/clumps.h"
#include "state/state.h"

namespace rheo {

// Orientation of clump b (body principal frame -> world).
inline Quat clump_orientation(const Clumps& c, int b) { return {c.qw[b], c.qx[b], c.qy[b], c.qz[b]}; }

// World angular velocity from L and q: w = R I^-1 R^T L.
inline Vec3 clump_angular_velocity(const State& s, int b) {
    const Clumps& c = s.clumps;
    const Quat q = clump_orientation(c, b);
    const Vec3 pi = rotate_inverse(q, {c.lx[b], c.ly[b], c.lz[b]});
    return rotate(q, {pi.x / c.i1[b], pi.y / c.i2[b], pi.z / c.i3[b]});
}

namespace detail {

// Member k of clump b: position (if `move`), velocity and angular velocity from the clump's pose
// and motion. Positions and velocities use the same world offset r = R o, so a clump rebuilt from
// its pose (a saved bed) has bit-identical members.
template <bool move>
void set_clump_members(State& s, int b) {
    const Clumps& c = s.clumps;
    const Quat q = clump_orientation(c, b);
    const Vec3 X{c.x[b], c.y[b], c.z[b]}, V{c.vx[b], c.vy[b], c.vz[b]};
    const Vec3 w{c.wx[b], c.wy[b], c.wz[b]};
    for (int k = c.member_start[b]; k < c.member_start[b + 1]; ++k) {
        const int i = c.member[k];
        const Vec3 r = rotate(q, {c.ox[k], c.oy[k], c.oz[k]});
        const Vec3 v = V + cross(w, r);
        if constexpr (move) {
            s.x[i] = X.x + r.x;
            s.y[i] = X.y + r.y;
            s.z[i] = X.z + r.z;
        }
        s.vx[i] = v.x;
        s.vy[i] = v.y;
        s.vz[i] = v.z;
        s.wx[i] = w.x;
        s.wy[i] = w.y;
        s.wz[i] = w.z;
    }
}

}  // namespace detail

// Members of clump b from its pose and motion: x_i = X + R o_i, v_i = V + w x (R o_i), w_i = w.
inline void place_clump_members(State& s, int b) { detail::set_clump_members<true>(s, b); }

// The members' velocities and angular velocities only (their positions stay).
inline void set_clump_member_velocities(State& s, int b) { detail::set_clump_members<false>(s, b); }

}  // namespace rheo
