// test_mesh_stl.cpp: STL round trips and every malformed-input error.
//
// Design note. Each test writes its files into a fresh directory under the system temp dir and
// removes it afterwards. Error tests check the exception type, that the message names the file
// path, and a keyword of the problem.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "core/error.h"
#include "mesh/stl.h"

namespace rheo {
namespace {

namespace fs = std::filesystem;

class StlTest : public ::testing::Test {
protected:
    void SetUp() override {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ = fs::temp_directory_path() /
               (std::string("rheo_stl_") + info->name() + "_" + std::to_string(::getpid()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }

    std::string path(const std::string& name) const { return (dir_ / name).string(); }

    std::string write_file(const std::string& name, const std::string& bytes) const {
        const std::string p = path(name);
        std::ofstream f(p, std::ios::binary);
        f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        return p;
    }

    // Expects read_stl(p, scale) to throw InputError naming p and containing `needle`.
    static void expect_error(const std::string& p, const std::string& needle, double scale = 1.0) {
        try {
            (void)read_stl(p, scale);
            FAIL() << "expected InputError for " << p;
        } catch (const InputError& e) {
            const std::string msg = e.what();
            EXPECT_NE(msg.find(p), std::string::npos) << msg;
            EXPECT_NE(msg.find(needle), std::string::npos) << "missing '" << needle << "': " << msg;
        }
    }

    fs::path dir_;
};

TriangleMesh sample_mesh() {
    // A closed, outward tetrahedron with unround coordinates (metres).
    TriangleMesh m;
    m.vertices = {{0.0123456789, -0.02, 0.0}, {0.05, 0.001, 1.0e-3 / 3.0},
                  {0.0, 0.04, 0.007}, {0.02, 0.01, 0.03}};
    m.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    return m;
}

void expect_same_triangles(const TriangleMesh& a, const TriangleMesh& b, double tol) {
    ASSERT_EQ(a.triangles.size(), b.triangles.size());
    for (std::size_t t = 0; t < a.triangles.size(); ++t) {
        for (int k = 0; k < 3; ++k) {
            const Vec3& p = a.vertices[static_cast<std::size_t>(a.triangles[t][k])];
            const Vec3& q = b.vertices[static_cast<std::size_t>(b.triangles[t][k])];
            if (tol == 0.0) {
                EXPECT_EQ(p, q) << "triangle " << t << " vertex " << k;
            } else {
                EXPECT_LE(norm(p - q), tol) << "triangle " << t << " vertex " << k;
            }
        }
    }
}

std::string u32(std::uint32_t v) {
    std::string s(4, '\0');
    for (int k = 0; k < 4; ++k) s[static_cast<std::size_t>(k)] = static_cast<char>(v >> (8 * k));
    return s;
}

std::string f32(float f) {
    std::uint32_t u = 0;
    std::memcpy(&u, &f, 4);
    return u32(u);
}

// Binary STL with the given header (padded to 80 bytes) and triangles given as 9 floats each.
std::string binary_stl(std::string header, const std::vector<std::array<float, 9>>& tris,
                       std::uint32_t declared) {
    header.resize(80, ' ');
    std::string s = header + u32(declared);
    for (const auto& t : tris) {
        s += f32(0) + f32(0) + f32(0);
        for (const float x : t) s += f32(x);
        s += std::string(2, '\0');
    }
    return s;
}

const char* kAsciiTriangle =
    "solid one\n"
    "  facet normal 0 0 1\n"
    "    outer loop\n"
    "      vertex 0 0 0\n"
    "      vertex 1 0 0\n"
    "      vertex 0 1 0\n"
    "    endloop\n"
    "  endfacet\n"
    "endsolid one\n";

TEST_F(StlTest, AsciiRoundTripIsExact) {
    const TriangleMesh m = sample_mesh();
    const std::string p = path("tet_ascii.stl");
    write_stl(p, m, false, 1.0, "tet");
    const TriangleMesh r = read_stl(p, 1.0);
    expect_same_triangles(m, r, 0.0);
    EXPECT_EQ(r.vertices.size(), 4u);  // welded
    EXPECT_FALSE(fs::exists(p + ".tmp"));
}

TEST_F(StlTest, BinaryRoundTripMatchesToFloatPrecision) {
    TriangleMesh exact;  // float-representable coordinates round-trip exactly
    exact.vertices = {{0.5, 0.25, 0.0}, {1.0, 0.125, 0.0}, {0.0, 1.0, 0.0625}, {0.25, 0.5, 2.0}};
    exact.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    const std::string p = path("exact.stl");
    write_stl(p, exact, true, 1.0, "exact");
    EXPECT_EQ(fs::file_size(p), 84u + 50u * 4u);
    expect_same_triangles(exact, read_stl(p, 1.0), 0.0);

    const TriangleMesh m = sample_mesh();
    const std::string q = path("tet_bin.stl");
    write_stl(q, m, true, 1.0, "tet");
    const TriangleMesh r = read_stl(q, 1.0);
    expect_same_triangles(m, r, 0.05 * 1.2e-7);
    EXPECT_EQ(r.vertices.size(), 4u);
}

TEST_F(StlTest, ScaleOutAndScaleInCancel) {
    const TriangleMesh m = sample_mesh();
    const std::string p = path("mm.stl");
    write_stl(p, m, false, 1000.0, "millimetres");
    expect_same_triangles(m, read_stl(p, 1.0e-3), 1e-16);
    const TriangleMesh in_mm = read_stl(p, 1.0);
    EXPECT_NEAR(in_mm.vertices[in_mm.triangles[0][2]].x, 50.0, 1e-12);  // original vertex 1
}

TEST_F(StlTest, BinaryWhoseHeaderStartsWithSolid) {
    const std::string p = write_file(
        "solid_header.stl",
        binary_stl("solid but actually binary",
                   {{0, 0, 0, 1, 0, 0, 0, 1, 0}, {1, 0, 0, 1, 1, 0, 0, 1, 0}}, 2));
    const TriangleMesh m = read_stl(p, 2.0);
    ASSERT_EQ(m.triangles.size(), 2u);
    EXPECT_EQ(m.vertices.size(), 4u);
    EXPECT_EQ(m.vertices[1], (Vec3{2, 0, 0}));
}

TEST_F(StlTest, AsciiVariantsAccepted) {
    const std::string upper =
        "SOLID Part 1 with spaces\r\n FACET NORMAL 0 0 0\r\n OUTER LOOP\r\n VERTEX +0 0 0\r\n"
        " VERTEX 1.0e0 0 0\r\n VERTEX 0 1E+0 0\r\n ENDLOOP\r\n ENDFACET\r\nENDSOLID Part 1\r\n"
        "solid second\nfacet normal 0 0 1 outer loop vertex 1 0 0 vertex 1 1 0 vertex 0 1 0 "
        "endloop endfacet\n";  // second solid without endsolid
    const TriangleMesh m = read_stl(write_file("variants.stl", upper), 1.0);
    EXPECT_EQ(m.triangles.size(), 2u);
    EXPECT_EQ(m.vertices.size(), 4u);
    const TriangleMesh one = read_stl(write_file("one.stl", kAsciiTriangle), 0.5);
    EXPECT_EQ(one.vertices[2], (Vec3{0, 0.5, 0}));
}

TEST_F(StlTest, MissingFileAndDirectory) {
    expect_error(path("does_not_exist.stl"), "does not exist");
    fs::create_directories(path("a_dir.stl"));
    expect_error(path("a_dir.stl"), "directory");
}

TEST_F(StlTest, EmptyFile) { expect_error(write_file("empty.stl", ""), "empty"); }

TEST_F(StlTest, TruncatedBinary) {
    std::string b =
        binary_stl("binary", {{0, 0, 0, 1, 0, 0, 0, 1, 0}, {1, 0, 0, 1, 1, 0, 0, 1, 0}}, 2);
    b.resize(b.size() - 7);
    expect_error(write_file("truncated.stl", b), "truncated");
    std::string s = binary_stl("solid looks ascii", {{0, 0, 0, 1, 0, 0, 0, 1, 0}}, 3);
    expect_error(write_file("truncated_solid.stl", s), "binary");
    expect_error(write_file("short.stl", "garbage"), "too short");
}

TEST_F(StlTest, MalformedAsciiNamesTheLine) {
    std::string bad = kAsciiTriangle;
    bad.replace(bad.find("vertex 1 0 0"), 12, "vertx 1 0 0");
    expect_error(write_file("typo.stl", bad), "line 5");
    std::string number = kAsciiTriangle;
    number.replace(number.find("vertex 0 1 0"), 12, "vertex 0 1,5 0");
    expect_error(write_file("comma.stl", number), "line 6");
    const std::string cut = std::string(kAsciiTriangle).substr(0, 80);
    expect_error(write_file("cut.stl", cut), "end of the file");
    expect_error(write_file("after.stl", std::string(kAsciiTriangle) + "junk\n"), "line 10");
}

TEST_F(StlTest, NonFiniteCoordinates) {
    std::string nan = kAsciiTriangle;
    nan.replace(nan.find("vertex 1 0 0"), 12, "vertex nan 0 0");
    expect_error(write_file("nan.stl", nan), "line 5");
    expect_error(write_file("nan2.stl", nan), "not a finite");
    std::string inf = kAsciiTriangle;
    inf.replace(inf.find("vertex 0 1 0"), 12, "vertex 0 inf 0");
    expect_error(write_file("inf.stl", inf), "not a finite");
    const float q = std::numeric_limits<float>::quiet_NaN();
    expect_error(write_file("nan_bin.stl", binary_stl("b", {{0, 0, 0, 1, q, 0, 0, 1, 0}}, 1)),
                 "triangle 0: vertex 1 has a non-finite");
    const float i = std::numeric_limits<float>::infinity();
    expect_error(write_file("inf_bin.stl", binary_stl("b", {{0, 0, 0, 1, 0, 0, 0, 1, i}}, 1)),
                 "non-finite");
}

TEST_F(StlTest, DegenerateTriangles) {
    std::string deg = kAsciiTriangle;
    deg.replace(deg.find("vertex 0 1 0"), 12, "vertex 2 0 0");
    expect_error(write_file("deg.stl", deg), "triangle 0 (line 2) is degenerate");
    const std::string bin =
        binary_stl("b", {{0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 0, 0, 1, 1, 1, 2, 2, 2}}, 2);
    expect_error(write_file("deg_bin.stl", bin), "triangle 1 is degenerate");
}

TEST_F(StlTest, ZeroTriangles) {
    expect_error(write_file("zero.stl", "solid nothing\nendsolid nothing\n"), "zero triangles");
    expect_error(write_file("zero_bin.stl", binary_stl("b", {}, 0)), "zero triangles");
}

TEST_F(StlTest, BadScale) {
    const std::string p = write_file("ok.stl", kAsciiTriangle);
    EXPECT_NO_THROW((void)read_stl(p, 1.0));
    expect_error(p, "scale", 0.0);
    expect_error(p, "scale", -1.0);
    expect_error(p, "scale", std::numeric_limits<double>::quiet_NaN());
    expect_error(p, "scale", std::numeric_limits<double>::infinity());
}

TEST_F(StlTest, WriteErrorsNameThePath) {
    const std::string p = path("no_such_dir/out.stl");
    try {
        write_stl(p, sample_mesh(), false, 1.0, "x");
        FAIL() << "expected InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
    }
    EXPECT_THROW(write_stl(path("s.stl"), sample_mesh(), true, 0.0, "x"), InputError);
}

}  // namespace
}  // namespace rheo
