// coarse_grain.cpp: the coarse-graining scaling of particle and contact parameters.
#include "particles/coarse_grain.h"

#include <cmath>

#include <fmt/format.h>

#include "core/error.h"

namespace rheo {

CoarseGrained coarse_grain(const GrainParameters& real, double s, CohesionScaling cohesion,
                           const std::string& key) {
    if (!(s >= 1.0) || std::isinf(s))
        throw InputError(fmt::format("{} = {}: must be a finite scale factor >= 1 (1 = off)", key, s));
    CoarseGrained out;
    out.parameters = real;
    out.parameters.diameter = real.diameter * s;
    if (cohesion == CohesionScaling::bond_number)
        out.parameters.cohesion_energy_density = real.cohesion_energy_density * s;
    out.count_factor = 1.0 / (s * s * s);
    out.time_step_factor = s;
    return out;
}

}  // namespace rheo
