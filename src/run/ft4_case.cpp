// ft4_case.cpp: see ft4_case.h.
#include "run/ft4_case.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "config/load_config.h"
#include "core/error.h"

namespace rheo {

TestHelix first_test_helix(const Config& c) {
    TestHelix h;
    for (const auto& st : c.program.steps)
        if (st.kind == ProgramStepKind::test) {
            h.tip_speed = st.tip_speed;
            h.angle_deg = st.helix_angle_deg;
            h.start_height = st.start_height;
            h.stop_height = st.stop_height;
            break;
        }
    return h;
}

int blade_index(const Model& m, const std::string& source) {
    for (std::size_t b = 0; b < m.meshes.size(); ++b)
        if (m.meshes[b].name == "blade") return static_cast<int>(b);
    throw InputError(fmt::format("{}: the case has no blade ([blade] preset)", source));
}

void use_bed(Config& c, const std::string& bed) {
    ParticlesConfig& pc = c.particles;
    pc.spheres.clear();
    pc.clumps.clear();
    pc.lattice.enabled = false;
    pc.random.enabled = false;
    pc.files = {ParticleFileConfig{std::filesystem::absolute(bed).string(), 1.0}};
}

CaseOnBed compile_with_bed(const std::string& case_path, const std::string& bed,
                           const std::vector<std::string>& overrides) {
    Config c = load_config_file(case_path, overrides, true).config;
    use_bed(c, bed);
    CompiledCase compiled = compile(c);
    return {std::move(c), std::move(compiled)};
}

double bed_top(const State& s, double floor_z, double vessel_r) {
    double top = floor_z;
    for (int i = 0; i < s.n; ++i)
        if (std::hypot(s.x[i], s.y[i]) <= vessel_r) top = std::max(top, s.z[i] + s.radius[i]);
    return top;
}

}  // namespace rheo
