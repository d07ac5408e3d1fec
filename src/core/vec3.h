// vec3.h: the 3-vector used everywhere in rheodem.
//
// A plain aggregate of three doubles with the handful of operators the physics needs. It is
// header-only and constexpr so that contact kernels (src/contact/) can use it without depending
// on anything else. State arrays do NOT store Vec3 (they are structure-of-arrays, one array per
// component); Vec3 is the register-level type that kernels load into and store out of.
#pragma once

#include <cmath>

namespace rheo {

struct Vec3 {
    double x = 0.0;
    double y = 0.0;
    double z = 0.0;

    constexpr Vec3& operator+=(const Vec3& o) noexcept { x += o.x; y += o.y; z += o.z; return *this; }
    constexpr Vec3& operator-=(const Vec3& o) noexcept { x -= o.x; y -= o.y; z -= o.z; return *this; }
    constexpr Vec3& operator*=(double s) noexcept { x *= s; y *= s; z *= s; return *this; }
};

constexpr Vec3 operator+(const Vec3& a, const Vec3& b) noexcept { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
constexpr Vec3 operator-(const Vec3& a, const Vec3& b) noexcept { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
constexpr Vec3 operator-(const Vec3& a) noexcept { return {-a.x, -a.y, -a.z}; }
constexpr Vec3 operator*(double s, const Vec3& a) noexcept { return {s * a.x, s * a.y, s * a.z}; }
constexpr Vec3 operator*(const Vec3& a, double s) noexcept { return {s * a.x, s * a.y, s * a.z}; }
constexpr Vec3 operator/(const Vec3& a, double s) noexcept { return {a.x / s, a.y / s, a.z / s}; }
constexpr bool operator==(const Vec3& a, const Vec3& b) noexcept { return a.x == b.x && a.y == b.y && a.z == b.z; }

constexpr double dot(const Vec3& a, const Vec3& b) noexcept { return a.x * b.x + a.y * b.y + a.z * b.z; }
constexpr Vec3 cross(const Vec3& a, const Vec3& b) noexcept {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
constexpr double norm2(const Vec3& a) noexcept { return dot(a, a); }
inline double norm(const Vec3& a) noexcept { return std::sqrt(dot(a, a)); }

// Unit vector; returns the zero vector for a zero input (callers test the length first where it
// matters).
inline Vec3 normalized(const Vec3& a) noexcept {
    const double l = norm(a);
    return l > 0.0 ? a / l : Vec3{};
}

// Component along a unit vector n removed: the projection onto the plane normal to n.
constexpr Vec3 reject(const Vec3& a, const Vec3& n) noexcept { return a - dot(a, n) * n; }

inline bool is_finite(const Vec3& a) noexcept {
    return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}

}  // namespace rheo

namespace rheo {
// Below this many particles the step runs on one thread: starting a parallel region costs more
// than the work (and results are the same either way).
inline constexpr int kParallelMinParticles = 1024;
}  // namespace rheo
