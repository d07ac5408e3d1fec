// step.cpp: the pipeline, one parallel region per step (docs/step.md). Each stage is timed into
// s.profile by the team's first thread.
#include "step/step.h"

#include <omp.h>

#include <algorithm>
#include <chrono>

#include "collide/neighbor_list.h"
#include "collide/spatial_sort.h"
#include "dynamics/contact_forces.h"
#include "dynamics/integrate.h"
#include "dynamics/mesh_forces.h"
#include "dynamics/rigid_body.h"
#include "state/team_rows.h"
#include "step/team_balance.h"

namespace rheo {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

// Stage times as seen by the team's first thread (outside a region: the calling thread): each
// lap adds the time since its previous lap to a stage's slot, so a stage that a barrier closes
// also carries that thread's wait at the barrier, and the stages add up to the step. The other
// threads' laps are no-ops.
class Laps {
public:
    Laps() : last_(Clock::now()) {}
    void lap(double& slot) {
        if (omp_get_thread_num() != 0) return;
        const Clock::time_point now = Clock::now();
        slot += std::chrono::duration<double>(now - last_).count();
        last_ = now;
    }

private:
    Clock::time_point last_;
};

// Threads for the step's region: one below kParallelMinParticles (a region costs microseconds),
// and never more than the per-thread scratch that make_state allocated.
int team_size(const State& s) {
    if (s.n < kParallelMinParticles) return 1;
    const int nt = std::min(omp_get_max_threads(), s.team.capacity);
    return std::max(1, std::min(nt, static_cast<int>(s.mesh.scratch.size())));
}

// The split of the rows (remade after a sort, which re-orders them) and the work queues of the
// force passes. One thread.
void prepare_rows(State& s, int nt) {
    prepare_team_split(s, nt);
    for (int q = 0; q < TeamSplit::kQueues; ++q) fill_team_queue(s, q, nt);
}

// Team code: sorts and rebuilds when due, else rebuilds if `stale`.
void refresh_neighbor_list(const Model& m, State& s, bool sort, bool stale) {
    if (sort) {
#pragma omp single
        spatial_sort(m, s);
    }
    if (sort || stale) {
        build_neighbor_list(m, s);
        mark_particles_near_walls(m, s);
    }
}

// The pair entries, walls and mesh bodies of each chunk of rows from the team's queue
// (state/team_rows.h): the work of a row is its pair entries, and where the blade is, its mesh
// contacts; a thread that finished its own chunks early takes chunks another has not reached.
// Each chunk writes only its rows' entries and slots (walls before mesh, as in one thread): the
// same bits for any split. Returns the seconds spent on other threads' rows.
double force_pass(const Model& m, State& s, Laps& laps) {
    return for_each_team_chunk(s, 0, [&](int begin, int end) {
        compute_pair_forces(m, s, begin, end);
        laps.lap(s.profile.pair_forces);
        compute_wall_forces(m, s, begin, end);
        laps.lap(s.profile.wall_forces);
        compute_mesh_forces(m, s, begin, end);
        laps.lap(s.profile.mesh_forces);
    });
}

// What the team does after the forces of a step (Tail::none in compute_forces).
enum class Tail { none, kick_and_scan };

// Team code: the force stages for a current neighbour list: the force pass, one barrier, then
// the gather of each chunk of rows from the team's second queue, with (Tail::kick_and_scan)
// the second half kick and the checks of the same rows while they are in cache; the body loads
// on the team's last thread (a fixed one, so that the balance learns their cost). With clumps,
// their loads and second half after a barrier, and then the checks of each thread's own rows.
// Adds to `helped` this thread's time on other threads' rows (their cost, credited to them by
// for_each_team_chunk) and to `waited` its time at barriers; `scan` gets this thread's checks.
void force_stages(const Model& m, State& s, bool accumulate, Tail tail, Laps& laps, double& helped,
                  double& waited, StateScan& scan) {
    const auto barrier = [&] {
        const Clock::time_point at = Clock::now();
#pragma omp barrier
        waited += seconds_since(at);
    };
    helped += force_pass(m, s, laps);
    barrier();
    laps.lap(s.profile.mesh_forces);
    if (omp_get_thread_num() == omp_get_num_threads() - 1) sum_body_loads(m, s, accumulate);
    const bool kick = tail == Tail::kick_and_scan;
    const bool members = s.clumps.nb > 0;
    helped += for_each_team_chunk(s, 1, [&](int begin, int end) {
        gather_forces(s, begin, end);
        laps.lap(s.profile.gather);
        if (!kick) return;
        kick_second_half(m, s, begin, end);  // clump members wait for their clump
        laps.lap(s.profile.integrate);
        if (members) return;
        scan_rows(m, s, begin, end, scan);
        laps.lap(s.profile.checks);
    });
    if (!members) return;
    barrier();
    reduce_clump_loads(m, s);  // ends on the team's barrier
    laps.lap(s.profile.gather);
    if (!kick) return;
    integrate_clumps_second_half(m, s);
    barrier();
    laps.lap(s.profile.integrate);
    const Rows rows = team_rows(s);
    scan_rows(m, s, rows.begin, rows.end, scan);
    laps.lap(s.profile.checks);
}

}  // namespace

void compute_forces(const Model& m, State& s) {
    const int nt = team_size(s);
    prepare_rows(s, nt);
    int stale = 0;
    bool sort = false;
    Laps laps;
#pragma omp parallel num_threads(nt)
    {
        flag_stale_neighbor_list(m, s, stale);
#pragma omp single
        sort = spatial_sort_due(m, s);
        refresh_neighbor_list(m, s, sort, stale != 0);
        if (sort) {
#pragma omp single
            prepare_rows(s, nt);
        }
        laps.lap(s.profile.neighbor);
        double helped = 0, waited = 0;
        StateScan unused;
        force_stages(m, s, false, Tail::none, laps, helped, waited, unused);
    }
    laps.lap(s.profile.gather);
}

void step(const Model& m, State& s) {
    const Clock::time_point t0 = Clock::now();
    const int nt = team_size(s);
    prepare_rows(s, nt);
    alignas(64) Laps outside;
    // The mesh bodies at the new time (their motion is prescribed: nothing below changes it).
    // The forces are for the new positions and time; the body loads' power is integrated with
    // the time of the new state, so the step's segment is the one containing t_{n+1}.
    update_kinematics(m, s, s.time + m.dt);
    s.time += m.dt;
    const bool sort = spatial_sort_due(m, s);
    outside.lap(s.profile.kinematics);
    // Shared by the team: each on its own cache line, away from the first thread's stack.
    alignas(64) int stale = 0;
    alignas(64) StateScan scan;
    scan.bad = s.n;
#pragma omp parallel num_threads(nt)
    {
        Laps laps = outside;  // own copy: the team's first thread writes it at every stage
        // Kick + drift with last step's forces; has any particle left its skin?
        integrate_first_half(m, s);
        if (s.clumps.nb > 0) {
#pragma omp barrier
        }
        laps.lap(s.profile.integrate);
        flag_stale_neighbor_list(m, s, stale);
#pragma omp barrier
        laps.lap(s.profile.neighbor);
        refresh_neighbor_list(m, s, sort, stale != 0);
        if (sort) {
#pragma omp single
            prepare_rows(s, nt);
        }
        laps.lap(s.profile.neighbor);
        // Forces, the kick with them and the checks.
        const Clock::time_point begin = Clock::now();
        double helped = 0, waited = 0;
        StateScan mine;
        mine.bad = s.n;
        force_stages(m, s, true, Tail::kick_and_scan, laps, helped, waited, mine);
        merge_scan(scan, mine);
        const double own = seconds_since(begin) - helped - waited;
        if (s.team.threads == nt) {
            double* slot = s.team.busy.data() + static_cast<std::size_t>(omp_get_thread_num()) * TeamSplit::kStride;
            slot[TeamSplit::kBusy] += own;
            slot[TeamSplit::kOwnTotal] += own;
            slot[TeamSplit::kHelpTotal] += helped;
            slot[TeamSplit::kWaitTotal] += waited;
        }
        if (omp_get_thread_num() == 0) outside = laps;
    }
    rebalance_team_split(s);
    ++s.step;
    report_state(m, s, scan);
    outside.lap(s.profile.checks);
    s.profile.total += seconds_since(t0);
}

}  // namespace rheo
