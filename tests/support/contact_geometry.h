// contact_geometry.h: the contact inputs of the kernel tests (test_kernels_cohesion.cpp,
// test_kernels_rolling.cpp): Hertz material-pair parameters and the geometry of a pair along z
// or of a sphere on a wall, as the force passes fill them.
#pragma once

#include <cmath>
#include <numbers>

#include "contact/contact_types.h"

namespace rheo::test {

// The elastic and restitution parameters of two identical materials (E, nu, e), mixed as
// model/compile.cpp does; the rest left at their defaults.
inline PairParams hertz_params(double young, double nu, double e) {
    PairParams p;
    p.y_eff = 1.0 / (2.0 * (1.0 - nu * nu) / young);
    p.g_eff = 1.0 / (2.0 * 2.0 * (2.0 - nu) * (1.0 + nu) / young);
    p.restitution = e;
    const double le = std::log(e);
    p.beta = le / std::sqrt(le * le + std::numbers::pi * std::numbers::pi);
    return p;
}

// A pair along z (n from j to i = +z) with overlap delta, at rest.
inline ContactGeometry pair_geometry(double r_i, double r_j, double delta, double m_i = 1e-5, double m_j = 1e-5) {
    ContactGeometry g;
    g.n = {0.0, 0.0, 1.0};
    g.overlap = delta;
    g.r_i = r_i;
    g.r_j = r_j;
    g.r_eff = r_i * r_j / (r_i + r_j);
    g.m_i = m_i;
    g.m_j = m_j;
    g.m_eff = m_i * m_j / (m_i + m_j);
    return g;
}

// A sphere on a wall below it (n = +z) with overlap delta, at rest.
inline ContactGeometry wall_geometry(double r_i, double delta, double m_i = 1e-5) {
    ContactGeometry g;
    g.n = {0.0, 0.0, 1.0};
    g.overlap = delta;
    g.r_i = r_i;
    g.r_eff = r_i;
    g.m_i = m_i;
    g.m_eff = m_i;
    g.wall = true;
    return g;
}

}  // namespace rheo::test
