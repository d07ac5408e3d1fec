// clump_template.h: a multisphere clump template (a rigid body made of overlapping spheres).
//
// make_template() takes member spheres in any frame, computes the mass properties of their UNION
// (not the sum; particles/sphere_union.h), and stores the members relative to the centre of mass
// in the PRINCIPAL frame, so the body-frame inertia is diagonal: diag(I1, I2, I3), I1 <= I2 <= I3,
// per unit density (multiply by the density for kg m^2). Mass = density * volume.
// Frames: p_principal = rotation^T (p_input - com_input); rotation's columns are the principal
// axes in the input frame, det(rotation) = +1.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "core/vec3.h"

namespace rheo {

struct ClumpTemplate {
    std::string name;
    std::vector<Vec3> offsets;      // member centres: principal frame, centre of mass at 0 [m]
    std::vector<double> radii;      // member radii [m]
    double volume = 0.0;            // of the union [m^3]
    double d_equivalent = 0.0;      // volume-equivalent diameter (6 V / pi)^(1/3) [m]
    std::array<double, 3> principal_moments{};  // I1 <= I2 <= I3 per unit density [m^5]
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // input frame <- principal frame
    Vec3 com_input;                 // centre of mass in the input frame [m]
    double sphericity_ideal = 0.0;  // of the ideal shape it approximates (NaN if none)
    double sphericity_union = 0.0;  // Wadell sphericity of the union (volume and area above)
    double surface_area_union = 0.0;  // outer surface area of the union [m^2]
    bool mass_properties_exact = false;  // members disjoint: closed form, no quadrature
};

// Throws InputError naming the template for: no members, offsets and radii of different
// lengths, a non-finite offset, a radius that is not finite and > 0, a zero or non-finite volume.
ClumpTemplate make_template(const std::string& name, const std::vector<Vec3>& offsets,
                            const std::vector<double>& radii, double sphericity_ideal);

// Exact similarity scaling to volume-equivalent diameter d_v: lengths x s, volume x s^3, area
// x s^2, inertia per unit density x s^5, s = d_v / d_equivalent; sphericities and frame unchanged.
ClumpTemplate scale_to_equivalent_diameter(const ClumpTemplate& tpl, double d_v);

}  // namespace rheo
