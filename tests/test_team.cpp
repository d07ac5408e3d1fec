// test_team.cpp: how the step's threads share the rows (state/team_rows.h, step/team_balance.h):
// every chunk of the work queue runs exactly once whatever the delays, a delayed thread's
// chunks are taken by the others, and the rebalance moves the bounds half way to equal cost.
#include <gtest/gtest.h>
#include <omp.h>

#include <chrono>
#include <thread>
#include <vector>

#include "state/team_rows.h"
#include "step/team_balance.h"

namespace rheo {
namespace {

State bare_state(int n, int capacity) {
    State s;
    s.n = n;
    s.team.capacity = capacity;
    s.team.first.assign(static_cast<std::size_t>(capacity) + 1, 0);
    s.team.next.assign(static_cast<std::size_t>(capacity) + 1, 0);
    s.team.busy.assign(static_cast<std::size_t>(capacity) * TeamSplit::kStride, 0.0);
    s.team.queue.assign(static_cast<std::size_t>(TeamSplit::kQueues) * capacity * TeamSplit::kStride, 0);
    return s;
}

TEST(TeamQueue, EveryChunkRunsOnceAndADelayedThreadIsHelped) {
    // 3 threads (oversubscribed on a 2-core machine), 5000 rows (the last chunk of each share
    // shorter than 64): thread 0 sleeps 1 ms in each chunk it runs (40 ms for its own), so the
    // others finish first and take its chunks from the back. Every row is counted by exactly
    // one run.
    omp_set_dynamic(0);
    for (int nt : {2, 3}) {
        State s = bare_state(5000, 4);
        prepare_team_split(s, nt);
        ASSERT_EQ(s.team.threads, nt);
        fill_team_queue(s, 0, nt);
        std::vector<int> runs(static_cast<std::size_t>(s.n), 0);
        std::vector<double> helped(static_cast<std::size_t>(nt), 0.0);
        std::vector<int> owner_of(static_cast<std::size_t>(s.n), -1);
#pragma omp parallel num_threads(nt)
        {
            const int t = omp_get_thread_num();
            helped[static_cast<std::size_t>(t)] = for_each_team_chunk(s, 0, [&](int begin, int end) {
                if (t == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
                for (int i = begin; i < end; ++i) {
                    ++runs[static_cast<std::size_t>(i)];
                    owner_of[static_cast<std::size_t>(i)] = t;
                }
            });
        }
        for (int i = 0; i < s.n; ++i) ASSERT_EQ(runs[static_cast<std::size_t>(i)], 1) << "row " << i << ", " << nt << " threads";
        // Thread 0's last rows were taken by another thread.
        EXPECT_NE(owner_of[static_cast<std::size_t>(s.team.first[1]) - 1], 0) << nt << " threads";
        double others = 0, credited = 0;
        for (int t = 1; t < nt; ++t) others += helped[static_cast<std::size_t>(t)];
        for (int t = 0; t < nt; ++t) credited += s.team.busy[static_cast<std::size_t>(t) * TeamSplit::kStride + TeamSplit::kBusy];
        EXPECT_GT(s.team.busy[TeamSplit::kBusy], 0.0);  // others worked on thread 0's rows
        // Each thread's time on another's rows is credited to the owner (sums in another
        // order: to rounding).
        EXPECT_NEAR(credited, others + helped[0], 1e-9 * (others + helped[0]) + 1e-15);
    }
}

TEST(TeamQueue, OutsideARegionOneThreadRunsEveryRow) {
    State s = bare_state(1000, 2);
    std::vector<int> runs(1000, 0);
    const double helped = for_each_team_chunk(s, 0, [&](int b, int e) {
        EXPECT_LE(e - b, kQueueChunk);
        for (int i = b; i < e; ++i) ++runs[static_cast<std::size_t>(i)];
    });
    EXPECT_EQ(helped, 0.0);
    for (int r : runs) ASSERT_EQ(r, 1);
}

TEST(TeamBalance, BoundsMoveHalfWayToEqualCost) {
    // Two threads on rows [0, 500) and [500, 1000); thread 0's rows cost 3 s, thread 1's 1 s.
    // Taking each thread's cost as uniform over its rows, half the total (2 s) is reached at
    // row 333.3; the bound moves half way there: round(0.5 (500 + 333.3)) = 417.
    State s = bare_state(1000, 2);
    prepare_team_split(s, 2);
    ASSERT_EQ(s.team.first[1], 500);
    s.team.busy[0 * TeamSplit::kStride + TeamSplit::kBusy] = 3.0;
    s.team.busy[1 * TeamSplit::kStride + TeamSplit::kBusy] = 1.0;
    for (int k = 0; k < kTeamRebalanceInterval - 1; ++k) rebalance_team_split(s);
    EXPECT_EQ(s.team.first[1], 500);  // not before kTeamRebalanceInterval steps
    rebalance_team_split(s);
    EXPECT_EQ(s.team.first[0], 0);
    EXPECT_EQ(s.team.first[1], 417);
    EXPECT_EQ(s.team.first[2], 1000);
    EXPECT_EQ(s.team.busy[TeamSplit::kBusy], 0.0);  // measured afresh for the next interval
    // Equal costs leave the bounds where they are.
    s.team.busy[0 * TeamSplit::kStride] = 2.0;
    s.team.busy[1 * TeamSplit::kStride] = 2.0;
    for (int k = 0; k < kTeamRebalanceInterval; ++k) rebalance_team_split(s);
    EXPECT_EQ(s.team.first[1], 417);
}

TEST(TeamBalance, ThreeThreadsAndTheFewestRows) {
    // Three equal shares of 900 rows; all the cost in thread 2's rows: the bounds move up half
    // way to where the cost splits in thirds (rows 700 and 800), but each thread keeps at least
    // min(64, n / (4 nt)) = 64 rows.
    State s = bare_state(900, 3);
    prepare_team_split(s, 3);
    ASSERT_EQ(s.team.first[1], 300);
    ASSERT_EQ(s.team.first[2], 600);
    s.team.busy[2 * TeamSplit::kStride] = 1.0;
    for (int k = 0; k < kTeamRebalanceInterval; ++k) rebalance_team_split(s);
    EXPECT_EQ(s.team.first[1], 500);  // 0.5 (300 + 700)
    EXPECT_EQ(s.team.first[2], 700);  // 0.5 (600 + 800)
    // A sort re-orders the rows: the split starts again from even shares.
    ++s.sort.sorts;
    prepare_team_split(s, 3);
    EXPECT_EQ(s.team.first[1], 300);
}

}  // namespace
}  // namespace rheo
