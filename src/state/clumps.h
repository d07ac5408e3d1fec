// clumps.h: the rigid bodies (multisphere clumps) of a run, structure-of-arrays.
//
// A clump is a rigid union of member spheres (particles with State::body >= 0). Its members stay
// ordinary particles for contact detection and forces (pairs inside one clump are excluded from
// the neighbour list); the clump owns the dynamics: after the force gather the members' forces
// and torques are summed into the clump's (dynamics/rigid_body.h), which is integrated with its
// principal inertia and a quaternion, and the members are placed and given velocities from it.
#pragma once

#include <cstdint>
#include <vector>

namespace rheo {

struct Clumps {
    int nb = 0;                              // number of clumps
    std::vector<std::int64_t> id;            // (nb) clump id (stable, for output)
    std::vector<int> shape;                  // (nb) index into Model::clump_shapes
    std::vector<int> material;               // (nb)
    // Members: particle indices of clump b are member[member_start[b] .. member_start[b+1]),
    // with their body-frame offsets from the centre of mass (principal frame) in the same order.
    std::vector<int> member_start;           // (nb + 1)
    std::vector<int> member;                 // (members)
    std::vector<double> ox, oy, oz;          // [m] (members) body-frame offsets
    // Constant per clump.
    std::vector<double> mass, inv_mass;      // [kg], [1/kg] of the union
    std::vector<double> i1, i2, i3;          // [kg m^2] principal moments (body x, y, z)
    // Pose and motion (world frame).
    std::vector<double> x, y, z;             // [m] centre of mass
    std::vector<double> vx, vy, vz;          // [m/s]
    std::vector<double> qw, qx, qy, qz;      // orientation (body -> world)
    std::vector<double> lx, ly, lz;          // [kg m^2/s] angular momentum about the centre of mass
    std::vector<double> wx, wy, wz;          // [rad/s] angular velocity (derived from L and q)
    // Loads from the last force pass (gravity included), torque about the centre of mass.
    std::vector<double> fx, fy, fz;          // [N]
    std::vector<double> tx, ty, tz;          // [N m]
};

}  // namespace rheo
