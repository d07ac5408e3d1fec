// Tests of the spatial sort (collide/spatial_sort.h): what it moves, that contact history follows
// its pair, that the physics does not change, and that it runs when it should.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "collide/neighbor_list.h"
#include "collide/spatial_sort.h"
#include "core/quat.h"
#include "io/checkpoint.h"
#include "measure/probes.h"
#include "state/particle_arrays.h"
#include "state/state_fields.h"
#include "support/scenarios.h"
#include "support/settling_case.h"
#include "support/state_bytes.h"

namespace rheo {
namespace {

using scenarios::PackingSpec;
using scenarios::Scene;
using scenarios::SceneMaterial;

// A dense, moving, walled bed of 12 x 12 x 8 = 1152 spheres (above kParallelMinParticles, so
// the sort runs), radii 1 mm +- 5 %, 2 % gaps, random velocities and spins.
Scene dense_bed() {
    const PackingSpec p{.nx = 12, .ny = 12, .nz = 8, .origin = {1.1e-3, 1.1e-3, 1.1e-3}, .spacing = 2.0e-3,
                        .r_mean = 1e-3, .r_spread = 0.05, .jitter = 2e-5, .v_rms = 0.2, .drift = {},
                        .w_rms = 50.0, .seed = 7};
    Scene s = scenarios::random_packing(p);
    s.walls = scenarios::box_walls({0, 0, 0}, {24.2e-3, 24.2e-3, 40e-3});
    s.gravity = {0, 0, -9.81};
    return s;
}

SceneMaterial bed_material(int sort_interval) {
    SceneMaterial m;
    m.dt = 1e-6;
    m.sort_interval = sort_interval;
    return m;
}

// Position of each particle id after the run.
std::map<std::int64_t, Vec3> positions_by_id(const State& s) {
    std::map<std::int64_t, Vec3> out;
    for (int i = 0; i < s.n; ++i) out[s.id[i]] = {s.x[i], s.y[i], s.z[i]};
    return out;
}

TEST(SpatialSort, EveryPerParticleFieldIsReorderedOrRebuilt) {
    // Guard against a new per-particle array that the sort would leave in the old order: every
    // vector field a checkpoint carries is either in for_each_particle_array or one of the
    // structures the sort re-maps or rebuilds (neighbour list, grid, clumps, mesh bodies).
    Simulation sim = scenarios::make_scene(dense_bed(), bed_material(1000));
    std::set<std::string> moved;
    for_each_particle_array(sim.state, [&](const char* name, const auto&) { moved.insert(name); });
    std::vector<std::string> missing;
    for_each_field(sim.state, [&](const char* name, const auto& field) {
        using T = std::decay_t<decltype(field)>;
        const std::string key = name;
        if constexpr (requires { field.size(); typename T::value_type; }) {
            if constexpr (!std::is_same_v<T, std::string>) {
                for (const char* prefix : {"nbr.", "grid.", "clumps."})
                    if (key.rfind(prefix, 0) == 0) return;
                if (key == "bodies" || key == "drives") return;
                if (!moved.count(key)) missing.push_back(key);
            }
        }
    });
    EXPECT_TRUE(missing.empty()) << "not re-ordered by the spatial sort: " << missing.front();
    EXPECT_GE(moved.size(), 40u);
}

TEST(SpatialSort, ParticlesEndInMortonOrderAndHistoryFollowsItsPair) {
    const scenarios::OmpThreads one_thread(1);
    // Sorted once at the first build (interval 1e9), then 300 steps of a dense moving bed build
    // up tangential history and move the particles off their first Morton cells. Sort again and
    // rebuild: every pair must find its history (negated where it is now stored the other way
    // round), positions by id must not change, and the keys must be in Morton order.
    Simulation sim = scenarios::make_scene(dense_bed(), bed_material(1000000000));
    const Model& m = sim.model();
    State& s = sim.state;
    ASSERT_EQ(s.sort.sorts, 1);
    ASSERT_TRUE(sim.advance(300)) << s.diag.failure;
    ASSERT_EQ(s.sort.sorts, 1);
    const int stride = m.history_stride;
    ASSERT_EQ(stride, 3);

    std::map<std::pair<std::int64_t, std::int64_t>, std::vector<double>> hist;
    int nonzero = 0;
    for (int i = 0; i < s.n; ++i)
        for (std::int64_t k = s.nbr.start[i]; k < s.nbr.start[i + 1]; ++k) {
            const int j = s.nbr.j[k];
            std::vector<double> h(s.nbr.hist.begin() + k * stride,
                                  s.nbr.hist.begin() + (k + 1) * stride);
            nonzero += std::any_of(h.begin(), h.end(), [](double v) { return v != 0.0; });
            hist[{s.id[i], s.id[j]}] = h;
        }
    ASSERT_GT(nonzero, 500) << "the scene must build up history to test";
    const auto before = positions_by_id(s);
    const std::vector<std::int64_t> id_before = s.id;

    spatial_sort(m, s);
    build_neighbor_list(m, s);
    EXPECT_EQ(s.sort.sorts, 2);

    // Morton order: the code part of the keys is non-decreasing and the ids are a permutation.
    for (int p = 1; p < s.n; ++p) EXPECT_LE(s.sort.key[p - 1] >> 32, s.sort.key[p] >> 32);
    std::set<std::int64_t> ids(s.id.begin(), s.id.end());
    EXPECT_EQ(ids.size(), static_cast<std::size_t>(s.n));
    int moved = 0;
    for (int i = 0; i < s.n; ++i) moved += s.id[i] != id_before[i];

    int found = 0, turned = 0;
    for (int i = 0; i < s.n; ++i)
        for (std::int64_t k = s.nbr.start[i]; k < s.nbr.start[i + 1]; ++k) {
            const int j = s.nbr.j[k];
            const double* h = s.nbr.hist.data() + k * stride;
            auto same = hist.find({s.id[i], s.id[j]});
            auto flip = hist.find({s.id[j], s.id[i]});
            if (same != hist.end()) {
                for (int q = 0; q < stride; ++q) EXPECT_EQ(h[q], same->second[q]);
                ++found;
                hist.erase(same);
            } else if (flip != hist.end()) {
                for (int q = 0; q < stride; ++q) EXPECT_EQ(h[q], -flip->second[q]);
                ++found;
                ++turned;
                hist.erase(flip);
            } else {
                for (int q = 0; q < stride; ++q) EXPECT_EQ(h[q], 0.0);
            }
        }
    // Pairs left out of the new list have moved beyond the list's reach since the last build:
    // they cannot be in contact, so none of them may have had history.
    for (const auto& [pair, h] : hist)
        for (double v : h) EXPECT_EQ(v, 0.0) << "pair " << pair.first << "-" << pair.second;
    EXPECT_GT(found, 3000);
    EXPECT_GT(turned, 0);
    EXPECT_EQ(positions_by_id(s), before);
    std::printf("  %d pairs (%d with history) carried, %d turned round; %d particles moved, "
                "%zu pairs out of reach dropped\n", found, nonzero, turned, moved, hist.size());
}

// The bed is first put in reverse Morton order by hand (every per-particle block and the pair
// list re-mapped with the inverse permutation, every pair turned round with its history negated),
// so the sort must move every particle and turn every pair back: the history must come back
// exactly (mirrored twice), for tangential history alone and with EPSD2 rolling history.
void reversed_bed_round_trip(const std::vector<std::string>& overrides, int expected_stride) {
    const scenarios::OmpThreads one_thread(1);
    Simulation sim = make_simulation_from_toml(
        scenarios::scene_toml(dense_bed(), bed_material(1000000000)), overrides);
    const Model& m = sim.model();
    State& s = sim.state;
    ASSERT_TRUE(sim.advance(300)) << s.diag.failure;
    const int stride = m.history_stride;
    ASSERT_EQ(stride, expected_stride);
    spatial_sort(m, s);  // in Morton order of the current positions
    build_neighbor_list(m, s);
    const auto before = positions_by_id(s);
    const std::vector<std::int64_t> sorted_ids = s.id;
    std::map<std::pair<std::int64_t, std::int64_t>, std::vector<double>> hist;
    for (int i = 0; i < s.n; ++i)
        for (std::int64_t k = s.nbr.start[i]; k < s.nbr.start[i + 1]; ++k)
            hist[{s.id[i], s.id[s.nbr.j[k]]}] = std::vector<double>(
                s.nbr.hist.begin() + k * stride, s.nbr.hist.begin() + (k + 1) * stride);

    // Reverse the order. The sort depends on positions only (no two centres share a Morton
    // cell), so sorting the reversed bed must give back this order exactly, with every pair
    // stored as before and its history where it was.
    auto reverse_all = [&](auto& v) {
        if (v.empty()) return;
        const std::size_t w = v.size() / static_cast<std::size_t>(s.n);
        auto copy = v;
        for (int p = 0; p < s.n; ++p)
            std::copy_n(copy.begin() + static_cast<std::size_t>(s.n - 1 - p) * w, w,
                        v.begin() + static_cast<std::size_t>(p) * w);
    };
    for_each_particle_array(s, [&](const char*, auto& v) { reverse_all(v); });
    // The pair list in the reversed indices: pair (i, j), i < j becomes (n-1-j, n-1-i), turned.
    {
        NeighborList& nl = s.nbr;
        std::vector<std::vector<std::pair<int, std::vector<double>>>> rows(s.n);
        for (int i = 0; i < s.n; ++i)
            for (std::int64_t k = nl.start[i]; k < nl.start[i + 1]; ++k) {
                std::vector<double> h(nl.hist.begin() + k * stride, nl.hist.begin() + (k + 1) * stride);
                for (double& v : h) v = -v;  // tangential spring, rolling torque: antisymmetric
                rows[s.n - 1 - nl.j[k]].push_back({s.n - 1 - i, h});
            }
        std::int64_t k = 0;
        for (int i = 0; i < s.n; ++i) {
            std::sort(rows[i].begin(), rows[i].end());
            nl.start[i] = k;
            for (const auto& [j, h] : rows[i]) {
                nl.j[k] = j;
                std::copy(h.begin(), h.end(), nl.hist.begin() + k * stride);
                ++k;
            }
        }
        nl.start[s.n] = k;
    }
    ASSERT_NE(s.id, sorted_ids);

    spatial_sort(m, s);
    build_neighbor_list(m, s);
    EXPECT_EQ(s.id, sorted_ids) << "sorting depends on positions only";
    EXPECT_EQ(positions_by_id(s), before);
    int checked = 0;
    for (int i = 0; i < s.n; ++i)
        for (std::int64_t k = s.nbr.start[i]; k < s.nbr.start[i + 1]; ++k) {
            auto it = hist.find({s.id[i], s.id[s.nbr.j[k]]});
            ASSERT_NE(it, hist.end()) << "pair orientation after the round trip";
            for (int q = 0; q < stride; ++q) EXPECT_EQ(s.nbr.hist[k * stride + q], it->second[q]);
            ++checked;
        }
    EXPECT_EQ(checked, static_cast<int>(hist.size()));
    int with_history = 0;
    for (const auto& [pair, h] : hist)
        with_history += std::any_of(h.begin() + 3, h.end(), [](double v) { return v != 0.0; });
    if (stride > 3) {
        EXPECT_GT(with_history, 500) << "rolling history must be exercised";
    }
}

TEST(SpatialSort, ReversedBedIsSortedWithHistoryMirrored) {
    reversed_bed_round_trip({}, 3);
}

TEST(SpatialSort, ReversedBedIsSortedWithRollingHistoryMirrored) {
    reversed_bed_round_trip({"contact.rolling=\"epsd2\"",
                             "pairs.grain-grain.rolling_friction=0.3"}, 6);
}

TEST(SpatialSort, SortingDoesNotChangeThePhysics) {
    const scenarios::OmpThreads one_thread(1);
    // The same bed, 2000 steps without the sort and with a sort every 100 steps. Sums over a
    // particle's contacts run in another order, so the runs differ by rounding, amplified by the
    // dynamics of a dense bed; tolerance 1e-9 m (5e-7 of the 2 mm diameter) on every position.
    Simulation plain = scenarios::make_scene(dense_bed(), bed_material(0));
    Simulation sorted = scenarios::make_scene(dense_bed(), bed_material(100));
    ASSERT_TRUE(plain.advance(2000)) << plain.state.diag.failure;
    ASSERT_TRUE(sorted.advance(2000)) << sorted.state.diag.failure;
    EXPECT_EQ(plain.state.sort.sorts, 0);
    EXPECT_EQ(sorted.state.sort.sorts, 20);  // the first build and steps 100, 200, ..., 1900
    const auto a = positions_by_id(plain.state), b = positions_by_id(sorted.state);
    ASSERT_EQ(a.size(), b.size());
    double worst = 0;
    int moved_index = 0;
    for (const auto& [id, x] : a) worst = std::max(worst, norm(x - b.at(id)));
    for (int i = 0; i < sorted.state.n; ++i) moved_index += sorted.state.id[i] != plain.state.id[i];
    std::printf("  max position difference with/without sort after 2000 steps: %.3g m; "
                "%d of %d particles at another index\n", worst, moved_index, sorted.state.n);
    EXPECT_LE(worst, 1e-9);
    EXPECT_GT(moved_index, sorted.state.n / 2) << "the sort must really re-order this bed";
}

TEST(SpatialSort, BitIdenticalForOneAndTwoThreadsWithSorting) {
    // A sort every 200 steps over 1000 steps, with 1 and 2 OpenMP threads: the order, the
    // positions, velocities, spins, forces and the pair list must be exactly equal.
    std::vector<std::int64_t> ids[2];
    std::vector<double> values[2];
    std::vector<int> partners[2];
    for (int t = 0; t < 2; ++t) {
        const scenarios::OmpThreads threads(t + 1);
        Simulation sim = scenarios::make_scene(dense_bed(), bed_material(200));
        ASSERT_TRUE(sim.advance(1000)) << sim.state.diag.failure;
        const State& s = sim.state;
        EXPECT_EQ(s.sort.sorts, 5);  // the first build and steps 200, 400, 600, 800
        ids[t] = s.id;
        for (const auto* v : {&s.x, &s.y, &s.z, &s.vx, &s.vy, &s.vz, &s.wx, &s.wy, &s.wz, &s.fx,
                              &s.fy, &s.fz, &s.tx, &s.ty, &s.tz})
            values[t].insert(values[t].end(), v->begin(), v->end());
        partners[t].assign(s.nbr.j.begin(), s.nbr.j.begin() + s.nbr.start[s.n]);
    }
    EXPECT_EQ(ids[0], ids[1]);
    EXPECT_EQ(partners[0], partners[1]);
    ASSERT_EQ(values[0].size(), values[1].size());
    int differing = 0;
    for (std::size_t k = 0; k < values[0].size(); ++k) differing += values[0][k] != values[1][k];
    EXPECT_EQ(differing, 0);
}

TEST(SpatialSort, ResumedSortedRunIsBitIdentical) {
    const scenarios::OmpThreads one_thread(1);
    // 1000 steps straight through with a sort every 200 steps, against 500 steps, a checkpoint
    // (encoded, decoded, restored as a new process would) and 500 more: every field of the final
    // states is identical, and the resumed run went on sorting.
    Simulation a = scenarios::make_scene(dense_bed(), bed_material(200));
    ASSERT_TRUE(a.advance(1000)) << a.state.diag.failure;
    Simulation b = scenarios::make_scene(dense_bed(), bed_material(200));
    ASSERT_TRUE(b.advance(500));
    const std::string file = encode_checkpoint(1, "run", b.state, ByteWriter{});
    Simulation c = scenarios::make_scene(dense_bed(), bed_material(200));
    c.state = restore_state(c.model(), decode_checkpoint(file, "mem").state, "mem");
    ASSERT_TRUE(c.advance(500));
    EXPECT_EQ(c.state.sort.sorts, 2) << "steps 600 and 800";
    EXPECT_EQ(c.state.step, a.state.step);
    EXPECT_TRUE(rheo::test::state_bytes(c.state) == rheo::test::state_bytes(a.state));
}

// 24 cube clumps (Table 2: 64 member spheres each, 1536 members) falling onto the FT4 vessel
// floor, with the sort every `interval` steps.
Simulation clump_bed(int interval) {
    const std::string text = R"(
[run]
dt = 5e-6
threads = 1
[vessel]
preset = "ft4-25mm"
[particles]
initial_velocity = [0, 0, -0.5]
)" + rheo::test::random_cylinder_fill(24, "0.0095", "0.002", "0.016", "0.003", "shape = \"cube\"\n") + R"([neighbor]
sort_interval = )" + std::to_string(interval) + "\n";
    return make_simulation_from_toml(text);
}

TEST(SpatialSort, ClumpMembersFollowTheirBodies) {
    const scenarios::OmpThreads one_thread(1);
    // Sorting moves member spheres to other rows: each clump's member list must follow, so the
    // members stay where the body pose puts them (1e-12 m) and the clumps move as without the
    // sort (poses by clump id within 1e-9 m after 6000 steps: thrown down at 0.5 m/s, they hit
    // the floor and each other).
    Simulation plain = clump_bed(0), sorted = clump_bed(250);
    ASSERT_GE(sorted.state.n, 1024);
    ASSERT_TRUE(plain.advance(6000)) << plain.state.diag.failure;
    std::int64_t contacts = 0;  // summed over the run, every 100 steps
    for (int k = 0; k < 60; ++k) {
        ASSERT_TRUE(sorted.advance(100)) << sorted.state.diag.failure;
        contacts += pair_contacts(sorted.state) + wall_contacts(sorted.state);
    }
    EXPECT_EQ(sorted.state.sort.sorts, 24);  // the first build and steps 250, ..., 5750
    const State& s = sorted.state;
    const Clumps& c = s.clumps;
    double worst_member = 0;
    for (int b = 0; b < c.nb; ++b)
        for (int k = c.member_start[b]; k < c.member_start[b + 1]; ++k) {
            const int i = c.member[k];
            EXPECT_EQ(s.body[i], b);
            const Vec3 want = Vec3{c.x[b], c.y[b], c.z[b]} +
                              rotate(Quat{c.qw[b], c.qx[b], c.qy[b], c.qz[b]}, Vec3{c.ox[k], c.oy[k], c.oz[k]});
            worst_member = std::max(worst_member, norm(want - Vec3{s.x[i], s.y[i], s.z[i]}));
        }
    EXPECT_LE(worst_member, 1e-12);
    const Clumps& p = plain.state.clumps;
    double worst_pose = 0;
    for (int b = 0; b < c.nb; ++b) {
        ASSERT_EQ(c.id[b], p.id[b]);
        worst_pose = std::max(worst_pose, norm(Vec3{c.x[b] - p.x[b], c.y[b] - p.y[b], c.z[b] - p.z[b]}));
    }
    std::printf("  clump poses with/without sort: %.3g m apart at most; members %.3g m off; "
                "%lld member contacts over 60 samples\n", worst_pose, worst_member,
                static_cast<long long>(contacts));
    EXPECT_LE(worst_pose, 1e-9);
    EXPECT_GT(contacts, 50) << "the clumps must touch the floor and each other";
}

TEST(SpatialSort, SmallSystemsAndIntervalZeroAreNotSorted) {
    Scene small = dense_bed();
    small.x.resize(500);
    small.v.resize(500);
    small.w.resize(500);
    small.r.resize(500);
    Simulation a = scenarios::make_scene(small, bed_material(10));
    ASSERT_TRUE(a.advance(50));
    EXPECT_EQ(a.state.sort.sorts, 0);
    for (int i = 1; i < a.state.n; ++i) EXPECT_LT(a.state.id[i - 1], a.state.id[i]);
    Simulation b = scenarios::make_scene(dense_bed(), bed_material(0));
    ASSERT_TRUE(b.advance(50));
    EXPECT_EQ(b.state.sort.sorts, 0);
}

}  // namespace
}  // namespace rheo
