// clump_library.h: the compiled clump shapes of a case (Model::clump_shapes), one per
// (shape name, volume-equivalent diameter) the case uses, built on first use.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "config/config.h"
#include "model/clump_shape.h"
#include "particles/clump_template.h"

namespace rheo {

// The engine's view of a template (members in the principal frame, inertia per unit density).
ClumpShape to_clump_shape(const ClumpTemplate& t);

class ClumpLibrary {
public:
    ClumpLibrary(const ParticlesConfig& pc, std::vector<ClumpShape>& shapes) : pc_(pc), shapes_(shapes) {}
    // Index into the shapes; `where` names the key for errors (unknown shape, bad template).
    int index(const std::string& shape, double d_v, const std::string& where);
    const ClumpShape& shape(int k) const { return shapes_[k]; }

private:
    const ParticlesConfig& pc_;
    std::vector<ClumpShape>& shapes_;
    std::vector<std::pair<std::string, double>> keys_;
};

}  // namespace rheo
