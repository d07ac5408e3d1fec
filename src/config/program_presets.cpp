// program_presets.cpp: see program_presets.h.
#include "config/program_presets.h"

#include <algorithm>

namespace rheo {

const char* step_kind_name(ProgramStepKind k) {
    switch (k) {
        case ProgramStepKind::fill: return "fill";
        case ProgramStepKind::settle: return "settle";
        case ProgramStepKind::condition: return "condition";
        case ProgramStepKind::split: return "split";
        case ProgramStepKind::test: return "test";
        case ProgramStepKind::traverse: return "traverse";
        case ProgramStepKind::pause: return "pause";
        case ProgramStepKind::compress: return "compress";
        case ProgramStepKind::consolidate: return "consolidate";
        case ProgramStepKind::shear: return "shear";
        case ProgramStepKind::wall_shear: return "wall-shear";
    }
    return "?";
}

namespace {

ProgramStepConfig step(ProgramStepKind kind, const char* label) {
    ProgramStepConfig s;
    s.kind = kind;
    s.label = label;
    return s;
}

ProgramStepConfig test(const ProgramConfig& p, int number, double tip_speed) {
    ProgramStepConfig s = step(ProgramStepKind::test, "test");
    s.test_number = number;
    s.tip_speed = tip_speed;
    s.helix_angle_deg = p.test_helix_angle_deg;
    return s;
}

void conditioning(const ProgramConfig& p, std::vector<ProgramStepConfig>& out) {
    for (int c = 0; c < p.conditioning_cycles; ++c) {
        ProgramStepConfig s = step(ProgramStepKind::condition, "conditioning");
        s.tip_speed = p.conditioning_tip_speed;
        s.helix_angle_deg = p.conditioning_helix_angle_deg;
        out.push_back(s);
    }
}

ProgramStepConfig module_step(ProgramStepKind kind, const char* label, double stress) {
    ProgramStepConfig s = step(kind, label);
    s.stress = stress;
    return s;
}

// The FT4 modules (docs/ft4.md section 12): conditioning, then (shear cell, wall friction)
// consolidation with the piston and the split, or (compressibility) the split, then the steps.
void module_program(const ProgramConfig& p, std::vector<ProgramStepConfig>& out) {
    conditioning(p, out);
    if (p.preset == "compressibility") {
        out.push_back(step(ProgramStepKind::split, "split"));
        for (double sigma : p.compressibility.stresses)
            out.push_back(module_step(ProgramStepKind::compress, "compress", sigma));
    } else if (p.preset == "shear-cell") {
        if (p.shear_cell.consolidate)
            out.push_back(module_step(ProgramStepKind::consolidate, "consolidate", p.shear_cell.pre_shear_stress));
        out.push_back(step(ProgramStepKind::split, "split"));
        out.push_back(module_step(ProgramStepKind::shear, "pre-shear", 0.0));
        for (double sigma : p.shear_cell.stresses) out.push_back(module_step(ProgramStepKind::shear, "shear", sigma));
    } else {  // wall-friction
        if (p.wall_friction.consolidate) {
            double top = 0;
            for (double sigma : p.wall_friction.stresses) top = std::max(top, sigma);
            out.push_back(module_step(ProgramStepKind::consolidate, "consolidate", top));
        }
        out.push_back(step(ProgramStepKind::split, "split"));
        for (double sigma : p.wall_friction.stresses)
            out.push_back(module_step(ProgramStepKind::wall_shear, "wall-shear", sigma));
    }
}

}  // namespace

void expand_program(ProgramConfig& p, bool with_fill) {
    if (p.preset == "none" || p.preset == "custom") {
        if (!with_fill) {
            std::vector<ProgramStepConfig> kept;
            for (const auto& s : p.steps)
                if (s.kind != ProgramStepKind::fill && s.kind != ProgramStepKind::settle) kept.push_back(s);
            p.steps = kept;
        }
        return;
    }
    std::vector<ProgramStepConfig>& out = p.steps;
    out.clear();
    if (with_fill) {
        out.push_back(step(ProgramStepKind::fill, "fill"));
        out.push_back(step(ProgramStepKind::settle, "settle"));
    }
    if (p.preset == "paper") {
        // The paper measures the downward traverse only (its section 2.5).
        ProgramStepConfig t = test(p, 1, p.test_tip_speed);
        t.return_up = false;
        out.push_back(t);
        return;
    }
    if (p.preset == "compressibility" || p.preset == "shear-cell" || p.preset == "wall-friction") {
        module_program(p, out);
        return;
    }
    conditioning(p, out);
    out.push_back(step(ProgramStepKind::split, "split"));
    if (p.preset == "stability-variable-flow-rate") {
        int number = 1;
        for (int t = 0; t < p.stability_tests; ++t) {
            conditioning(p, out);
            out.push_back(test(p, number++, p.test_tip_speed));
        }
        for (double v : p.vfr_tip_speeds) {
            conditioning(p, out);
            out.push_back(test(p, number++, v));
        }
    } else {  // specific-energy
        for (int t = 0; t < p.se_tests; ++t) {
            conditioning(p, out);
            out.push_back(test(p, t + 1, p.test_tip_speed));
        }
    }
}

}  // namespace rheo
