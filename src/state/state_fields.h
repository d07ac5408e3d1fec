// state_fields.h: the one list of every field of State that a checkpoint carries.
//
// for_each_field(s, f) calls f(name, field) for each field, in a fixed order, with field one of
// int, std::int64_t, double, bool, Vec3, std::string, std::vector<T> (T = double, int,
// std::int64_t, char), std::vector<MeshBodyState> or std::vector<Motion> (the bodies' drives,
// whose segments are a std::vector<MotionSegment>). The checkpoint writer and reader
// (io/checkpoint.cpp) are two such visitors, so a field added to State is saved and restored by
// adding one line here. Left out on purpose: the per-thread mesh scratch (MeshContacts::scratch,
// sized for the thread count of the process, rebuilt by make_state; it holds nothing between
// steps), the split of the rows among threads (State::team: timing data for the balance, which
// never changes a result; rebuilt by make_state), the mesh candidate cache (MeshContacts::cache_*: restored empty, which does not change
// results) and the per-step sin/cos of the mesh body angles (recomputed every step), the spatial sort's
// scratch (State::sort: filled by each sort; the sort schedule is a function of the step), and
// nothing else. Every other array, including the neighbour list with its contact
// history, the cell grid, the wall and mesh contact history and the force buffers of the last
// step, is carried, so a resumed run continues bit for bit.
#pragma once

#include "state/particle_arrays.h"
#include "state/state.h"

namespace rheo {

// The fields of one mesh body (pose, velocities, loads, measurement accumulators).
template <class B, class F>
void for_each_body_field(B& b, F&& f) {
    f("origin", b.origin);
    f("theta", b.theta);
    f("velocity", b.velocity);
    f("omega", b.omega);
    f("force", b.force);
    f("torque", b.torque);
    f("contacts", b.contacts);
    f("f_axial", b.f_axial);
    f("t_resist", b.t_resist);
    f("power", b.power);
    f("work", b.work);
    f("ft4_energy", b.ft4_energy);
}

// The fields of one segment of a body's drive (model/motion.h).
template <class G, class F>
void for_each_segment_field(G& g, F&& f) {
    f("t0", g.t0);
    f("t1", g.t1);
    f("velocity", g.velocity);
    f("omega", g.omega);
    f("label", g.label);
    f("helix", g.helix);
    f("helix_angle_deg", g.helix_angle_deg);
    f("tip_speed", g.tip_speed);
    f("down", g.down);
}

// The fields of one body's drive: the start pose, the segments (a record of their own), the servo.
template <class D, class F>
void for_each_drive_field(D& d, F&& f) {
    f("origin0", d.origin0);
    f("theta0", d.theta0);
    f("segments", d.segments);
    f("servo.active", d.servo.active);
    f("servo.axis", d.servo.axis);
    f("servo.stress", d.servo.stress);
    f("servo.area", d.servo.area);
    f("servo.max_speed", d.servo.max_speed);
    f("servo.gain", d.servo.gain);
    f("servo.ramp_time", d.servo.ramp_time);
    f("servo.omega", d.servo.omega);
    f("servo.time", d.servo.time);
    f("servo.origin", d.servo.origin);
    f("servo.theta", d.servo.theta);
    f("servo.speed", d.servo.speed);
    f("servo.measured", d.servo.measured);
    f("servo.target", d.servo.target);
}

template <class S, class F>
void for_each_field(S& s, F&& f) {
    f("n", s.n);
    //---- particles
    for_each_particle_core_array(s, f);
    //---- rigid clumps
    f("clumps.nb", s.clumps.nb);
    f("clumps.id", s.clumps.id);
    f("clumps.shape", s.clumps.shape);
    f("clumps.material", s.clumps.material);
    f("clumps.member_start", s.clumps.member_start);
    f("clumps.member", s.clumps.member);
    f("clumps.ox", s.clumps.ox);
    f("clumps.oy", s.clumps.oy);
    f("clumps.oz", s.clumps.oz);
    f("clumps.mass", s.clumps.mass);
    f("clumps.inv_mass", s.clumps.inv_mass);
    f("clumps.i1", s.clumps.i1);
    f("clumps.i2", s.clumps.i2);
    f("clumps.i3", s.clumps.i3);
    f("clumps.x", s.clumps.x);
    f("clumps.y", s.clumps.y);
    f("clumps.z", s.clumps.z);
    f("clumps.vx", s.clumps.vx);
    f("clumps.vy", s.clumps.vy);
    f("clumps.vz", s.clumps.vz);
    f("clumps.qw", s.clumps.qw);
    f("clumps.qx", s.clumps.qx);
    f("clumps.qy", s.clumps.qy);
    f("clumps.qz", s.clumps.qz);
    f("clumps.lx", s.clumps.lx);
    f("clumps.ly", s.clumps.ly);
    f("clumps.lz", s.clumps.lz);
    f("clumps.wx", s.clumps.wx);
    f("clumps.wy", s.clumps.wy);
    f("clumps.wz", s.clumps.wz);
    f("clumps.fx", s.clumps.fx);
    f("clumps.fy", s.clumps.fy);
    f("clumps.fz", s.clumps.fz);
    f("clumps.tx", s.clumps.tx);
    f("clumps.ty", s.clumps.ty);
    f("clumps.tz", s.clumps.tz);
    //---- neighbour list and pair contact history
    f("nbr.start", s.nbr.start);
    f("nbr.j", s.nbr.j);
    f("nbr.hist", s.nbr.hist);
    f("nbr.touching", s.nbr.touching);
    f("nbr.result", s.nbr.result);
    f("nbr.rev_start", s.nbr.rev_start);
    f("nbr.rev_entry", s.nbr.rev_entry);
    f("nbr.start_old", s.nbr.start_old);
    f("nbr.j_old", s.nbr.j_old);
    f("nbr.hist_old", s.nbr.hist_old);
    f("nbr.row_count", s.nbr.row_count);
    f("nbr.capacity", s.nbr.capacity);
    f("nbr.x0", s.nbr.x0);
    f("nbr.y0", s.nbr.y0);
    f("nbr.z0", s.nbr.z0);
    f("nbr.builds", s.nbr.builds);
    //---- cell grid
    f("grid.cell", s.grid.cell);
    f("grid.origin", s.grid.origin);
    f("grid.nx", s.grid.nx);
    f("grid.ny", s.grid.ny);
    f("grid.nz", s.grid.nz);
    f("grid.cell_start", s.grid.cell_start);
    f("grid.cell_particles", s.grid.cell_particles);
    f("grid.particle_cell", s.grid.particle_cell);
    f("grid.max_cells", s.grid.max_cells);
    //---- walls
    f("n_walls", s.n_walls);
    for_each_particle_wall_array(s, f);
    //---- mesh contacts and bodies (poses and measurement accumulators)
    f("mesh.slots", s.mesh.slots);
    for_each_particle_mesh_array(s, f);
    f("bodies", s.bodies);
    f("drives", s.drives);
    //---- time
    f("time", s.time);
    f("step", s.step);
    //---- diagnostics and stage timings
    f("diag.failed", s.diag.failed);
    f("diag.failure", s.diag.failure);
    f("diag.fail_particle", s.diag.fail_particle);
    f("diag.fail_step", s.diag.fail_step);
    f("diag.max_overlap_ratio", s.diag.max_overlap_ratio);
    f("diag.peak_overlap_ratio", s.diag.peak_overlap_ratio);
    f("diag.peak_overlap_particle", s.diag.peak_overlap_particle);
    f("diag.peak_overlap_step", s.diag.peak_overlap_step);
    f("diag.peak_overlap_time", s.diag.peak_overlap_time);
    f("diag.peak_overlap_position", s.diag.peak_overlap_position);
    f("diag.peak_spin_speed", s.diag.peak_spin_speed);
    f("diag.peak_spin", s.diag.peak_spin);
    f("diag.peak_spin_particle", s.diag.peak_spin_particle);
    f("diag.peak_spin_step", s.diag.peak_spin_step);
    f("diag.peak_spin_time", s.diag.peak_spin_time);
    f("diag.peak_spin_position", s.diag.peak_spin_position);
    f("profile.neighbor", s.profile.neighbor);
    f("profile.pair_forces", s.profile.pair_forces);
    f("profile.wall_forces", s.profile.wall_forces);
    f("profile.mesh_forces", s.profile.mesh_forces);
    f("profile.gather", s.profile.gather);
    f("profile.integrate", s.profile.integrate);
    f("profile.checks", s.profile.checks);
    f("profile.kinematics", s.profile.kinematics);
    f("profile.total", s.profile.total);
}

}  // namespace rheo
