// liggghts_export.cpp: see liggghts_export.h.
#include "run/liggghts_export.h"

#include <cmath>
#include <filesystem>
#include <sstream>

#include <fmt/format.h>

#include "core/error.h"
#include "io/atomic_file.h"
#include "ft4/helix_traverse.h"
#include "mesh/stl.h"
#include "run/ft4_case.h"

namespace rheo {

namespace {

const MaterialConfig& material_named(const Config& c, const std::string& name) {
    for (const auto& mc : c.materials)
        if (mc.name == name) return mc;
    throw InputError(fmt::format("{}: material '{}' not found", c.source, name));
}

// A per-type-pair table of one [pairs] key, row-major, from the case's [pairs] (missing pairs:
// the key's default).
std::string pair_table(const Config& c, const Model& m, const PairKey& key) {
    std::string s = fmt::format("{}", m.n_materials);
    for (int a = 0; a < m.n_materials; ++a)
        for (int b = 0; b < m.n_materials; ++b) {
            double v = key.def;
            for (const auto& p : c.pairs)
                if ((p.a == m.material_name[a] && p.b == m.material_name[b]) ||
                    (p.b == m.material_name[a] && p.a == m.material_name[b]))
                    v = key.of(p);
            s += fmt::format(" {:.17g}", v);
        }
    return s;
}

}  // namespace

void write_liggghts_inputs(const std::string& dir, const Config& c, const Model& m,
                           const ParticleSet& ps, int blade, const Motion& drive,
                           std::int64_t steps, const std::string& extra_params) {
    namespace fs = std::filesystem;
    fs::create_directories(dir);
    const fs::path d(dir);
    const MeshBody& body = m.meshes[static_cast<std::size_t>(blade)];
    const MotionSegment& seg = drive.segments.at(0);

    // Blade at its start pose (world frame).
    TriangleMesh mesh = body.mesh;
    for (auto& v : mesh.vertices) v = drive.origin0 + rotate_about(body.axis, drive.theta0, v);
    write_stl((d / "blade.stl").string(), mesh, false, 1.0, "rheodem_bench_blade");
    double blade_top = -INFINITY;
    for (const auto& v : mesh.vertices) blade_top = std::max(blade_top, v.z);

    // Bed.
    const double rv = 0.5 * c.vessel_diameter, zf = c.vessel_floor_z;
    double top = zf;
    for (std::size_t i = 0; i < ps.size(); ++i) top = std::max(top, ps.position[i].z + ps.radius[i]);
    const double lo = -rv - 2e-3, hi = rv + 2e-3, zlo = zf - 2e-3, zhi = std::max(top, blade_top) + 5e-3;
    std::ostringstream os;
    os << "LIGGGHTS data file written by rheodem bench\n\n";
    os << fmt::format("{} atoms\n{} atom types\n\n", ps.size(), m.n_materials);
    os << fmt::format("{:.17g} {:.17g} xlo xhi\n{:.17g} {:.17g} ylo yhi\n{:.17g} {:.17g} zlo zhi\n\n",
                      lo, hi, lo, hi, zlo, zhi);
    os << "Atoms\n\n";
    for (std::size_t i = 0; i < ps.size(); ++i)
        os << fmt::format("{} {} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", i + 1, ps.material[i] + 1,
                          2 * ps.radius[i], m.material_density[ps.material[i]], ps.position[i].x,
                          ps.position[i].y, ps.position[i].z);
    os << "\nVelocities\n\n";
    for (std::size_t i = 0; i < ps.size(); ++i)
        os << fmt::format("{} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}\n", i + 1, ps.velocity[i].x,
                          ps.velocity[i].y, ps.velocity[i].z, ps.angular_velocity[i].x,
                          ps.angular_velocity[i].y, ps.angular_velocity[i].z);
    write_file_atomic((d / "bed.data").string(), os.str());

    // Materials per atom type.
    std::string youngs = "", poisson = "";
    for (int k = 0; k < m.n_materials; ++k) {
        const MaterialConfig& mc = material_named(c, m.material_name[k]);
        youngs += fmt::format(" {:.17g}", mc.youngs_modulus);
        poisson += fmt::format(" {:.17g}", mc.poisson_ratio);
    }
    std::ostringstream mat;
    mat << "# materials.in: written by rheodem bench (one atom type per material:";
    for (int k = 0; k < m.n_materials; ++k) mat << fmt::format(" {}={}", k + 1, m.material_name[k]);
    mat << ")\n";
    mat << "fix m1 all property/global youngsModulus peratomtype" << youngs << "\n";
    mat << "fix m2 all property/global poissonsRatio peratomtype" << poisson << "\n";
    int fix = 3;  // every key the contact model table gives a LIGGGHTS name (contact/models.h)
    for (const PairKey& key : contact_table().keys)
        if (!key.liggghts.empty())
            mat << "fix m" << fix++ << " all property/global " << key.liggghts << " peratomtypepair "
                << pair_table(c, m, key) << "\n";
    write_file_atomic((d / "materials.in").string(), mat.str());

    // Run variables.
    int vessel_type = 1;
    for (const auto& w : m.walls) vessel_type = w.material + 1;
    std::ostringstream par;
    par << "# params.in: written by rheodem bench\n";
    par << fmt::format("variable dt equal {:.17g}\n", m.dt);
    par << fmt::format("variable nsteps equal {}\n", steps);
    par << fmt::format("variable skin equal {:.17g}\n", m.skin);
    par << fmt::format("variable zfloor equal {:.17g}\n", zf);
    par << fmt::format("variable rvessel equal {:.17g}\n", rv);
    par << fmt::format("variable vessel_type equal {}\n", vessel_type);
    par << fmt::format("variable blade_type equal {}\n", body.material + 1);
    par << fmt::format("variable vz equal {:.17g}\n", seg.velocity.z);
    par << fmt::format("variable period equal {:.17g}\n", 2 * M_PI / std::fabs(seg.omega));
    par << fmt::format("variable axis_z equal {}\n", seg.omega >= 0 ? 1 : -1);
    par << extra_params;
    write_file_atomic((d / "params.in").string(), par.str());
}

nlohmann::ordered_json export_liggghts_test(const std::string& case_path,
                                            const std::vector<std::string>& overrides,
                                            const std::string& bed, const std::string& dir,
                                            int output_every) {
    const CaseOnBed cb = compile_with_bed(case_path, bed, overrides);
    const Config& c = cb.config;
    const Model& m = cb.compiled.model;
    if (c.vessel_diameter <= 0)
        throw InputError(fmt::format("{}: export-liggghts needs a [vessel] preset", case_path));
    if (c.program.preset == "none")
        throw InputError(fmt::format("{}: export-liggghts needs an FT4 [program] with a test step", case_path));
    const int b = blade_index(m, case_path);
    const MeshBody& body = m.meshes[static_cast<std::size_t>(b)];
    const TestHelix th = first_test_helix(c);
    const TestTraverse tt = first_test_traverse(c, m, cb.compiled.particles, b, case_path);
    const double tan_alpha = std::tan(std::fabs(th.angle_deg * M_PI / 180.0));
    const std::string extra = fmt::format("variable out_every equal {}\n", output_every);
    write_liggghts_inputs(dir, c, m, cb.compiled.particles, b, tt.drive, tt.steps, extra);
    nlohmann::ordered_json j;
    j["case_file"] = std::filesystem::absolute(case_path).string();
    j["overrides"] = overrides;
    j["bed"] = std::filesystem::absolute(bed).string();
    j["particles"] = cb.compiled.particles.size();
    j["bed_top_mm"] = 1e3 * tt.bed_top;
    j["start_height_mm"] = 1e3 * tt.start_height;
    j["stop_height_mm"] = 1e3 * tt.stop_height;
    j["steps"] = tt.steps;
    j["dt_s"] = m.dt;
    j["output_every"] = output_every;
    j["tip_speed_mm_per_s"] = 1e3 * th.tip_speed;
    j["helix_angle_deg"] = th.angle_deg;
    j["axial_speed_mm_per_s"] = 1e3 * tt.axial_speed;
    j["omega_rad_per_s"] = tt.drive.segments[0].omega;
    j["tip_radius_mm"] = 1e3 * body.tip_radius;
    j["tan_alpha"] = tan_alpha;
    j["blade_triangles"] = body.mesh.triangles.size();
    write_file_atomic((std::filesystem::path(dir) / "test.json").string(), j.dump(2) + "\n");
    return j;
}

}  // namespace rheo
