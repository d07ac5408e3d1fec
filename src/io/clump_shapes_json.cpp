// clump_shapes_json.cpp: see clump_shapes_json.h.
#include "io/clump_shapes_json.h"

#include <cmath>

namespace rheo {

nlohmann::json clump_shapes_json(const Model& m) {
    nlohmann::json out = nlohmann::json::array();
    for (const ClumpShape& s : m.clump_shapes) {
        double dmin = INFINITY, dmax = 0;
        for (double r : s.radii) {
            dmin = std::min(dmin, 2 * r);
            dmax = std::max(dmax, 2 * r);
        }
        nlohmann::json j = {{"name", s.name},
                            {"nominal_diameter_m", s.nominal_diameter},
                            {"spheres", s.radii.size()},
                            {"sphere_diameter_min_m", dmin},
                            {"sphere_diameter_max_m", dmax},
                            {"union_volume_m3", s.volume},
                            {"union_equivalent_diameter_m", s.d_equivalent},
                            {"principal_moments_per_density_m5",
                             {s.inertia_per_density.x, s.inertia_per_density.y, s.inertia_per_density.z}},
                            {"bounding_radius_m", s.bounding_radius},
                            {"sphericity_union", s.sphericity_union}};
        j["sphericity_ideal"] = std::isfinite(s.sphericity_ideal) ? nlohmann::json(s.sphericity_ideal)
                                                                  : nlohmann::json(nullptr);
        out.push_back(j);
    }
    return out;
}

}  // namespace rheo
