// test_mesh_grid.cpp: the broad phase against brute force, and allocation-free queries.
//
// Design note. Global operator new is replaced in this executable by a counting version so the
// test can assert that query_sphere and collide_sphere_mesh allocate nothing once the output
// has capacity.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <limits>
#include <new>
#include <random>
#include <stdexcept>
#include <vector>

#include "mesh/blade.h"
#include "mesh/mesh_grid.h"
#include "mesh/sphere_mesh_contact.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

[[gnu::noinline]] void* operator new(std::size_t size) {
    g_allocations.fetch_add(1, std::memory_order_relaxed);
    if (void* p = std::malloc(size == 0 ? 1 : size)) {
        return p;
    }
    throw std::bad_alloc();
}
// Not inlinable, so that GCC does not pair the free() with the builtin new at call sites.
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace rheo {
namespace {

bool overlaps(const MeshAabb& b, const Vec3& c, double r) {
    return b.lo.x <= c.x + r && c.x - r <= b.hi.x && b.lo.y <= c.y + r && c.y - r <= b.hi.y &&
           b.lo.z <= c.z + r && c.z - r <= b.hi.z;
}

std::vector<int> brute_force(const TriangleMesh& m, const Vec3& c, double r) {
    std::vector<int> out;
    for (int t = 0; t < static_cast<int>(m.triangles.size()); ++t) {
        if (overlaps(triangle_bounding_box(m, t), c, r)) out.push_back(t);
    }
    return out;
}

TriangleMesh random_soup(int n, std::mt19937_64& rng) {
    // Triangles of very different sizes, including a few that span the whole box.
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::uniform_real_distribution<double> s(0.001, 0.3);
    TriangleMesh m;
    for (int t = 0; t < n; ++t) {
        const double size = t % 50 == 0 ? 2.0 : s(rng);
        const Vec3 c{u(rng), u(rng), 0.3 * u(rng)};
        for (int k = 0; k < 3; ++k) {
            m.vertices.push_back(c + size * Vec3{u(rng), u(rng), u(rng)});
        }
        m.triangles.push_back({3 * t, 3 * t + 1, 3 * t + 2});
    }
    return m;
}

TEST(MeshGrid, MatchesBruteForceOnRandomSpheres) {
    std::mt19937_64 rng(2024);
    const TriangleMesh m = random_soup(600, rng);
    std::uniform_real_distribution<double> u(-1.5, 1.5);
    std::uniform_real_distribution<double> ur(0.0, 0.4);
    for (const double cell : {0.0, 0.05, 0.3, 5.0}) {
        const MeshGrid grid(m, cell);
        std::vector<int> got;
        for (int k = 0; k < 1500; ++k) {
            const Vec3 c{u(rng), u(rng), u(rng)};
            const double r = k % 10 == 0 ? 0.0 : ur(rng);
            grid.query_sphere(c, r, got);
            ASSERT_EQ(got, brute_force(m, c, r)) << "cell " << cell << " query " << k;
        }
    }
}

TEST(MeshGrid, MatchesBruteForceOnTheBlade) {
    const TriangleMesh blade = generate_blade(ft4_blade_48mm());
    const MeshGrid grid(blade);
    EXPECT_GT(grid.cell_size(), 0.0);
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> u(-0.03, 0.03);
    std::uniform_real_distribution<double> uz(-0.005, 0.06);
    std::vector<int> got;
    for (int k = 0; k < 2000; ++k) {
        const Vec3 c{u(rng), u(rng), uz(rng)};
        grid.query_sphere(c, 1.0e-3, got);
        ASSERT_EQ(got, brute_force(blade, c, 1.0e-3)) << k;
    }
}

TEST(MeshGrid, EdgeCases) {
    const MeshGrid empty;
    std::vector<int> out{1, 2, 3};
    empty.query_sphere({0, 0, 0}, 1.0, out);
    EXPECT_TRUE(out.empty());
    TriangleMesh flat;
    flat.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    flat.triangles = {{0, 1, 2}};
    const MeshGrid g(flat);
    g.query_sphere({0.2, 0.2, 0.0}, 0.0, out);
    EXPECT_EQ(out, std::vector<int>{0});
    g.query_sphere({0.2, 0.2, 0.5}, 0.5, out);  // touching boxes count
    EXPECT_EQ(out, std::vector<int>{0});
    g.query_sphere({0.2, 0.2, 0.5}, 0.49, out);
    EXPECT_TRUE(out.empty());
    g.query_sphere({1e300, 0, 0}, 1.0, out);
    EXPECT_TRUE(out.empty());
    g.query_sphere({0, 0, 0}, std::numeric_limits<double>::quiet_NaN(), out);
    EXPECT_TRUE(out.empty());
    EXPECT_THROW(MeshGrid(flat, std::numeric_limits<double>::infinity()), std::invalid_argument);
}

TEST(MeshGrid, QueriesAndNarrowPhaseDoNotAllocate) {
    const TriangleMesh blade = generate_blade(ft4_blade_48mm());
    const MeshTopology topo = build_mesh_topology(blade);
    const MeshGrid grid(blade, 1.0e-3);
    std::vector<int> candidates;
    candidates.reserve(blade.triangles.size());
    std::vector<MeshContact> contacts(32);
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> u(-0.026, 0.026);
    std::uniform_real_distribution<double> uz(0.0, 0.012);
    std::vector<Vec3> centres;
    for (int k = 0; k < 2000; ++k) centres.push_back({u(rng), u(rng), uz(rng)});
    long found = 0;
    const long before = g_allocations.load();
    for (const Vec3& c : centres) {
        grid.query_sphere(c, 0.6e-3, candidates);
        found += collide_sphere_mesh(c, 0.5e-3, blade, topo, candidates, contacts);
    }
    const long after = g_allocations.load();
    EXPECT_EQ(after - before, 0);
    EXPECT_GT(found, 0);
}

}  // namespace
}  // namespace rheo
