// clump_library.cpp: see clump_library.h.
#include "model/clump_library.h"

#include "config/clump_templates.h"

namespace rheo {

ClumpShape to_clump_shape(const ClumpTemplate& t) {
    ClumpShape s;
    s.name = t.name;
    s.offsets = t.offsets;
    s.radii = t.radii;
    s.volume = t.volume;
    s.inertia_per_density = {t.principal_moments[0], t.principal_moments[1], t.principal_moments[2]};
    s.d_equivalent = t.d_equivalent;
    s.sphericity_ideal = t.sphericity_ideal;
    s.sphericity_union = t.sphericity_union;
    s.bounding_radius = bounding_radius(t);
    return s;
}

int ClumpLibrary::index(const std::string& shape, double d_v, const std::string& where) {
    for (std::size_t k = 0; k < keys_.size(); ++k)
        if (keys_[k].first == shape && keys_[k].second == d_v) return static_cast<int>(k);
    shapes_.push_back(to_clump_shape(resolve_template(shape, d_v, pc_, where)));
    shapes_.back().name = shape;
    shapes_.back().nominal_diameter = d_v;
    keys_.emplace_back(shape, d_v);
    return static_cast<int>(shapes_.size()) - 1;
}

}  // namespace rheo
