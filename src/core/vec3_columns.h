// vec3_columns.h: a Vec3 written to, or read from, entry i of three structure-of-arrays columns
// (x, y, z; e.g. State::vx, vy, vz).
#pragma once

#include <cstddef>

#include "core/vec3.h"

namespace rheo {

template <class Column>
inline void set_vec3(Column& x, Column& y, Column& z, std::size_t i, const Vec3& v) noexcept {
    x[i] = v.x;
    y[i] = v.y;
    z[i] = v.z;
}

template <class Column>
inline Vec3 get_vec3(const Column& x, const Column& y, const Column& z, std::size_t i) noexcept {
    return Vec3{x[i], y[i], z[i]};
}

}  // namespace rheo
