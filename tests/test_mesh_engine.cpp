// test_mesh_engine.cpp: triangle-mesh bodies through the whole engine: a triangulated plane
// against the analytic plane, impacts on a face, an edge and a vertex, a rotating blade striking
// a sphere (torque bookkeeping, Newton's third law), the helical-motion energy identity, and the
// STL round trip of the generated blade through the command line.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "support/ball_plate_materials.h"
#include "support/files.h"
#include "support/settling_case.h"
#include "support/state_bytes.h"

#include "dynamics/mesh_forces.h"
#include "mesh/stl.h"
#include "run/simulation.h"
#include "step/step.h"

using namespace rheo;
namespace fs = std::filesystem;

using rheo::test::slurp;

namespace {

fs::path temp_dir(const std::string& name) { return rheo::test::temp_dir("mesh_" + name); }


// A flat square [-L, L]^2 at z = 0, every grid cell split into a fan of 4 triangles around its
// centre: vertices with 4 and with 8 incident triangles, edges in 4 directions.
TriangleMesh fan_square(double L, int cells) {
    TriangleMesh m;
    const double h = 2 * L / cells;
    auto corner = [&](int i, int j) { return j * (cells + 1) + i; };
    for (int j = 0; j <= cells; ++j)
        for (int i = 0; i <= cells; ++i) m.vertices.push_back({-L + i * h, -L + j * h, 0.0});
    for (int j = 0; j < cells; ++j)
        for (int i = 0; i < cells; ++i) {
            const int c = static_cast<int>(m.vertices.size());
            m.vertices.push_back({-L + (i + 0.5) * h, -L + (j + 0.5) * h, 0.0});
            const int a = corner(i, j), b = corner(i + 1, j), d = corner(i + 1, j + 1), e = corner(i, j + 1);
            m.triangles.push_back({a, b, c});
            m.triangles.push_back({b, d, c});
            m.triangles.push_back({d, e, c});
            m.triangles.push_back({e, a, c});
        }
    return m;
}

// A closed axis-aligned box [lo, hi] with outward normals (12 triangles).
TriangleMesh box_mesh(const Vec3& lo, const Vec3& hi) {
    TriangleMesh m;
    for (int k = 0; k < 8; ++k)
        m.vertices.push_back({k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z});
    const int q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (auto& f : q) {
        m.triangles.push_back({f[0], f[1], f[2]});
        m.triangles.push_back({f[0], f[2], f[3]});
    }
    return m;
}

const char* const kMaterials = rheo::test::kBallPlateMaterials;

}  // namespace

// Tolerance: 1e-9 relative (issue 4), also while crossing edges and vertices of the triangulation.
TEST(MeshEngine, TriangulatedPlaneEqualsAnalyticPlane) {
    const fs::path d = temp_dir("plane");
    write_stl((d / "floor.stl").string(), fan_square(0.05, 25), true, 1.0, "floor");
    const std::string sphere = R"(
[run]
dt = 2e-6
steps = 1
gravity = [0, 0, -9.81]
[[particles.spheres]]
position = [-0.02, -0.0143, 0.004999]
velocity = [0.3, 0.2, 0]
angular_velocity = [0, 10, 5]
radius = 0.005
material = "ball"
)";
    Simulation analytic = make_simulation_from_toml(std::string(kMaterials) + sphere + R"(
[[walls]]
kind = "plane"
point = [0, 0, 0]
normal = [0, 0, 1]
material = "plate"
)");
    // The binary STL stores float32: the fan vertices are exactly representable? Not all; use
    // the analytic comparison on what matters: the floor is exactly z = 0 in both.
    Simulation meshed = make_simulation_from_toml(std::string(kMaterials) + sphere + fmt::format(R"(
[[meshes]]
name = "floor"
stl = "{}"
material = "plate"
)", (d / "floor.stl").string()));
    double max_rel = 0;
    int edge_crossings = 0, last_tri = -1;
    for (int k = 0; k < 10000; ++k) {  // 20 ms: slides ~7 mm over many 2-4 mm triangles
        step(analytic.model(), analytic.state);
        step(meshed.model(), meshed.state);
        const State& a = analytic.state;
        const State& b = meshed.state;
        ASSERT_EQ(b.mesh.count[0], a.wall_touch[0]) << "step " << k;
        if (b.mesh.count[0] == 1 && b.mesh.triangle[0] != last_tri) {
            ++edge_crossings;
            last_tri = b.mesh.triangle[0];
        }
        const double fa[6] = {a.fx[0], a.fy[0], a.fz[0], a.tx[0], a.ty[0], a.tz[0]};
        const double fb[6] = {b.fx[0], b.fy[0], b.fz[0], b.tx[0], b.ty[0], b.tz[0]};
        const double scale = std::hypot(fa[0], fa[1], fa[2]) + 1e-30;
        const double tscale = std::hypot(fa[3], fa[4], fa[5]) + 1e-30;
        for (int c = 0; c < 3; ++c) max_rel = std::max(max_rel, std::fabs(fa[c] - fb[c]) / scale);
        for (int c = 3; c < 6; ++c) max_rel = std::max(max_rel, std::fabs(fa[c] - fb[c]) / tscale);
    }
    std::printf("triangulated vs analytic plane: max relative force/torque difference %.3g over "
                "%d triangle changes\n", max_rel, edge_crossings);
    EXPECT_LT(max_rel, 1e-9);
    EXPECT_GE(edge_crossings, 5);  // the path really crossed edges/vertices
}

// Normal impact on a face, an edge and a vertex of a convex box: restitution = input within 1 %.
TEST(MeshEngine, ImpactRestitutionOnFaceEdgeVertex) {
    const fs::path d = temp_dir("impact");
    write_stl((d / "box.stl").string(), box_mesh({-0.02, -0.02, -0.02}, {0.02, 0.02, 0.02}), false, 1.0,
              "box");
    struct Hit {
        const char* name;
        Vec3 dir;  // unit direction from the feature to the sphere centre
        Vec3 feature;
    };
    const double s2 = 1.0 / std::sqrt(2.0), s3 = 1.0 / std::sqrt(3.0);
    const Hit hits[] = {{"face", {0, 0, 1}, {0.005, -0.003, 0.02}},
                        {"edge", {s2, 0, s2}, {0.02, 0.004, 0.02}},
                        {"vertex", {s3, s3, s3}, {0.02, 0.02, 0.02}}};
    for (const Hit& h : hits) {
        const double r = 0.005, gap = 1e-4, v = 0.5;
        const Vec3 x = h.feature + (r + gap) * h.dir;
        const Vec3 vel = -v * h.dir;
        Simulation sim = make_simulation_from_toml(std::string(kMaterials) + fmt::format(R"(
[run]
dt = 1e-6
steps = 1
gravity = [0, 0, 0]
[[particles.spheres]]
position = [{}, {}, {}]
velocity = [{}, {}, {}]
radius = {}
material = "ball"
[[meshes]]
name = "box"
stl = "{}"
material = "plate"
two_sided = false
)", x.x, x.y, x.z, vel.x, vel.y, vel.z, r, (d / "box.stl").string()));
        bool touched = false;
        for (int k = 0; k < 20000; ++k) {
            step(sim.model(), sim.state);
            if (sim.state.mesh.count[0] > 0) touched = true;
            if (touched && sim.state.mesh.count[0] == 0) break;
        }
        ASSERT_TRUE(touched) << h.name;
        const State& s = sim.state;
        const Vec3 vout{s.vx[0], s.vy[0], s.vz[0]};
        const double e = dot(vout, h.dir) / v;
        std::printf("impact on a %s: restitution %.5f (input 0.6)\n", h.name, e);
        EXPECT_NEAR(e, 0.6, 0.006) << h.name;
        // The rebound is along the feature normal: no spurious tangential kick.
        EXPECT_LT(norm(reject(vout, h.dir)), 1e-6 * v) << h.name;
    }
}

// A sphere struck by the rotating 48 mm blade: the body torque about the axis equals
// sum (r x F).axis over the contacts, and the force on the blade is minus the force on the sphere
// (Newton's third law), to round-off (1e-12 relative).
TEST(MeshEngine, BladeStrikesSphereTorqueAndThirdLaw) {
    // Put the sphere in the path of the +x arm at r = 18 mm, 40 degrees ahead of it (the blade
    // turns counter-clockwise), at the mid height of the plate there.
    Simulation probe = make_simulation_from_toml(
        "[run]\ndt = 1e-5\nsteps = 1\n[[meshes]]\nname = \"b\"\npreset = \"ft4-48mm\"\n");
    double zsum = 0;
    int zn = 0;
    for (const Vec3& v : probe.model().meshes[0].mesh.vertices)
        if (v.x > 0 && std::fabs(std::hypot(v.x, v.y) - 0.018) < 0.0005) {
            zsum += v.z;
            ++zn;
        }
    ASSERT_GT(zn, 0);
    const double zc = zsum / zn, ang = 40 * M_PI / 180;
    const std::string text = fmt::format(
        "[run]\ndt = 2e-6\nsteps = 1\ngravity = [0, 0, 0]\n[[particles.spheres]]\n"
        "position = [{}, {}, {}]\nradius = 0.001\n[[meshes]]\nname = \"blade\"\n"
        "preset = \"ft4-48mm\"\n[[meshes.motion]]\nkind = \"move\"\nangular_velocity = 4.0\n"
        "duration = 1.0\n", 0.018 * std::cos(ang), 0.018 * std::sin(ang), zc);
    Simulation sim = make_simulation_from_toml(text);
    int contact_steps = 0;
    double max_torque = 0;
    for (int k = 0; k < 100000 && contact_steps < 400; ++k) {
        step(sim.model(), sim.state);
        const State& s = sim.state;
        const MeshBodyState& bs = s.bodies[0];
        if (bs.contacts == 0) continue;
        ++contact_steps;
        Vec3 f_on_sphere{}, torque{};
        for (int c = 0; c < s.mesh.count[0]; ++c) {
            const Vec3 f{s.mesh.fx[c], s.mesh.fy[c], s.mesh.fz[c]};
            const Vec3 p{s.mesh.px[c], s.mesh.py[c], s.mesh.pz[c]};
            f_on_sphere += f;
            torque += cross(p - bs.origin, -1.0 * f);
        }
        // Third law: the sphere's total force (no gravity, no other contact) is the mesh force.
        const Vec3 total{s.fx[0], s.fy[0], s.fz[0]};
        const double fs = norm(total);
        EXPECT_LT(norm(total - f_on_sphere), 1e-12 * fs);
        EXPECT_LT(norm(bs.force + total), 1e-12 * fs);
        EXPECT_NEAR(bs.torque.z, torque.z, 1e-12 * (std::fabs(torque.z) + 1e-30));
        max_torque = std::max(max_torque, std::fabs(bs.torque.z));
    }
    EXPECT_GT(contact_steps, 10);
    EXPECT_GT(max_torque, 0.0);
    // The blade pushed the sphere forward (counter-clockwise): it moves with +omega about z.
    const State& s = sim.state;
    EXPECT_GT(s.x[0] * s.vy[0] - s.y[0] * s.vx[0], 0.0);
}

// For pure helical motion, the work integral of the power equals the FT4 formula
// int (T/(R tan a) + F) dh, to 1e-6 relative.
TEST(MeshEngine, HelixWorkEqualsFt4Formula) {
    Simulation sim = make_simulation_from_toml(R"(
[run]
dt = 1e-5
steps = 1
[contact]
rolling = "epsd2"
cohesion = "sjkr"
[vessel]
preset = "ft4-25mm"
)" + rheo::test::random_bore_fill(500, "0.02") + R"(
[[meshes]]
name = "blade"
preset = "ft4-23.5mm"
position = [0, 0, 0.021]
[[meshes.motion]]
kind = "pause"
duration = 0.1
[[meshes.motion]]
kind = "helix"
direction = "down"
tip_speed = 0.1
helix_angle_deg = -30
distance = 0.018
)");
    // 0.1 s of settling, then the traverse: 0.018 m at 0.1 tan(30 deg) m/s.
    ASSERT_TRUE(sim.advance(10000 + static_cast<std::int64_t>(
                                        std::ceil(0.018 / (0.1 * std::tan(30 * M_PI / 180)) / 1e-5))))
        << sim.state.diag.failure;
    const MeshBodyState& bs = sim.state.bodies[0];
    std::printf("helix: work %.9g J, FT4 energy %.9g J\n", bs.work, bs.ft4_energy);
    ASSERT_GT(std::fabs(bs.work), 1e-7);
    EXPECT_NEAR(bs.ft4_energy, bs.work, 1e-6 * std::fabs(bs.work));
    EXPECT_NEAR(bs.origin.z, 0.021 - 0.018, 1e-9);
}

TEST(MeshEngine, BladeStlRoundTripAndMalformedStl) {
    const fs::path d = temp_dir("stl");
    const std::string stl = (d / "blade.stl").string();
    const std::string cmd = std::string(RHEODEM_EXE) + " blade --diameter 23.5 --ascii -o " + stl + " > /dev/null";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    Simulation from_file = make_simulation_from_toml(fmt::format(R"(
[run]
dt = 1e-5
steps = 1
[[meshes]]
name = "blade"
stl = "{}"
scale = 1e-3
two_sided = false
)", stl));
    Simulation built_in = make_simulation_from_toml(R"(
[run]
dt = 1e-5
steps = 1
[[meshes]]
name = "blade"
preset = "ft4-23.5mm"
)");
    const TriangleMesh& a = from_file.model().meshes[0].mesh;
    const TriangleMesh& b = built_in.model().meshes[0].mesh;
    ASSERT_EQ(a.triangles.size(), b.triangles.size());
    double worst = 0;
    for (std::size_t t = 0; t < a.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k)
            worst = std::max(worst, norm(a.vertices[a.triangles[t][k]] - b.vertices[b.triangles[t][k]]));
    EXPECT_LT(worst, 1e-9);  // ASCII STL written with enough digits for mm to 1e-9 m
    EXPECT_NEAR(from_file.model().meshes[0].tip_radius, 0.01175, 0.01175 * 0.001);

    // A truncated binary STL through the CLI: exit 2, the message names the file.
    std::ofstream(d / "bad.stl", std::ios::binary) << std::string(84 + 20, '\0');
    std::ofstream(d / "case.toml") << "[run]\ndt = 1e-5\nsteps = 1\n[[meshes]]\nname = \"b\"\nstl = \"bad.stl\"\n";
    const std::string run = std::string(RHEODEM_EXE) + " run " + (d / "case.toml").string() + " -o " +
                            (d / "out").string() + " > " + (d / "log").string() + " 2>&1";
    const int rc = std::system(run.c_str());
    EXPECT_EQ(WEXITSTATUS(rc), 2);
    std::ifstream log(d / "log");
    std::stringstream ss;
    ss << log.rdbuf();
    EXPECT_NE(ss.str().find("bad.stl"), std::string::npos) << ss.str();
    EXPECT_FALSE(fs::exists(d / "out"));
}

// The per-particle cache of mesh candidate triangles (mesh_batch.h, candidates_near) is a
// cache: a bed falling onto the turning 23.5 mm blade gives the same bits with it as with every
// query made directly (cache_slots = 0 makes every list overflow), contacts on the blade included.
TEST(MeshEngine, CandidateCacheGivesTheBitsOfDirectQueries) {
    // No gravity: the blade screws down into a loose cloud of spheres (solid fraction 0.24) and
    // sweeps it, touching spheres in most steps.
    const std::string text = R"(
[run]
dt = 1e-5
steps = 1
gravity = [0, 0, 0]
[vessel]
preset = "ft4-25mm"
[[meshes]]
name = "blade"
preset = "ft4-23.5mm"
position = [0, 0, 0.031]
[[meshes.motion]]
kind = "move"
velocity = [0, 0, -0.25]
angular_velocity = 8.5
duration = 1.0
)" + rheo::test::random_cylinder_fill(700, "0.0115", "0.001", "0.030");
    Simulation cached = make_simulation_from_toml(text);
    Simulation direct = make_simulation_from_toml(text);
    direct.state.mesh.cache_slots = 0;
    int contact_steps = 0, max_contacts = 0;
    for (int k = 0; k < 4000; ++k) {  // the blade's lowest point from 31 to 21 mm
        step(cached.model(), cached.state);
        step(direct.model(), direct.state);
        contact_steps += cached.state.bodies[0].contacts > 0;
        max_contacts = std::max(max_contacts, cached.state.bodies[0].contacts);
    }
    EXPECT_GT(contact_steps, 1000);  // 1751 of 4000 when written
    EXPECT_GE(max_contacts, 3);       // 4: the blade throws the spheres clear
    ASSERT_FALSE(cached.state.diag.failed) << cached.state.diag.failure;
    EXPECT_EQ(rheo::test::state_bytes(cached.state), rheo::test::state_bytes(direct.state));
}

// The FT4 vessel as a mesh ([vessel] mesh = true): a settled bed rests on the mesh floor with its
// weight (within 1 %) and stays inside the bore, as in the analytic vessel.
TEST(MeshEngine, MeshVesselHoldsASettledBed) {
    const std::string text = R"(
[run]
dt = 1e-5
steps = 1
[vessel]
preset = "ft4-25mm"
mesh = true
)" + rheo::test::random_bore_fill(200, "0.02");
    Simulation sim = make_simulation_from_toml(text);
    ASSERT_EQ(sim.model().meshes.size(), 1u);
    EXPECT_TRUE(sim.model().walls.empty());
    ASSERT_TRUE(sim.advance(30000)) << sim.state.diag.failure;  // 0.3 s
    const State& s = sim.state;
    double weight = 0;
    for (int i = 0; i < s.n; ++i) {
        weight += s.mass[i] * 9.81;
        EXPECT_LE(std::hypot(s.x[i], s.y[i]), 0.0125 - 0.9 * s.radius[i]) << i;
        EXPECT_GE(s.z[i], 0.9 * s.radius[i]) << i;
    }
    EXPECT_NEAR(-s.bodies[0].force.z, weight, 0.01 * weight);
}

// [contact] mesh_coplanar_tolerance and the tangential spring (docs/validation-liggghts.md rules
// 2 and 3): a sphere sliding at v over a concave 0.2 deg fold, evaluated on the left facet A and
// then on the right facet B (frozen sphere: compute_mesh_forces only, as the LIGGGHTS scenes).
// Default (1e-9): B is not coplanar with A, its contact is new and the spring restarts,
// xi_B = reject(v_t,B dt, n_B). With LIGGGHTS's 1e-5 the triangles are coplanar and B takes A's
// spring: xi_B = reject(xi_A + v_t,B dt, n_B). Both well below the Coulomb limit (sticking).
TEST(MeshEngine, CoplanarToleranceCarriesTheSpringAcrossANearlyFlatFold) {
    const fs::path d = temp_dir("fold");
    const double theta = 0.2 * M_PI / 180.0, t = std::tan(0.5 * theta), L = 4e-3;
    TriangleMesh m;  // valley z = |x| tan(theta / 2), normals up
    m.vertices = {{-L, -L, t * L}, {0, -L, 0}, {L, -L, t * L}, {-L, L, t * L}, {0, L, 0}, {L, L, t * L}};
    m.triangles = {{0, 1, 4}, {0, 4, 3}, {1, 2, 5}, {1, 5, 4}};
    write_stl((d / "fold.stl").string(), m, false, 1.0, "fold");
    const double r = 1e-3, delta = 5e-6, v = 0.01, dt = 1e-5, x0 = 0.1e-3;
    const auto height = [&](double x) { return std::fabs(x) * t + (r - delta) / std::cos(0.5 * theta); };
    const Vec3 nA = normalized(Vec3{t, 0, 1}), nB = normalized(Vec3{-t, 0, 1});
    const auto reject = [](const Vec3& a, const Vec3& n) { return a - dot(a, n) * n; };
    const Vec3 vel{v, 0, 0};
    // make_simulation evaluates the forces once (setup), so after one more evaluation on A the
    // spring holds two increments.
    const Vec3 xiA = reject(reject(vel, nA) * (2 * dt), nA);
    for (const double tol : {1e-9, 1e-5}) {
        Simulation sim = make_simulation_from_toml(std::string(kMaterials) + fmt::format(R"(
[run]
dt = {}
steps = 1
gravity = [0, 0, 0]
[contact]
mesh_coplanar_tolerance = {}
[[particles.spheres]]
position = [{}, 0, {}]
velocity = [{}, 0, 0]
radius = {}
material = "ball"
[[meshes]]
name = "fold"
stl = "{}"
material = "plate"
)", dt, tol, -x0, height(-x0), v, r, (d / "fold.stl").string()));
        const Model& mod = sim.model();
        State& s = sim.state;
        const int stride = mod.history_stride;
        compute_mesh_forces(mod, s, 0, 1);
        ASSERT_EQ(s.mesh.count[0], 1);
        EXPECT_LT(s.mesh.triangle[0], 2);  // on A
        const double a[3] = {xiA.x, xiA.y, xiA.z};
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(s.mesh.hist[k], a[k], 1e-12 * norm(xiA));
        s.x[0] = x0;
        s.z[0] = height(x0);
        compute_mesh_forces(mod, s, 0, 1);
        ASSERT_EQ(s.mesh.count[0], 1);
        EXPECT_GE(s.mesh.triangle[0], 2);  // on B
        const Vec3 inc = reject(vel, nB) * dt;
        const Vec3 xiB = tol < 1e-6 ? reject(inc, nB) : reject(xiA + inc, nB);
        const double b[3] = {xiB.x, xiB.y, xiB.z};
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(s.mesh.hist[k], b[k], 1e-12 * norm(xiB)) << tol;
        EXPECT_GE(stride, 3);
    }
}
