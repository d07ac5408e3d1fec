// program_plan.cpp: see program_plan.h.
#include "run/program_plan.h"

#include <algorithm>
#include <cmath>

namespace rheo {

bool moves_blade(ProgramStepKind k) {
    return k == ProgramStepKind::condition || k == ProgramStepKind::test || k == ProgramStepKind::traverse;
}

int traverses_of(const ProgramStepConfig& st) {
    switch (st.kind) {
        case ProgramStepKind::condition: return 2;
        case ProgramStepKind::test: return st.return_up ? 2 : 1;
        case ProgramStepKind::traverse: return 1;
        default: return 0;
    }
}

bool is_module_step(ProgramStepKind k) {
    return k == ProgramStepKind::compress || k == ProgramStepKind::consolidate || k == ProgramStepKind::shear ||
           k == ProgramStepKind::wall_shear;
}

std::vector<ModuleLoop> module_loops(const ProgramConfig& p, const ProgramStepConfig& st) {
    std::vector<ModuleLoop> out;
    const double deg = M_PI / 180.0;
    // The shear cell's initial pre-shear (stress 0) first buries the head: at bury_speed from the
    // placing clearance to bury_depth below the bed top at most (run/module_steps.cpp).
    if (st.kind == ProgramStepKind::shear && !(st.stress > 0) && p.shear_cell.bury)
        out.push_back({"bury", (p.servo.clearance + p.shear_cell.bury_depth) / p.shear_cell.bury_speed, true});
    out.push_back({"hold", p.hold.max_hold, true});  // every module step first loads its head
    if (st.kind == ProgramStepKind::shear) {
        const ShearCellConfig& k = p.shear_cell;
        out.push_back({"pre-shear", k.max_angle_deg * deg / k.rotation_speed, true});
        if (st.stress > 0) {
            out.push_back({"relax", k.relax_time, false});
            out.push_back({"shear", k.max_failure_angle_deg * deg / k.rotation_speed, true});
        }
    }
    if (st.kind == ProgramStepKind::wall_shear)
        out.push_back({"wall-shear", p.wall_friction.slide_angle_deg * deg / p.wall_friction.rotation_speed, false});
    return out;
}

std::vector<ProgramLoop> program_loops(const Config& c, double dt, double top, bool upper_bound) {
    const ProgramConfig& p = c.program;
    std::vector<ProgramLoop> out;
    for (std::size_t k = 0; k < p.steps.size(); ++k) {
        const ProgramStepConfig& st = p.steps[k];
        int loop = 0;
        auto add = [&](double steps) {
            ProgramLoop l;
            l.step = k;
            l.loop = loop++;
            l.steps = steps;
            out.push_back(l);
            return &out.back();
        };
        if (st.kind == ProgramStepKind::settle) add(std::ceil(c.fill.settle_max_time / dt) + 100)->bound = true;
        if (st.kind == ProgramStepKind::pause) add(std::round(st.duration / dt));
        if (is_module_step(st.kind)) {
            for (const ModuleLoop& ml : module_loops(p, st)) add(std::max(1.0, std::round(ml.time / dt)))->bound = ml.bound;
            continue;
        }
        if (!moves_blade(st.kind)) continue;
        // The heights as the runner takes them (run/program_run.cpp cycle, single_traverse): a
        // cycle runs between the step's start (or the bed's) and its stop (or program.stop_height);
        // a single upward traverse without a start height starts where the blade is, taken as the
        // stop height of the program.
        const double h0 = st.start_height >= 0 ? st.start_height : (st.down || st.kind != ProgramStepKind::traverse)
                                                                        ? top : p.stop_height;
        const double h1 = st.stop_height >= 0 ? st.stop_height
                          : (st.down || st.kind != ProgramStepKind::traverse) ? p.stop_height : top;
        const double dist = upper_bound && !(st.start_height >= 0 && st.stop_height >= 0)
                                ? std::max({top, h0, h1}) : std::fabs(h1 - h0);
        for (int t = 0; t < traverses_of(st); ++t) {
            // A test's way back up runs at program.up_helix_angle_deg.
            const double angle = st.kind == ProgramStepKind::test && t == 1 ? p.up_helix_angle_deg : st.helix_angle_deg;
            const double v_ax = st.tip_speed * std::tan(std::fabs(angle) * M_PI / 180.0);
            ProgramLoop* l = add(std::max(1.0, std::round(dist / v_ax / dt)));
            l->traverse = true;
            l->distance = dist;
            l->axial_speed = v_ax;
            if (p.pause > 0) add(std::round(p.pause / dt));
        }
    }
    return out;
}

}  // namespace rheo
