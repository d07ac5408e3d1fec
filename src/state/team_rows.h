// team_rows.h: which particles a thread of the step's team owns (step/step.h, "team code").
//
// Each thread of a region owns one contiguous range of rows for every per-particle stage of the
// step: the pair pass, the walls and mesh bodies, the gather, the two kicks and the checks. On a
// machine where a cache line that moves between cores costs a microsecond, one owner per
// particle for the whole step keeps its data in one core's cache; only the neighbours read
// across a range boundary move (docs/performance.md, "One owner per particle").
// The ranges come from s.team when it was made for this team size (step/team_balance.h moves
// them to even out the threads' measured times), else they split the half neighbour list's
// entries evenly (its early rows hold more entries: a row keeps its partners of higher index);
// before the first build, the rows. Which thread evaluates a row never changes its bits.
#pragma once

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>

#include "state/state.h"

namespace rheo {

struct Rows {
    int begin = 0, end = 0;
};

// First row of share t of nt (t = nt gives n).
inline int first_row_of_share(const State& s, int t, int nt) {
    if (t <= 0) return 0;
    if (t >= nt) return s.n;
    const std::vector<std::int64_t>& start = s.nbr.start;
    if (start.size() < static_cast<std::size_t>(s.n) + 1 || start[static_cast<std::size_t>(s.n)] == 0)
        return static_cast<int>(static_cast<std::int64_t>(s.n) * t / nt);
    const std::int64_t target = start[static_cast<std::size_t>(s.n)] * t / nt;
    return static_cast<int>(std::lower_bound(start.begin(), start.begin() + s.n, target) - start.begin());
}

// The calling thread's rows in the current team (all rows outside a parallel region).
inline Rows team_rows(const State& s) {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
    if (nt == 1) return {0, s.n};
    if (s.team.threads == nt) {
        const auto k = static_cast<std::size_t>(t);
        return {s.team.first[k], s.team.first[k + 1]};
    }
    return {first_row_of_share(s, t, nt), first_row_of_share(s, t + 1, nt)};
}

// Chunks of a team's work queue (rows of kQueueChunk; a thread's last chunk may be shorter).
inline constexpr int kQueueChunk = 64;

// Before a region (one thread): fills queue q of every thread with the chunks of its rows.
inline void fill_team_queue(State& s, int q, int nt) {
    TeamSplit& ts = s.team;
    for (int t = 0; t < nt && ts.threads == nt; ++t) {
        const auto k = static_cast<std::size_t>(t);
        const auto chunks = static_cast<std::uint64_t>((ts.first[k + 1] - ts.first[k] + kQueueChunk - 1) / kQueueChunk);
        // Both cursors start at the bias (the team size): a failed claim moves one cursor past
        // the other by one, at most once per thread, and must not take `back` below zero.
        const auto bias = static_cast<std::uint64_t>(nt);
        ts.queue[(static_cast<std::size_t>(q) * ts.capacity + k) * TeamSplit::kStride] = (bias + chunks) << 32 | bias;
    }
}

// Team code: calls f(begin, end) for chunks of rows until none is left in queue q: first the
// calling thread's own chunks, in row order, then chunks taken from the end of the other
// threads' queues (nearest thread first), so that a thread delayed in this step (by its work
// or by the machine) has its last chunks done by one that finished early. Each chunk is run by
// exactly one thread: a claim is one atomic update of the queue's word, which holds both
// cursors. Outside a region, or before s.team was made for this team, a thread runs its rows.
// The time spent on another thread's chunk is added to that thread's s.team.busy (the cost of
// its rows, for step/team_balance.h) and returned, for the caller to leave out of its own.
template <class F>
double for_each_team_chunk(State& s, int q, F&& f) {
    const TeamSplit& ts = s.team;
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
    if (nt == 1 || ts.threads != nt) {
        const Rows rows = team_rows(s);
        for (int b = rows.begin; b < rows.end; b += kQueueChunk) f(b, std::min(rows.end, b + kQueueChunk));
        return 0.0;
    }
    const auto word = [&](int owner) -> std::uint64_t& {
        return s.team.queue[(static_cast<std::size_t>(q) * ts.capacity + static_cast<std::size_t>(owner)) *
                            TeamSplit::kStride];
    };
    const auto run = [&](int owner, std::uint64_t cursor) {
        const int lo = ts.first[static_cast<std::size_t>(owner)], hi = ts.first[static_cast<std::size_t>(owner) + 1];
        const int b = lo + static_cast<int>(cursor - static_cast<std::uint64_t>(nt)) * kQueueChunk;
        f(b, std::min(hi, b + kQueueChunk));
    };
    for (;;) {  // own chunks from the front
        const std::uint64_t w = std::atomic_ref<std::uint64_t>(word(t)).fetch_add(1);
        const std::uint64_t front = w & 0xffffffffu, back = w >> 32;
        if (front >= back) break;
        run(t, front);
    }
    double stolen = 0.0;
    for (int d = 1; d < nt; ++d) {  // then the others' from the back, nearest first
        for (const int v : {t + d, t - d}) {
            if (v < 0 || v >= nt) continue;
            for (;;) {
                const std::uint64_t w =
                    std::atomic_ref<std::uint64_t>(word(v)).fetch_sub(std::uint64_t{1} << 32);
                const std::uint64_t front = w & 0xffffffffu, back = w >> 32;
                if (front >= back) break;
                const auto t0 = std::chrono::steady_clock::now();
                run(v, back - 1);
                const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
                std::atomic_ref<double>(s.team.busy[static_cast<std::size_t>(v) * TeamSplit::kStride]).fetch_add(dt);
                stolen += dt;
            }
        }
    }
    return stolen;
}

}  // namespace rheo
