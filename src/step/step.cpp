// step.cpp: the pipeline, one parallel region per step (docs/step.md). The stages are functions
// of a TeamMember (step/step_context.h); each is timed into s.profile by the team's first thread.
#include "step/step.h"

#include "collide/neighbor_list.h"
#include "collide/spatial_sort.h"
#include "dynamics/contact_forces.h"
#include "dynamics/integrate.h"
#include "dynamics/mesh_forces.h"
#include "dynamics/servo_drive.h"
#include "dynamics/rigid_body.h"
#include "step/step_context.h"

namespace rheo {

namespace {

// Kick + drift with last step's forces (clumps: their bodies, then a barrier).
void first_half_kick(TeamMember& t) {
    integrate_first_half(t.m, t.s);
    if (t.s.clumps.nb > 0) t.barrier();
    t.lap(t.s.profile.integrate);
}

// Has any particle left its skin? Then (or when a spatial sort is due, sorting first) the
// neighbour list is rebuilt and the particles near walls marked; after a sort the rows are
// split again.
void neighbor_stage(TeamMember& t) {
    StepContext& c = t.step;
    flag_stale_neighbor_list(t.m, t.s, c.stale);
    t.barrier();
    t.lap(t.s.profile.neighbor);
    if (c.sort) {
#pragma omp single
        spatial_sort(t.m, t.s);
    }
    if (c.sort || c.stale != 0) {
        build_neighbor_list(t.m, t.s);
        mark_particles_near_walls(t.m, t.s);
    }
    if (c.sort) {
#pragma omp single
        prepare_rows(t.s, c.threads);
    }
    t.lap(t.s.profile.neighbor);
}

// The pair entries, walls and mesh bodies of each chunk of rows from the team's queue 0
// (state/team_rows.h): the work of a row is its pair entries, and where the blade is, its mesh
// contacts; a thread that finished its own chunks early takes chunks another has not reached.
// Each chunk writes only its rows' entries and slots (walls before mesh, as in one thread): the
// same bits for any split. Ends on a barrier.
void force_pass(TeamMember& t) {
    t.for_each_chunk(0, [&](int begin, int end) {
        compute_pair_forces(t.m, t.s, begin, end);
        t.lap(t.s.profile.pair_forces);
        compute_wall_forces(t.m, t.s, begin, end);
        t.lap(t.s.profile.wall_forces);
        compute_mesh_forces(t.m, t.s, begin, end);
        t.lap(t.s.profile.mesh_forces);
    });
    t.barrier();
    t.lap(t.s.profile.mesh_forces);
}

// The loads on the mesh bodies, on the team's last thread (a fixed one, so that the balance
// learns their cost); the others go on to the gather.
bool on_last_thread() { return omp_get_thread_num() == omp_get_num_threads() - 1; }

void body_loads(TeamMember& t) {
    if (on_last_thread()) sum_body_loads(t.m, t.s);
}

void body_loads_and_energy(TeamMember& t) {
    if (!on_last_thread()) return;
    sum_body_loads(t.m, t.s);
    integrate_body_energy(t.m, t.s);
}

// Clump members' loads into their bodies, after a barrier (ends on the team's barrier).
void clump_loads(TeamMember& t) {
    t.barrier();
    reduce_clump_loads(t.m, t.s);
    t.lap(t.s.profile.gather);
}

// The gather of each chunk of rows from the team's queue 1, then the clumps' loads.
void gather(TeamMember& t) {
    t.for_each_chunk(1, [&](int begin, int end) {
        gather_forces(t.s, begin, end);
        t.lap(t.s.profile.gather);
    });
    if (t.s.clumps.nb > 0) clump_loads(t);
}

// The gather of each chunk of rows from queue 1 with the second half kick and the checks of the
// same rows while they are in cache. With clumps, their loads and second half after a barrier
// (members wait for their clump), then the checks of this thread's own rows.
void gather_kick_and_check(TeamMember& t) {
    const bool members = t.s.clumps.nb > 0;
    t.for_each_chunk(1, [&](int begin, int end) {
        gather_forces(t.s, begin, end);
        t.lap(t.s.profile.gather);
        kick_second_half(t.m, t.s, begin, end);
        t.lap(t.s.profile.integrate);
        if (members) return;
        scan_rows(t.m, t.s, begin, end, t.scan);
        t.lap(t.s.profile.checks);
    });
    if (members) {
        clump_loads(t);
        integrate_clumps_second_half(t.m, t.s);
        t.barrier();
        t.lap(t.s.profile.integrate);
        const Rows rows = team_rows(t.s);
        scan_rows(t.m, t.s, rows.begin, rows.end, t.scan);
        t.lap(t.s.profile.checks);
    }
    merge_scan(t.step.scan, t.scan);
}

}  // namespace

void compute_forces(const Model& m, State& s) {
    StepContext c(m, s);
    c.sort = spatial_sort_due(m, s);
    run_team(c, [](TeamMember& t) {
        neighbor_stage(t);
        force_pass(t);
        body_loads(t);
        gather(t);
    });
    c.laps.lap(s.profile.gather);
}

void step(const Model& m, State& s) {
    const StepClock::time_point t0 = StepClock::now();
    StepContext c(m, s);
    // The mesh bodies at the new time (their motion is prescribed, or a servo's step from the
    // loads of the last step: nothing below changes it).
    // The forces are for the new positions and time; the body loads' power is integrated with
    // the time of the new state, so the step's segment is the one containing t_{n+1}.
    advance_servos(m, s);
    update_kinematics(m, s, s.time + m.dt);
    s.time += m.dt;
    c.sort = spatial_sort_due(m, s);
    c.laps.lap(s.profile.kinematics);
    run_team(c, [](TeamMember& t) {
        first_half_kick(t);
        neighbor_stage(t);
        t.start_busy_time();
        force_pass(t);
        body_loads_and_energy(t);
        gather_kick_and_check(t);
        t.credit_busy_time();
    });
    rebalance_team_split(s);
    ++s.step;
    report_state(m, s, c.scan);
    c.laps.lap(s.profile.checks);
    s.profile.total += seconds_since(t0);
}

}  // namespace rheo
