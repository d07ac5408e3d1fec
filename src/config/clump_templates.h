// clump_templates.h: the clump template a case means by a shape name: a built-in Table 2 shape
// (particles/clump_shapes.h) or one of the case's [[particles.templates]].
//
// Sizes: for a built-in shape `d_v` is the volume-equivalent diameter of the IDEAL shape (the
// paper's d_v = 3 mm; 0 = 3 mm); for a user template it is the volume-equivalent diameter of the
// union of its members (0 = the members as given).
#pragma once

#include <string>

#include "config/config.h"
#include "particles/clump_template.h"

namespace rheo {

bool is_builtin_shape(const std::string& name);

// Throws InputError naming `where` for an unknown name (listing the built-ins and the templates).
ClumpTemplate resolve_template(const std::string& shape, double d_v, const ParticlesConfig& pc,
                               const std::string& where);

// max |offset| + radius over the members [m].
double bounding_radius(const ClumpTemplate& t);

}  // namespace rheo
