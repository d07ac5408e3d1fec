// clump_shape.h: a compiled multisphere clump template, as the engine uses it.
//
// compile() builds these from the case's templates (particles/clump_template.h computes the
// union's volume, centre of mass and principal inertia); the members are stored in the principal
// frame about the centre of mass, so a clump's body frame is its principal frame.
#pragma once

#include <string>
#include <vector>

#include "core/vec3.h"

namespace rheo {

// Mass used for a clump member in the contact laws' effective mass (damping, cohesion-free
// normal and tangential dashpots): the whole clump's mass (as LIGGGHTS fix multisphere) or the
// member's share of it (by member sphere volume).
enum class ClumpDampingMass { body, member };

struct ClumpShape {
    std::string name;                 // built-in shape or template name
    double nominal_diameter = 0;      // [m] the diameter the case gave (0 = default size): with the
                                      //     name, the key that finds this shape again (bed files)
    std::vector<Vec3> offsets;        // [m] member centres, principal frame, about the centre of mass
    std::vector<double> radii;        // [m] member radii
    double volume = 0;                // [m^3] volume of the union of the members
    Vec3 inertia_per_density;         // [m^5] principal moments / density (I1 <= I2 <= I3)
    double d_equivalent = 0;          // [m] volume-equivalent diameter (6 V / pi)^(1/3)
    double sphericity_ideal = 0;      // [-] of the ideal shape (NaN for user templates)
    double sphericity_union = 0;      // [-] Wadell sphericity of the union of the members
    double bounding_radius = 0;       // [m] max |offset| + radius
};

}  // namespace rheo
