// motion.h: prescribed motion of mesh bodies as a timeline of segments.
//
// A body moves rigidly: its origin O(t) translates and it rotates by theta(t) about a fixed unit
// axis a through O (MeshBody::axis). Within a segment the velocities are constant, so the pose is integrated in
// closed form (no drift, exact at segment ends):
//   O(t) = O_0 + sum_k V_k * clamp(t - t0_k, 0, t1_k - t0_k),   theta(t) likewise with omega_k.
// The FT4 helix is given the FT4 way (ft4.md section 3.1): tip speed v_tip and helix angle alpha,
//   omega = v_tip / R   (R = blade tip radius),   v_axial = v_tip tan|alpha|,
// with the sign convention (docs/mesh.md, docs/ft4.md):
//   rotation sense  omega = sign(alpha) * sign(v_axial_signed) * v_tip / R  about +axis,
// so a downward traverse (along -axis) with alpha < 0 turns the blade counter-clockwise seen from
// +axis (the paper's "anticlockwise"): the twisted plates' lower faces lead and push the powder
// down and ahead of the blade, the FT4 compacting ("bulldozing") sense; alpha > 0 on the way
// down turns it clockwise: the slicing sense.
#pragma once

#include <string>
#include <vector>

#include "core/vec3.h"

namespace rheo {

struct MotionSegment {
    double t0 = 0, t1 = 0;       // [s] active on [t0, t1)
    Vec3 velocity;               // [m/s] of the origin
    double omega = 0;            // [rad/s] about the axis
    std::string label;           // from the case ("helix", "pause", or the user's label)
    bool helix = false;
    double helix_angle_deg = 0;  // [deg] signed, helix only
    double tip_speed = 0;        // [m/s] helix only
    bool down = true;            // helix only
};

// A load-controlled drive (docs/mesh.md "Servo bodies"): the body moves along its axis a to hold a
// target normal stress on its face, and turns at a constant omega. Each step (dynamics/servo_drive.h)
// the axial load of the previous step F = F_particles.a (the particles push the body along +a) gives
//   sigma = F / area,   sigma_t(t) = stress * min(1, t / ramp_time)   (stress at once if ramp_time = 0),
//   u = clamp(gain * (sigma_t - sigma) / stress * max_speed, -max_speed, max_speed),
// and the body's velocity is -u a (it advances along -a while under-loaded, backs off when
// over-loaded); origin += -u a dt, theta += omega dt. The pose is integrated, not closed form, and
// is part of the drive (saved in checkpoints).
struct ServoDrive {
    bool active = false;
    Vec3 axis{0, 0, 1};          // unit, the body's axis (world)
    double stress = 0;           // [Pa] target normal stress after the ramp
    double area = 0;             // [m^2] loaded area (force / area = stress)
    double max_speed = 0;        // [m/s] largest axial speed
    double gain = 1;             // [-] proportional gain
    double ramp_time = 0;        // [s] the target rises linearly from 0 over this time
    double omega = 0;            // [rad/s] constant rotation about the axis
    // Integrated state:
    double time = 0;             // [s] since the drive started
    Vec3 origin;                 // [m] body origin
    double theta = 0;            // [rad]
    double speed = 0;            // [m/s] u of the last update (velocity -u a)
    double measured = 0;         // [Pa] sigma of the last update
    double target = 0;           // [Pa] sigma_t of the last update
};

// The timeline of one body about its fixed axis (MeshBody::axis). The case's is compiled into
// MeshBody::motion; the one a run follows is the body's drive in the State (State::drives), which
// a program replaces between steps (run/program_run.cpp) while the Model stays as compiled.
struct Motion {
    Vec3 origin0;                // [m] origin before the first segment
    double theta0 = 0;           // [rad] angle before the first segment
    std::vector<MotionSegment> segments;  // sorted, contiguous from t = 0
    ServoDrive servo;            // when active, it alone moves the body (no segments)

    // Pose at time t: origin and angle (a servo: its integrated pose, whatever t).
    void pose(double t, Vec3& origin, double& theta) const;
    // Velocity at time t (the segment containing t; zero outside every segment; a servo: its own).
    void velocity(double t, Vec3& v, double& omega) const;
    // Index of the segment containing t, or -1.
    int segment_at(double t) const;
    double end_time() const { return segments.empty() ? 0.0 : segments.back().t1; }
};

// A body held still with its origin at (0, 0, z) (absolute, m) and angle theta (rad): no segments,
// no servo. The program runner parks and places bodies with it (run/program_run.cpp,
// run/module_steps.cpp).
inline Motion held(double z, double theta) {
    Motion mo;
    mo.origin0 = {0, 0, z};
    mo.theta0 = theta;
    return mo;
}

// Rotation of p by angle theta about unit axis a (Rodrigues' formula).
// The same with c = cos(theta), s = sin(theta) given (one pair per body and step in the contact
// pass); rotate_about is exactly rotate_cs(a, cos(theta), sin(theta), p).
inline Vec3 rotate_cs(const Vec3& a, double c, double s, const Vec3& p) {
    return c * p + s * cross(a, p) + ((1.0 - c) * dot(a, p)) * a;
}
inline Vec3 rotate_about(const Vec3& a, double theta, const Vec3& p) {
    return rotate_cs(a, std::cos(theta), std::sin(theta), p);
}

}  // namespace rheo
