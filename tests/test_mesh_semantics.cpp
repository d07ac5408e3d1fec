// test_mesh_semantics.cpp: the two mesh contact semantics, rheodem's and LIGGGHTS 3.8's
// ([contact] mesh_semantics and its keys; docs/validation-liggghts.md rules 1, 2, 4 and 5), each
// pinned on a small scene against the force its definition gives.
//
// The scenes use Table 1's particle and blade materials, a frozen sphere (velocity and spin 0
// unless a test sets them) of R = 1 mm, and compute_mesh_forces alone, as the LIGGGHTS scenes
// of bench/liggghts/scenes do. With v = 0 the normal force of a contact is the Hertz force
// (4/3) Y* sqrt(R delta) delta along its normal (no damping, no cohesion), so a mode's expected
// force is that sum over the contacts its rule makes. Tolerance 1e-9 relative.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "support/files.h"
#include "support/fold_mesh.h"

#include "dynamics/mesh_forces.h"
#include "mesh/liggghts_features.h"
#include "mesh/stl.h"
#include "run/simulation.h"

using namespace rheo;
namespace fs = std::filesystem;

namespace {

constexpr double kR = 1e-3;

using rheo::test::fold;

// The case of a frozen sphere at `c` over the mesh `stl`, with extra [contact] lines and extra
// lines of the mesh (its axis, its motion).
Simulation scene(const fs::path& stl, const Vec3& c, const std::string& contact, const std::string& mesh_extra = "") {
    return make_simulation_from_toml(fmt::format(R"(
[run]
dt = 1e-5
steps = 1
gravity = [0, 0, 0]
[contact]
rolling = "epsd2"
{}
[[particles.spheres]]
position = [{:.17g}, {:.17g}, {:.17g}]
radius = {}
material = "particle"
[[meshes]]
name = "m"
stl = "{}"
material = "blade"
two_sided = true
{}
)", contact, c.x, c.y, c.z, kR, stl.string(), mesh_extra));
}

double hertz(const Model& m, double delta) {
    const PairParams& p = m.pair(0, m.meshes[0].material);
    return 4.0 / 3.0 * p.y_eff * std::sqrt(kR * delta) * delta;
}

struct Loads {
    int contacts = 0;
    Vec3 force;   // on the sphere, sum over its mesh contacts
    Vec3 torque;  // on the sphere
};

Loads mesh_loads(const Model& m, State& s) {
    compute_mesh_forces(m, s, 0, 1);
    Loads l;
    l.contacts = s.mesh.count[0];
    for (int c = 0; c < l.contacts; ++c) {
        l.force += Vec3{s.mesh.fx[c], s.mesh.fy[c], s.mesh.fz[c]};
        l.torque += Vec3{s.mesh.tx[c], s.mesh.ty[c], s.mesh.tz[c]};
    }
    return l;
}

void expect_vec_near(const Vec3& a, const Vec3& b, double tol, const std::string& what) {
    EXPECT_NEAR(a.x, b.x, tol) << what;
    EXPECT_NEAR(a.y, b.y, tol) << what;
    EXPECT_NEAR(a.z, b.z, tol) << what;
}

}  // namespace

// LIGGGHTS's active edges and corners on the fold: the coplanar diagonals (0-4 of triangles 0/1,
// 1-5 of 2/3) are inactive on both sides, the fold edge 1-4 is active on the higher id (3) only,
// boundary edges are active. A corner is active on the highest incident id unless none of the
// edges there is active or two of them with different ends are colinear: at a 10 deg fold the
// strip's ends at vertex 1 are not colinear (active on 3), on a flat strip (0 deg) they are.
TEST(MeshSemantics, LiggghtsActiveEdgesAndCorners) {
    const TriangleMesh m = fold(10.0, true);
    const MeshTopology topo = build_mesh_topology(m, 1e-5);
    const FeatureActivity a = build_feature_activity(m, topo, 1e-5);
    // triangle 0 = (0, 1, 4): edges 0-1 (boundary), 1-4 (fold, lower id), 4-0 (diagonal)
    EXPECT_TRUE(a.edge[0][0]);
    EXPECT_FALSE(a.edge[0][1]);
    EXPECT_FALSE(a.edge[0][2]);
    // triangle 3 = (1, 5, 4): edges 1-5 (diagonal), 5-4 (boundary), 4-1 (fold, higher id)
    EXPECT_FALSE(a.edge[3][0]);
    EXPECT_TRUE(a.edge[3][1]);
    EXPECT_TRUE(a.edge[3][2]);
    // vertex 1 is vertex 1 of triangle 0, vertex 0 of 2 and 3: active on 3 only
    EXPECT_FALSE(a.corner[0][1]);
    EXPECT_FALSE(a.corner[2][0]);
    EXPECT_TRUE(a.corner[3][0]);
    // vertex 0 (triangles 0, 1): edges 0-1 and 0-3 boundary, active on 1
    EXPECT_FALSE(a.corner[0][0]);
    EXPECT_TRUE(a.corner[1][0]);
    const TriangleMesh flat = fold(0.0, true);
    const MeshTopology ft = build_mesh_topology(flat, 1e-5);
    const FeatureActivity fa = build_feature_activity(flat, ft, 1e-5);
    EXPECT_FALSE(fa.edge[3][2]);   // the fold edge of a flat strip: coplanar, inactive on both
    EXPECT_FALSE(fa.edge[0][1]);
    EXPECT_FALSE(fa.corner[3][0]); // vertex 1: edges 1-0 and 1-2 colinear
}

// A sphere over face A of a 2 deg convex fold, 0.05 mm from the fold line, close enough that the
// fold edge is within reach. rheodem: one face contact (the edge is not the closest feature of
// the surface there). LIGGGHTS: A's face contact and the fold edge of triangle 3, which owns it,
// as a second contact: the Hertz force of both.
TEST(MeshSemantics, ConvexFoldOneContactOrAFaceAndItsNeighboursEdge) {
    const fs::path d = rheo::test::temp_dir("semantics_convex");
    const double deg = 2.0, s = std::tan(0.5 * deg * M_PI / 180.0), delta = 5e-6, x0 = 0.05e-3;
    write_stl((d / "fold.stl").string(), fold(deg, true), false, 1.0, "fold");
    const Vec3 nA = normalized(Vec3{-s, 0, 1});
    const Vec3 c = Vec3{-x0, 0.3e-3, -x0 * s} + (kR - delta) * nA;  // delta below A, over A's face
    const double edge_overlap = kR - norm(Vec3{c.x, 0, c.z});
    ASSERT_GT(edge_overlap, 0.0);
    for (const char* mode : {"rheodem", "liggghts"}) {
        Simulation sim = scene(d / "fold.stl", c, fmt::format("mesh_semantics = \"{}\"", mode));
        const Loads l = mesh_loads(sim.model(), sim.state);
        Vec3 expect = hertz(sim.model(), delta) * nA;
        if (std::string(mode) == "liggghts") expect += hertz(sim.model(), edge_overlap) * normalized(Vec3{c.x, 0, c.z});
        EXPECT_EQ(l.contacts, std::string(mode) == "liggghts" ? 2 : 1) << mode;
        expect_vec_near(l.force, expect, 1e-9 * norm(expect), mode);
    }
}

// A sphere in a 10 deg concave fold, on the bisector: inside both faces' regions at the same
// depth. rheodem: the two contacts are within 20 deg of each other, one smooth surface, and the
// deeper (tie: lower id) is kept. LIGGGHTS: both face contacts.
TEST(MeshSemantics, ConcaveFoldMergedOrBothFaces) {
    const fs::path d = rheo::test::temp_dir("semantics_concave");
    const double deg = 10.0, half = 0.5 * deg * M_PI / 180.0, delta = 5e-6;
    write_stl((d / "fold.stl").string(), fold(deg, false), false, 1.0, "fold");
    const Vec3 c{0, 0.3e-3, (kR - delta) / std::cos(half)};
    const Vec3 nA = normalized(Vec3{std::tan(half), 0, 1}), nB = normalized(Vec3{-std::tan(half), 0, 1});
    for (const char* mode : {"rheodem", "liggghts"}) {
        Simulation sim = scene(d / "fold.stl", c, fmt::format("mesh_semantics = \"{}\"", mode));
        const Loads l = mesh_loads(sim.model(), sim.state);
        const double f = hertz(sim.model(), delta);
        const bool lig = std::string(mode) == "liggghts";
        EXPECT_EQ(l.contacts, lig ? 2 : 1) << mode;
        const Vec3 expect = lig ? f * (nA + nB) : f * (sim.state.mesh.triangle[0] < 2 ? nA : nB);
        expect_vec_near(l.force, expect, 1e-9 * f, mode);
    }
}

// A sphere over the edge of a box (a 90 deg convex edge), centre in the edge's region: one edge
// contact in both modes (LIGGGHTS: on the triangle that owns the edge). Then over the top face
// 0.05 mm from the edge, the side face's closest point (the edge) within reach: rheodem has the
// face contact only; LIGGGHTS adds the edge contact of the side triangle when that one owns the
// edge (higher id), and not when the top owns it: the mesh's triangle order decides.
TEST(MeshSemantics, EdgeOfABoxAndTheTriangleOrder) {
    const fs::path d = rheo::test::temp_dir("semantics_edge");
    // top z = 0 (x < 0), side x = 0 (z < 0), normals +z and +x; edge along y at x = z = 0.
    const double L = 2e-3;
    TriangleMesh top_first;
    top_first.vertices = {{-L, -L, 0}, {0, -L, 0}, {0, L, 0}, {-L, L, 0}, {0, -L, -L}, {0, L, -L}};
    top_first.triangles = {{0, 1, 2}, {0, 2, 3}, {1, 4, 5}, {1, 5, 2}};
    TriangleMesh side_first = top_first;
    side_first.triangles = {{1, 4, 5}, {1, 5, 2}, {0, 1, 2}, {0, 2, 3}};
    write_stl((d / "top_first.stl").string(), top_first, false, 1.0, "e");
    write_stl((d / "side_first.stl").string(), side_first, false, 1.0, "e");
    const double delta = 5e-6;
    // Over the edge, on the diagonal.
    const Vec3 ce = (kR - delta) * normalized(Vec3{1, 0, 1}) + Vec3{0, 0.2e-3, 0};
    // Over the top, 0.05 mm from the edge.
    const double x0 = 0.05e-3;
    const Vec3 ct{-x0, 0.2e-3, kR - delta};
    const double side_overlap = kR - norm(Vec3{x0, 0, kR - delta});
    ASSERT_GT(side_overlap, 0.0);
    for (const char* mode : {"rheodem", "liggghts"}) {
        const bool lig = std::string(mode) == "liggghts";
        for (const char* file : {"top_first.stl", "side_first.stl"}) {
            const std::string what = fmt::format("{} {}", mode, file);
            Simulation se = scene(d / file, ce, fmt::format("mesh_semantics = \"{}\"", mode));
            const Loads le = mesh_loads(se.model(), se.state);
            EXPECT_EQ(le.contacts, 1) << what;
            const Vec3 fe = hertz(se.model(), delta) * normalized(Vec3{1, 0, 1});
            expect_vec_near(le.force, fe, 1e-9 * norm(fe), what);
            Simulation st = scene(d / file, ct, fmt::format("mesh_semantics = \"{}\"", mode));
            const Loads lt = mesh_loads(st.model(), st.state);
            // top_first: the side triangles have the higher ids and own the edge.
            const bool edge_too = lig && std::string(file) == "top_first.stl";
            EXPECT_EQ(lt.contacts, edge_too ? 2 : 1) << what;
            Vec3 ft = hertz(st.model(), delta) * Vec3{0, 0, 1};
            if (edge_too) ft += hertz(st.model(), side_overlap) * normalized(Vec3{-x0, 0, kR - delta});
            expect_vec_near(lt.force, ft, 1e-9 * norm(ft), what);
        }
    }
}

// LIGGGHTS's coplanar de-duplication depends on the previous step: over the shared diagonal of
// a flat square of two triangles the sphere is inside both faces. Arriving fresh, the first
// triangle's face contact is made and the second's is not (its coplanar neighbour was handled in
// this step): one contact, as rheodem. Arriving from the second triangle (its contact exists),
// the first triangle's new face contact is made before the second is reached, and the existing
// one is kept: two contacts, twice the force. rheodem: one contact either way.
TEST(MeshSemantics, LiggghtsCoplanarDuplicateDependsOnThePreviousStep) {
    const fs::path d = rheo::test::temp_dir("semantics_flat");
    const double L = 2e-3, delta = 5e-6;
    TriangleMesh sq;
    sq.vertices = {{-L, -L, 0}, {L, -L, 0}, {L, L, 0}, {-L, L, 0}};
    sq.triangles = {{0, 1, 2}, {0, 2, 3}};  // diagonal 0-2 (y = x)
    write_stl((d / "square.stl").string(), sq, false, 1.0, "sq");
    const Vec3 on_diag{0.2e-3, 0.2e-3, kR - delta}, over_1{-0.5e-3, 0.5e-3, kR - delta};
    for (const char* mode : {"rheodem", "liggghts"}) {
        const bool lig = std::string(mode) == "liggghts";
        Simulation fresh = scene(d / "square.stl", on_diag, fmt::format("mesh_semantics = \"{}\"", mode));
        fresh.state.mesh.count[0] = 0;  // no contact in the previous step
        const double f = hertz(fresh.model(), delta);
        const Loads a = mesh_loads(fresh.model(), fresh.state);
        EXPECT_EQ(a.contacts, 1) << mode;
        expect_vec_near(a.force, {0, 0, f}, 1e-9 * f, mode);
        Simulation moved = scene(d / "square.stl", over_1, fmt::format("mesh_semantics = \"{}\"", mode));
        const Loads b0 = mesh_loads(moved.model(), moved.state);
        ASSERT_EQ(b0.contacts, 1);
        EXPECT_EQ(moved.state.mesh.triangle[0], 1);
        moved.state.x[0] = on_diag.x;
        moved.state.y[0] = on_diag.y;
        const Loads b = mesh_loads(moved.model(), moved.state);
        EXPECT_EQ(b.contacts, lig ? 2 : 1) << mode;
        expect_vec_near(b.force, {0, 0, lig ? 2 * f : f}, 1e-9 * f, mode);
    }
}

// The rolling rate against a spinning wall (rule 4) and the rolling couple on the body (rule 5):
// a plate turning at 5 rad/s about the y axis (in its plane, through its origin under the
// contact), under a sphere that does not spin. EPSD2's rolling torque after one
// evaluation is k_r dw_t dt (below its cap): with mesh_rolling_spin = "relative", dw = w_i - w_wall
// = (0, -5, 0) rad/s (in the tangent plane) and the sphere gets a couple; with "particle" (LIGGGHTS), dw = w_i = 0 and it
// gets none. mesh_rolling_reaction decides whether the body torque (about its origin, the
// contact point) holds the couple's reaction; (p - O) x f is 0 here.
TEST(MeshSemantics, RollingRateAndReactionAgainstASpinningPlate) {
    const fs::path d = rheo::test::temp_dir("semantics_spin");
    const double L = 2e-3, delta = 5e-6, omega = 5.0;
    TriangleMesh sq;
    sq.vertices = {{-L, -L, 0}, {L, -L, 0}, {L, L, 0}, {-L, L, 0}};
    sq.triangles = {{0, 1, 2}, {0, 2, 3}};
    write_stl((d / "plate.stl").string(), sq, false, 1.0, "plate");
    const std::string spin = fmt::format(R"(
axis = [0, 1, 0]
[[meshes.motion]]
kind = "move"
duration = 1
angular_velocity = {}
)", omega);
    struct Mode {
        const char* keys;
        bool sphere_couple, body_couple;
    };
    for (const Mode md : {Mode{"mesh_semantics = \"rheodem\"", true, true},
                          Mode{"mesh_semantics = \"liggghts\"", false, false},
                          Mode{"mesh_rolling_spin = \"particle\"", false, false},
                          Mode{"mesh_rolling_reaction = false", true, false}}) {
        const Vec3 c{0.2e-3, 0.3e-3, kR - delta};  // over triangle 0 away from the diagonal
        Simulation sim = scene(d / "plate.stl", c, md.keys, spin);
        const Model& m = sim.model();
        State& s = sim.state;
        s.mesh.count[0] = 0;
        for (double* h = s.mesh.hist.data(); h != s.mesh.hist.data() + s.mesh.hist.size(); ++h) *h = 0.0;
        update_kinematics(m, s, s.time);
        const Loads l = mesh_loads(m, s);
        ASSERT_EQ(l.contacts, 1) << md.keys;
        // The rolling couple is about y; its size from EPSD2 is k_r |dw_t| dt, not needed here:
        // relative: nonzero and opposing the relative rotation (+y for dw = -omega y).
        if (md.sphere_couple) EXPECT_GT(l.torque.y, 0.0) << md.keys;
        else EXPECT_EQ(l.torque.y, 0.0) << md.keys;
        sum_body_loads(m, s);
        const Vec3 lever = cross(Vec3{s.mesh.px[0], s.mesh.py[0], s.mesh.pz[0]} - s.bodies[0].origin,
                                 -1.0 * Vec3{s.mesh.fx[0], s.mesh.fy[0], s.mesh.fz[0]});
        const Vec3 couple = s.bodies[0].torque - lever;
        if (md.body_couple) EXPECT_NEAR(couple.y, -l.torque.y, 1e-12 * std::fabs(l.torque.y)) << md.keys;
        else EXPECT_EQ(couple.y, 0.0) << md.keys;
    }
}
