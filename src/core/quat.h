// quat.h: unit quaternions for rigid-body orientation (clumps). q = (w, x, y, z) maps body-frame
// vectors to the world frame: v_world = q v_body q*. Header-only, like vec3.h.
#pragma once

#include <cmath>

#include "core/vec3.h"

namespace rheo {

struct Quat {
    double w = 1.0, x = 0.0, y = 0.0, z = 0.0;
};

constexpr Quat operator*(const Quat& a, const Quat& b) noexcept {
    return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
            a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
            a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
            a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

inline Quat normalized(const Quat& q) noexcept {
    const double l = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
    return {q.w / l, q.x / l, q.y / l, q.z / l};
}

// Rotation by `angle` [rad] about the unit axis.
inline Quat axis_angle(const Vec3& axis, double angle) noexcept {
    const double s = std::sin(0.5 * angle);
    return {std::cos(0.5 * angle), s * axis.x, s * axis.y, s * axis.z};
}

// World image of a body-frame vector: R(q) v.
constexpr Vec3 rotate(const Quat& q, const Vec3& v) noexcept {
    // v + 2 w (u x v) + 2 u x (u x v), u = (x, y, z)
    const Vec3 u{q.x, q.y, q.z};
    const Vec3 t = 2.0 * cross(u, v);
    return v + q.w * t + cross(u, t);
}

// Body-frame image of a world vector: R(q)^T v.
constexpr Vec3 rotate_inverse(const Quat& q, const Vec3& v) noexcept {
    return rotate(Quat{q.w, -q.x, -q.y, -q.z}, v);
}

}  // namespace rheo
