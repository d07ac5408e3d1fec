// Clump templates: union mass properties against the exact dimer values (benchmarks.md §5),
// the paper's Table 2 shapes, principal frame, similarity scaling, user templates, bad input.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "core/error.h"
#include "particles/clump_shapes.h"
#include "particles/clump_template.h"
#include "particles/sphere_union.h"
#include "particles/template_csv.h"
#include "support/files.h"
#include "support/input_error.h"

namespace rheo {
namespace {

constexpr double kPi = 3.14159265358979323846;
const double kNaN = std::numeric_limits<double>::quiet_NaN();

ClumpTemplate dimer(double d, double r = 1.0) {
    return make_template("dimer", {Vec3{0.3, -0.2, 0.1 - 0.5 * d}, Vec3{0.3, -0.2, 0.1 + 0.5 * d}}, {r, r}, kNaN);
}

using test::expect_input_error;

// The stored (principal-frame) members are integrated again from scratch: COM at the origin,
// products of inertia ~0, diagonal = the principal moments. The second integration runs on a
// differently placed grid, so agreement is to the quadrature accuracy (~1e-5): tolerance 1e-4.
void expect_principal_frame(const ClumpTemplate& t) {
    const SphereUnionProperties u = sphere_union_properties(t.offsets, t.radii);
    const double scale = u.inertia.trace();
    EXPECT_LT(norm(u.centroid), 1e-4 * t.d_equivalent) << t.name;
    EXPECT_LT(std::abs(u.inertia(0, 1)), 1e-4 * scale) << t.name;
    EXPECT_LT(std::abs(u.inertia(0, 2)), 1e-4 * scale) << t.name;
    EXPECT_LT(std::abs(u.inertia(1, 2)), 1e-4 * scale) << t.name;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(u.inertia(k, k) / t.principal_moments[k], 1.0, 1e-4) << t.name;
    EXPECT_LE(t.principal_moments[0], t.principal_moments[1]);
    EXPECT_LE(t.principal_moments[1], t.principal_moments[2]);
    EXPECT_NEAR(t.rotation.determinant(), 1.0, 1e-12);
}

// benchmarks.md §5: equal spheres r = 1, centre distance d; per unit density about the COM.
struct DimerRow {
    double d, V, A, psi, I_axial, I_transverse;
};
constexpr DimerRow kDimer[] = {
    {0.0, 4.18879, 12.56637, 1.00000, 1.675516, 1.675516},
    {0.5, 5.726862, 15.707963, 0.98547, 2.428803, 3.131877},
    {1.0, 7.068583, 18.849556, 0.94494, 3.004148, 5.213080},
    {1.5, 8.017606, 21.991149, 0.88091, 3.297241, 8.032639},
    {2.0, 8.377580, 25.132741, 0.79370, 3.351032, 11.728613},
};

// Tolerance 0.5 % (the issue's); the method is measured at < 2e-5 for volume and inertia and
// ~1e-4 for the area (docs/particles.md), so the test also holds it to 1e-4 and 3e-4.
TEST(ClumpTemplate, DimerVolumeInertiaAreaMatchTheExactTable) {
    for (const DimerRow& row : kDimer) {
        const ClumpTemplate t = dimer(row.d);
        for (double tol : {5e-3, 1e-4}) {
            EXPECT_NEAR(t.volume / row.V, 1.0, tol) << row.d;
            EXPECT_NEAR(t.principal_moments[0] / row.I_axial, 1.0, tol) << row.d;
            EXPECT_NEAR(t.principal_moments[1] / row.I_transverse, 1.0, tol) << row.d;
            EXPECT_NEAR(t.principal_moments[2] / row.I_transverse, 1.0, tol) << row.d;
        }
        for (double tol : {5e-3, 3e-4}) {  // area: Fibonacci sampling, measured <= 1e-4
            EXPECT_NEAR(t.surface_area_union / row.A, 1.0, tol) << row.d;
            EXPECT_NEAR(t.sphericity_union / row.psi, 1.0, tol) << row.d;
        }
        // The axial principal axis (smallest moment) is the input z axis; the COM is the midpoint.
        if (row.d > 0) {
            EXPECT_NEAR(std::abs(t.rotation(2, 0)), 1.0, 1e-9) << row.d;
        }
        EXPECT_NEAR(t.com_input.x, 0.3, 1e-9);
        EXPECT_NEAR(t.com_input.z, 0.1, 1e-9);
        expect_principal_frame(t);
    }
}

TEST(ClumpTemplate, DimerVolumeFromTheLensFormulaAtOtherSpacings) {
    // V = 2 (4/3) pi r^3 - pi (2r - d)^2 (d + 4r) / 12 (benchmarks.md §5), r = 0.7 mm.
    const double r = 0.7e-3;
    for (double d : {0.1e-3, 0.33e-3, 0.9e-3, 1.3e-3}) {
        const double V = 8.0 / 3.0 * kPi * r * r * r - kPi * (2 * r - d) * (2 * r - d) * (d + 4 * r) / 12.0;
        EXPECT_NEAR(dimer(d, r).volume / V, 1.0, 1e-4) << d;
    }
}

TEST(ClumpTemplate, SingleSphereAndDisjointSpheresAreExact) {
    const ClumpTemplate s = make_template("one", {Vec3{1, 2, 3}}, {0.5}, 1.0);
    EXPECT_TRUE(s.mass_properties_exact);
    EXPECT_DOUBLE_EQ(s.volume, 4.0 / 3.0 * kPi * 0.125);
    EXPECT_DOUBLE_EQ(s.d_equivalent, 1.0);
    for (double I : s.principal_moments) EXPECT_NEAR(I, 0.4 * s.volume * 0.25, 1e-15);  // (2/5) V r^2
    EXPECT_NEAR(s.sphericity_union, 1.0, 1e-12);
    EXPECT_EQ(s.offsets[0], (Vec3{0, 0, 0}));
    // Two spheres touching (d = 2r): disjoint, parallel-axis result 2 (8 pi/15 + 4 pi/3).
    const ClumpTemplate t = dimer(2.0);
    EXPECT_TRUE(t.mass_properties_exact);
    EXPECT_NEAR(t.principal_moments[2], 2.0 * (8.0 * kPi / 15.0 + 4.0 * kPi / 3.0), 1e-12);
}

TEST(ClumpTemplate, AsymmetricClumpIsMovedToItsPrincipalFrame) {
    // Three unequal overlapping spheres in a tilted, off-centre arrangement.
    const ClumpTemplate t = make_template(
        "tri", {Vec3{0.1, 0.2, 0.3}, Vec3{0.9, 0.5, 0.2}, Vec3{0.3, 1.0, 0.8}}, {0.5, 0.4, 0.6}, kNaN);
    expect_principal_frame(t);
    EXPECT_LT(t.principal_moments[0], t.principal_moments[1]);
    EXPECT_LT(t.principal_moments[1], t.principal_moments[2]);
    // Distances between members are unchanged by the rigid move.
    EXPECT_NEAR(norm(t.offsets[0] - t.offsets[1]), norm(Vec3{0.8, 0.3, -0.1}), 1e-12);
    // Mapping back: input = rotation * principal + com.
    const Eigen::Vector3d back = t.rotation * Eigen::Vector3d(t.offsets[2].x, t.offsets[2].y, t.offsets[2].z);
    EXPECT_NEAR(back.x() + t.com_input.x, 0.3, 1e-12);
    EXPECT_NEAR(back.z() + t.com_input.z, 0.8, 1e-12);
}

// Paper Table 2: N, d0 (mm, 3 decimals), ideal sphericity (2 decimals), size (mm).
struct Table2Row {
    const char* name;
    std::size_t N;
    double d0_mm, psi, size_mm, size_tol_mm;
};
constexpr Table2Row kTable2[] = {
    {"sphere", 1, 3.0, 1.0, 3.0, 5e-4},
    // H = (2/3)^(1/3) 3 mm = 2.62074 mm: printed 2.620 (truncated, not rounded).
    {"cylinder", 27, 0.874, 0.87, 2.620, 1e-3},
    {"cube", 64, 0.644, 0.81, 2.418, 5e-4},
    {"tetrahedron", 56, 0.940, 0.67, 4.932, 5e-4},
};

TEST(ClumpShapes, Table2TemplatesReproduceNd0AndSphericity) {
    for (const Table2Row& row : kTable2) {
        const auto t0 = std::chrono::steady_clock::now();
        const ClumpTemplate t = template_by_name(row.name, 3e-3);
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        EXPECT_EQ(t.name, row.name);
        EXPECT_EQ(t.offsets.size(), row.N) << row.name;
        ASSERT_EQ(t.radii.size(), row.N) << row.name;
        for (double r : t.radii) EXPECT_NEAR(2e3 * r, row.d0_mm, 5e-4) << row.name;  // printed digits
        EXPECT_NEAR(t.sphericity_ideal, row.psi, 5e-3) << row.name;
        EXPECT_NEAR(1e3 * ideal_shape_size(row.name, 3e-3), row.size_mm, row.size_tol_mm) << row.name;
        // The union lies inside the ideal shape: no larger, and its sphericity is reported.
        EXPECT_LE(t.volume, kPi * 27e-9 / 6.0 * (1 + 1e-12)) << row.name;
        EXPECT_GT(t.sphericity_union, 0.0);
        EXPECT_LE(t.sphericity_union, 1.0 + 1e-9);
        expect_principal_frame(t);
        EXPECT_LT(seconds, 5.0) << row.name;  // ~0.1 s on an idle core; loose for a loaded CI
    }
    // Cylinder: the members touch the mantle and both ends of the ideal cylinder. Its axis is the
    // principal axis with the unique (smallest) moment, principal x.
    const ClumpTemplate c = cylinder_template();
    const double H = ideal_shape_size("cylinder");
    EXPECT_LT(c.principal_moments[0], c.principal_moments[1] * (1 - 1e-3));
    EXPECT_NEAR(c.principal_moments[1] / c.principal_moments[2], 1.0, 1e-6);
    double rho_max = 0, x_max = 0;
    for (std::size_t i = 0; i < c.offsets.size(); ++i) {
        rho_max = std::max(rho_max, std::hypot(c.offsets[i].y, c.offsets[i].z) + c.radii[i]);
        x_max = std::max(x_max, std::abs(c.offsets[i].x) + c.radii[i]);
    }
    EXPECT_NEAR(rho_max, 0.5 * H, 1e-9 * H);
    EXPECT_NEAR(x_max, 0.5 * H, 1e-9 * H);
    // Cube: the members touch the six faces (the cube's frame is its principal frame).
    const ClumpTemplate cube = cube_template();
    const double a = ideal_shape_size("cube");
    double ext = 0;
    for (std::size_t i = 0; i < cube.offsets.size(); ++i)
        ext = std::max({ext, std::abs(cube.offsets[i].x) + cube.radii[i], std::abs(cube.offsets[i].z) + cube.radii[i]});
    EXPECT_NEAR(ext, 0.5 * a, 1e-9 * a);
    // Tetrahedron members touch the faces of the ideal tetrahedron: the largest distance of a
    // member's surface from the centroid along a face normal equals the inradius c / (2 sqrt 6).
    const ClumpTemplate tet = tetrahedron_template();
    const double c_edge = ideal_shape_size("tetrahedron");
    double reach = 0;
    const Eigen::Vector3d n = tet.rotation.transpose() * Eigen::Vector3d(-1, -1, -1).normalized();
    for (std::size_t i = 0; i < tet.offsets.size(); ++i)
        reach = std::max(reach, n.dot(Eigen::Vector3d(tet.offsets[i].x, tet.offsets[i].y, tet.offsets[i].z)) + tet.radii[i]);
    EXPECT_NEAR(reach, c_edge / (2 * std::sqrt(6.0)), 1e-12 * c_edge);
}

// The tetrahedral pyramid (docs/particles.md section 4): Table 2's 56 members of 0.940 mm with the
// lattice's corner centres at the ideal tetrahedron's vertices. Corner centres at the ideal
// circumradius c sqrt(6)/4 from the centroid, nearest neighbours c/5 apart (1.05 d0: no
// overlap, so the union is exactly 56 member volumes, to the integration's accuracy), the ideal
// sphericity of the tetrahedron, principal frame; the inscribed "tetrahedron" keeps its lattice.
TEST(ClumpShapes, TetrahedronPyramidSpansTheIdealTetrahedron) {
    const ClumpTemplate p = template_by_name("tetrahedron-pyramid", 3e-3);
    const double c = ideal_shape_size("tetrahedron-pyramid", 3e-3);
    EXPECT_NEAR(1e3 * c, 4.932, 5e-4);
    EXPECT_EQ(p.name, "tetrahedron-pyramid");
    ASSERT_EQ(p.offsets.size(), 56u);
    const double d0 = 2 * p.radii[0];
    EXPECT_NEAR(1e3 * d0, 0.940, 5e-4);
    double far = 0, nearest = INFINITY;
    for (std::size_t i = 0; i < p.offsets.size(); ++i) {
        far = std::max(far, norm(p.offsets[i]));
        for (std::size_t j = 0; j < i; ++j) nearest = std::min(nearest, norm(p.offsets[i] - p.offsets[j]));
    }
    EXPECT_NEAR(far, c * std::sqrt(6.0) / 4, 1e-12 * c);
    EXPECT_NEAR(nearest, c / 5, 1e-12 * c);
    EXPECT_GT(nearest, d0);
    const double members = 56 * kPi / 6 * d0 * d0 * d0;
    EXPECT_NEAR(p.volume / members, 1.0, 2e-3);
    EXPECT_NEAR(p.sphericity_ideal, 0.67, 5e-3);
    expect_principal_frame(p);
    // The inscribed tetrahedron: the same members, corner centres at the inradius-reduced edge.
    const ClumpTemplate t = tetrahedron_template();
    double far_t = 0;
    for (const Vec3& o : t.offsets) far_t = std::max(far_t, norm(o));
    EXPECT_NEAR(far_t, (c - std::sqrt(6.0) * d0) * std::sqrt(6.0) / 4, 1e-9 * c);
    EXPECT_LT(t.volume, p.volume / 2);
}

TEST(ClumpShapes, GeneratorsScaleWithTheEquivalentDiameter) {
    const ClumpTemplate a = cube_template(3e-3), b = cube_template(6e-3);
    EXPECT_NEAR(b.volume / a.volume, 8.0, 8.0 * 1e-4);
    EXPECT_NEAR(2e3 * b.radii[0], 2 * 0.644, 1e-3);
    EXPECT_NEAR(b.sphericity_ideal, a.sphericity_ideal, 1e-15);
}

TEST(ClumpTemplate, ScalingToAnEquivalentDiameterIsExactSimilarity) {
    const ClumpTemplate t = tetrahedron_template();
    const double s = 2.5e-3 / t.d_equivalent;
    const ClumpTemplate u = scale_to_equivalent_diameter(t, 2.5e-3);
    EXPECT_DOUBLE_EQ(u.d_equivalent, 2.5e-3);
    EXPECT_NEAR(u.volume / t.volume, s * s * s, 1e-12);
    EXPECT_NEAR(std::cbrt(6 * u.volume / kPi), 2.5e-3, 1e-15);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(u.principal_moments[k] / t.principal_moments[k], std::pow(s, 5), 1e-12);
    EXPECT_NEAR(u.surface_area_union / t.surface_area_union, s * s, 1e-12);
    EXPECT_NEAR(u.radii[7] / t.radii[7], s, 1e-14);
    EXPECT_NEAR(u.offsets[7].y / t.offsets[7].y, s, 1e-12);
    EXPECT_EQ(u.sphericity_union, t.sphericity_union);
    // And it agrees with re-integrating the scaled geometry from scratch.
    const ClumpTemplate w = make_template("w", u.offsets, u.radii, kNaN);
    EXPECT_NEAR(w.volume / u.volume, 1.0, 1e-4);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(w.principal_moments[k] / u.principal_moments[k], 1.0, 1e-4);
}

TEST(TemplateCsv, ReadsUnitsAnyColumnOrderAndComments) {
    const auto dir = test::temp_dir("clump_csv");
    const auto path = (dir / "dimer.csv").string();
    std::ofstream(path) << "# a dimer\n# unit: mm\nr, x, y, z\n\n1.0, 0, 0, -0.5\n1.0, 0, 0, 0.5  \n";
    const RawTemplate raw = read_template_csv(path);
    ASSERT_EQ(raw.radii.size(), 2u);
    EXPECT_DOUBLE_EQ(raw.radii[0], 1e-3);
    EXPECT_DOUBLE_EQ(raw.offsets[1].z, 0.5e-3);
    const ClumpTemplate t = template_from_csv("dimer", path);
    EXPECT_NEAR(t.volume / 7.068583e-9, 1.0, 1e-4);  // the d/r = 1 row at r = 1 mm
    EXPECT_TRUE(std::isnan(t.sphericity_ideal));
    std::filesystem::remove_all(dir);
}

TEST(TemplateCsv, BadFilesGiveLineNumberedErrors) {
    const auto dir = test::temp_dir("clump_csv_bad");
    auto write = [&](const char* name, const char* text) {
        const auto p = (dir / name).string();
        std::ofstream(p) << text;
        return p;
    };
    const auto neg = write("neg.csv", "x,y,z,r\n0,0,0,1e-3\n0,0,1e-3,-2e-3\n");
    expect_input_error([&] { read_template_csv(neg); }, {"neg.csv:3", "column 'r'", "-0.002", "> 0"});
    const auto txt = write("txt.csv", "x,y,z,r\n0,abc,0,1e-3\n");
    expect_input_error([&] { read_template_csv(txt); }, {"txt.csv:2", "column 'y'", "'abc'", "finite number"});
    const auto hdr = write("hdr.csv", "x,y,radius\n");
    expect_input_error([&] { read_template_csv(hdr); }, {"hdr.csv:1", "x, y, z, r"});
    const auto cols = write("cols.csv", "x,y,z,r\n0,0,0\n");
    expect_input_error([&] { read_template_csv(cols); }, {"cols.csv:2", "3 fields", "must have 4"});
    const auto empty = write("empty.csv", "# nothing\nx,y,z,r\n");
    expect_input_error([&] { read_template_csv(empty); }, {"empty.csv", "no member spheres"});
    const auto unit = write("unit.csv", "# unit: inch\nx,y,z,r\n");
    expect_input_error([&] { read_template_csv(unit); }, {"unit.csv:1", "'inch'", "m, mm, um"});
    const auto inf = write("inf.csv", "x,y,z,r\ninf,0,0,1\n");
    expect_input_error([&] { read_template_csv(inf); }, {"inf.csv:2", "column 'x'"});
    expect_input_error([&] { read_template_csv((dir / "missing.csv").string()); }, {"missing.csv", "cannot open"});
    std::filesystem::remove_all(dir);
}

TEST(TemplateLists, CaseFileListsAreCheckedWithTheirKeys) {
    const std::string k = "particles.templates[1]";
    const RawTemplate ok = raw_template_from_lists({{0, 0, 0}, {1e-3, 0, 0}}, {1e-3, 1e-3}, k);
    EXPECT_EQ(ok.offsets[1].x, 1e-3);
    expect_input_error([&] { raw_template_from_lists({}, {}, k); }, {"particles.templates[1].offsets", "empty"});
    expect_input_error([&] { raw_template_from_lists({{0, 0, 0}}, {1e-3, 2e-3}, k); }, {"1 offsets but 2 radii"});
    expect_input_error([&] { raw_template_from_lists({{0, 0, 0}, {0, 0, 1}}, {1e-3, 0.0}, k); },
                       {"particles.templates[1].radii[1]", "> 0"});
    expect_input_error([&] { raw_template_from_lists({{0, kNaN, 0}}, {1e-3}, k); },
                       {"particles.templates[1].offsets[0]", "finite"});
}

TEST(ClumpTemplate, BadTemplatesNameTheTemplate) {
    expect_input_error([] { make_template("blob", {}, {}, kNaN); }, {"'blob'", "no member spheres"});
    expect_input_error([] { make_template("blob", {Vec3{}}, {1.0, 2.0}, kNaN); }, {"'blob'", "1 offsets but 2 radii"});
    expect_input_error([] { make_template("blob", {Vec3{}, Vec3{0, 0, 1}}, {1.0, -1.0}, kNaN); },
                       {"'blob'", "member 1 radius = -1", "> 0"});
    expect_input_error([] { make_template("blob", {Vec3{}}, {0.0}, kNaN); }, {"'blob'", "radius = 0"});
    expect_input_error([] { make_template("blob", {Vec3{kNaN, 0, 0}}, {1.0}, kNaN); }, {"'blob'", "member 0 offset", "finite"});
    // Radii so small that the union's volume underflows to zero.
    expect_input_error([] { make_template("dust", {Vec3{}, Vec3{1e-110, 0, 0}}, {1e-110, 1e-110}, kNaN); },
                       {"'dust'", "volume", "> 0"});
    expect_input_error([] { template_by_name("ellipsoid", 3e-3, "particles.clump.shape"); },
                       {"particles.clump.shape", "\"ellipsoid\"", "tetrahedron"});
    expect_input_error([] { scale_to_equivalent_diameter(cube_template(), -1.0); }, {"'cube'", "-1"});
}

}  // namespace
}  // namespace rheo
