// ft4_case.cpp: see ft4_case.h.
#include "run/ft4_case.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "config/load_config.h"
#include "core/error.h"
#include "ft4/helix_traverse.h"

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

TestTraverse first_test_traverse(const Config& c, const Model& m, const ParticleSet& particles, int blade,
                                 const std::string& source) {
    const MeshBody& body = m.meshes[static_cast<std::size_t>(blade)];
    const TestHelix th = first_test_helix(c);
    const double floor_z = c.vessel_floor_z;
    const State probe = make_state(m, particles);
    TestTraverse t;
    t.bed_top = bed_top(probe, floor_z, 0.5 * c.vessel_diameter) - floor_z;
    const double h0 = th.start_height >= 0 ? th.start_height : t.bed_top + c.program.start_clearance;
    const double h1 = th.stop_height >= 0 ? th.stop_height : c.program.stop_height;
    if (!(h1 < h0))
        throw InputError(fmt::format("{}: the test would start at {:.4g} mm (bed top {:.4g} mm + clearance) "
                                     "and stop at {:.4g} mm: not a downward traverse", source,
                                     1e3 * h0, 1e3 * t.bed_top, 1e3 * h1));
    const HelixTraverse ht = helix_traverse(0.0, h0, h1, th.tip_speed, th.angle_deg, body.tip_radius, m.dt);
    t.start_height = h0;
    t.steps = ht.steps;
    t.axial_speed = ht.axial_speed;
    t.stop_height = h0 - ht.steps * m.dt * ht.axial_speed;
    t.drive.origin0 = {0, 0, floor_z + h0};
    t.drive.theta0 = 0.0;
    t.drive.segments = {ht.segment};
    return t;
}

}  // namespace rheo
