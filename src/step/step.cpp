// step.cpp: the pipeline. Each stage is timed into s.profile.
#include "step/step.h"

#include <chrono>

#include "collide/neighbor_list.h"
#include "collide/spatial_sort.h"
#include "dynamics/contact_forces.h"
#include "dynamics/integrate.h"
#include "dynamics/mesh_forces.h"
#include "dynamics/rigid_body.h"

namespace rheo {

namespace {

class StageTimer {
public:
    explicit StageTimer(double& slot) : slot_(slot), t0_(std::chrono::steady_clock::now()) {}
    ~StageTimer() {
        slot_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
    }

private:
    double& slot_;
    std::chrono::steady_clock::time_point t0_;
};

}  // namespace

namespace {
void compute_forces_impl(const Model& m, State& s, bool accumulate);
}

void compute_forces(const Model& m, State& s) { compute_forces_impl(m, s, false); }

namespace {
void compute_forces_impl(const Model& m, State& s, bool accumulate) {
    {
        StageTimer t(s.profile.neighbor);
        if (spatial_sort_due(m, s)) {
            spatial_sort(m, s);
            build_neighbor_list(m, s);
        } else if (neighbor_list_stale(m, s)) {
            build_neighbor_list(m, s);
        }
    }
    {
        StageTimer t(s.profile.pair_forces);
        compute_pair_forces(m, s);
    }
    {
        StageTimer t(s.profile.wall_forces);
        compute_wall_forces(m, s);
    }
    {
        StageTimer t(s.profile.mesh_forces);
        compute_mesh_forces(m, s);
        sum_body_loads(m, s, accumulate);
    }
    {
        StageTimer t(s.profile.gather);
        gather_forces(m, s);
        if (s.clumps.nb > 0) reduce_clump_loads(m, s);
    }
}
}  // namespace

void step(const Model& m, State& s) {
    StageTimer total(s.profile.total);
    {
        StageTimer t(s.profile.integrate);
        integrate_first_half(m, s);       // kick + drift with last step's forces
    }
    {
        StageTimer t(s.profile.kinematics);
        update_kinematics(m, s, s.time + m.dt);  // mesh bodies at the new time
    }
    // Forces at the new positions and time. The body loads' power is integrated with the time
    // of the new state, so the step's segment is the one containing t_{n+1}.
    s.time += m.dt;
    compute_forces_impl(m, s, true);      // neighbour list, pair, wall, mesh, gather
    {
        StageTimer t(s.profile.integrate);
        integrate_second_half(m, s);      // kick with the new forces
    }
    ++s.step;
    {
        StageTimer t(s.profile.checks);
        check_state(m, s);
    }
}

}  // namespace rheo
