// step_context.h: what the stages of one step share (step/step.cpp, docs/step.md).
//
// StepContext (one per step or compute_forces call, on the caller's stack) carries the Model
// and the State, the team's size, the stage timer between regions and the team's shared
// scratch (the stale flag, the merged checks). TeamMember is one thread's view of it inside the
// region: its own copy of the stage timer, its busy-time bookkeeping for the balance
// (step/team_balance.h: time on other threads' rows and at barriers left out) and its part of
// the checks. run_team opens the region; the stages are plain functions of a TeamMember.
#pragma once

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstddef>

#include "model/model.h"
#include "state/state.h"
#include "state/team_rows.h"
#include "step/step.h"
#include "step/team_balance.h"

namespace rheo {

using StepClock = std::chrono::steady_clock;

inline double seconds_since(StepClock::time_point t0) {
    return std::chrono::duration<double>(StepClock::now() - t0).count();
}

// Stage times as seen by the team's first thread (outside a region: the calling thread): each
// lap adds the time since its previous lap to a stage's slot, so a stage that a barrier closes
// also carries that thread's wait at the barrier, and the stages add up to the step. The other
// threads' laps are no-ops.
class Laps {
public:
    Laps() : last_(StepClock::now()) {}
    void lap(double& slot) {
        if (omp_get_thread_num() != 0) return;
        const StepClock::time_point now = StepClock::now();
        slot += std::chrono::duration<double>(now - last_).count();
        last_ = now;
    }

private:
    StepClock::time_point last_;
};

// Threads for the step's region: one below kParallelMinParticles (a region costs microseconds),
// and never more than the per-thread scratch that make_state allocated.
inline int team_size(const State& s) {
    if (s.n < kParallelMinParticles) return 1;
    const int nt = std::min(omp_get_max_threads(), s.team.capacity);
    return std::max(1, std::min(nt, static_cast<int>(s.mesh.scratch.size())));
}

// The split of the rows (remade after a sort, which re-orders them) and the work queues of the
// force passes. One thread.
inline void prepare_rows(State& s, int nt) {
    prepare_team_split(s, nt);
    for (int q = 0; q < TeamSplit::kQueues; ++q) fill_team_queue(s, q, nt);
}

struct StepContext {
    // Sizes the team and prepares its rows; the stage timer starts after that.
    StepContext(const Model& model, State& state) : m(model), s(state), threads(team_size(state)) {
        prepare_rows(s, threads);
        laps = Laps();
        scan.bad = s.n;
    }
    const Model& m;
    State& s;
    const int threads;
    bool sort = false;  // a spatial sort is due (decided by one thread, before the neighbour stage)
    // Each on its own cache line, away from the first thread's stack.
    alignas(64) Laps laps;       // the first thread's stage timer, carried across regions
    alignas(64) int stale = 0;   // some particle has left its skin (collide/neighbor_list.h)
    alignas(64) StateScan scan;  // the team's checks, merged from each thread's
};

class TeamMember {
public:
    explicit TeamMember(StepContext& c) : m(c.m), s(c.s), step(c), laps_(c.laps) { scan.bad = s.n; }
    const Model& m;
    State& s;
    StepContext& step;
    StateScan scan;  // this thread's checks

    void lap(double& slot) { laps_.lap(slot); }
    // A team barrier, its wait left out of this thread's busy time.
    void barrier() {
        const StepClock::time_point at = StepClock::now();
#pragma omp barrier
        waited_ += seconds_since(at);
    }
    // for_each_team_chunk (state/team_rows.h) with the time on other threads' rows, which it
    // credits to them, left out of this thread's busy time.
    template <class F>
    void for_each_chunk(int queue, F&& f) {
        helped_ += for_each_team_chunk(s, queue, f);
    }
    // From here on this thread's time counts as busy, less its barriers and its help.
    void start_busy_time() {
        busy_since_ = StepClock::now();
        helped_ = waited_ = 0.0;
    }
    // Adds the busy time since start_busy_time to this thread's slots of s.team.busy (when the
    // split was made for this team).
    void credit_busy_time() const {
        if (s.team.threads != step.threads) return;
        const double own = seconds_since(busy_since_) - helped_ - waited_;
        double* slot = s.team.busy.data() + static_cast<std::size_t>(omp_get_thread_num()) * TeamSplit::kStride;
        slot[TeamSplit::kBusy] += own;
        slot[TeamSplit::kOwnTotal] += own;
        slot[TeamSplit::kHelpTotal] += helped_;
        slot[TeamSplit::kWaitTotal] += waited_;
    }
    // End of the region: the first thread's timer goes back to the context.
    void leave() {
        if (omp_get_thread_num() == 0) step.laps = laps_;
    }

private:
    Laps laps_;
    StepClock::time_point busy_since_{};
    double helped_ = 0.0, waited_ = 0.0;
};

// Runs stages(member) on every thread of a region of c.threads threads.
template <class Stages>
void run_team(StepContext& c, Stages&& stages) {
#pragma omp parallel num_threads(c.threads)
    {
        TeamMember t(c);
        stages(t);
        t.leave();
    }
}

}  // namespace rheo
