// preflight.cpp: see preflight.h.
#include "run/preflight.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "config/program_presets.h"
#include "core/error.h"
#include "run/program_plan.h"

namespace rheo {

namespace {

constexpr double kMaxBladeSpeed = 1.0;  // [m/s] tip and axial speed without checks.allow_fast_blade

// Height of the vessel wall above its floor (the rim), or infinity without a vessel.
double rim_height(const Config& c) {
    for (const WallConfig& w : c.walls)
        if (w.name == "vessel_wall") return w.z_max - c.vessel_floor_z;
    for (const MeshConfig& mc : c.meshes)
        if (mc.preset == "vessel") return mc.vessel_height;
    return INFINITY;
}

// A blade moving at tip speed `tip` on a helix of `angle` degrees: at most 1 m/s around and along
// its axis unless checks.allow_fast_blade.
void blade_speed(const Config& c, const std::string& tip_key, double tip, const std::string& angle_key,
                 double angle) {
    if (c.checks.allow_fast_blade) return;
    if (tip > kMaxBladeSpeed)
        throw InputError(fmt::format(
            "{}: {} = {} m/s: a blade tip speed must be at most {} m/s (the FT4 runs 10 to 100 mm/s, 0.01 "
            "to 0.1 m/s: is it in mm/s?); set checks.allow_fast_blade = true to allow it", c.source, tip_key,
            tip, kMaxBladeSpeed));
    const double axial = tip * std::tan(std::fabs(angle) * M_PI / 180.0);
    if (axial > kMaxBladeSpeed)
        throw InputError(fmt::format(
            "{}: {} = {} m/s with {} = {} deg moves the blade at {:.4g} m/s along its axis: at most {} m/s "
            "(an FT4 helix angle is a few degrees); set checks.allow_fast_blade = true to allow it", c.source,
            tip_key, tip, angle_key, angle, axial, kMaxBladeSpeed));
}

class ProgramCheck {
public:
    ProgramCheck(const Config& c, const CompiledCase& cc)
        : c_(c), p_(c.program), m_(cc.model), cc_(cc), rim_(rim_height(c)) {
        for (std::size_t b = 0; b < m_.meshes.size(); ++b)
            if (m_.meshes[b].name == "blade") blade_ = static_cast<int>(b);
    }

    Preflight run() {
        Preflight out;
        if (p_.steps.empty())
            fail("program.preset = \"custom\" has no [[program.step]] to run (a run from a bed, --from-bed, "
                 "drops the fill and settle steps): give at least one step");
        if (cc_.particles.size() + cc_.particles.clumps.size() == 0)
            fail(fmt::format("program.preset = \"{}\" runs on no particles: an FT4 program needs a bed "
                             "([particles.fill], or another particle source, or --from-bed)", p_.preset));
        for (const ProgramStepConfig& st : p_.steps) out.traverses += traverses_of(st);
        if (out.traverses > 0) check_blade(out.traverses);
        check_speeds();
        check_step_keys();
        check_heights();
        out.steps = count_steps();
        out.program = describe();
        return out;
    }

private:
    [[noreturn]] void fail(const std::string& what) const {
        throw InputError(fmt::format("{}: {}", c_.source, what));
    }

    // "program step 3 of 5 (traverse "test")": where a step's key is.
    std::string step_where(std::size_t k) const {
        const ProgramStepConfig& st = p_.steps[k];
        return fmt::format("program step {} of {} ({} \"{}\")", k + 1, p_.steps.size(), step_kind_name(st.kind),
                           st.label);
    }

    void check_blade(int traverses) const {
        if (blade_ < 0)
            fail(fmt::format("program.preset = \"{}\" moves the blade ({} traverse{}) but the case has no "
                             "blade (blade.preset = \"none\"): give [blade] preset = \"auto\", or a "
                             "[[meshes]] entry named \"blade\"", p_.preset, traverses, traverses == 1 ? "" : "s"));
        const double bore = c_.vessel_diameter, tip = 2 * m_.meshes[blade_].tip_radius;
        if (tip < bore) return;
        std::string given = "the [[meshes]] entry \"blade\"";
        for (const MeshConfig& mc : c_.meshes)
            if (mc.name == "blade")
                given = mc.blade_diameter > 0 ? fmt::format("blade.diameter = {} m", mc.blade_diameter)
                        : !mc.stl.empty()     ? fmt::format("blade.stl = \"{}\"", mc.stl)
                                              : fmt::format("blade.preset = \"{}\"", mc.preset);
        fail(fmt::format("{}: the blade's tip diameter {:.4g} mm is not inside the vessel bore of {:.4g} mm "
                         "(vessel.diameter): the blade must be narrower than the bore, e.g. blade.preset = "
                         "\"ft4-23.5mm\" in the 25 mm vessel and \"ft4-48mm\" in the 50 mm one (\"auto\" "
                         "picks them)", given, tip * 1e3, bore * 1e3));
    }

    void check_speeds() const {
        auto speed = [&](const std::string& tip_key, double tip, const std::string& angle_key, double a) {
            blade_speed(c_, tip_key, tip, angle_key, a);
        };
        speed("program.test_tip_speed", p_.test_tip_speed, "program.test_helix_angle_deg", p_.test_helix_angle_deg);
        speed("program.test_tip_speed", p_.test_tip_speed, "program.up_helix_angle_deg", p_.up_helix_angle_deg);
        speed("program.conditioning_tip_speed", p_.conditioning_tip_speed, "program.conditioning_helix_angle_deg",
              p_.conditioning_helix_angle_deg);
        for (std::size_t k = 0; k < p_.vfr_tip_speeds.size(); ++k)
            for (const auto& [key, a] : {std::pair{"program.test_helix_angle_deg", p_.test_helix_angle_deg},
                                         std::pair{"program.up_helix_angle_deg", p_.up_helix_angle_deg}})
                speed(fmt::format("program.vfr_tip_speeds[{}]", k), p_.vfr_tip_speeds[k], key, a);
        for (std::size_t k = 0; k < p_.steps.size(); ++k) {
            const ProgramStepConfig& st = p_.steps[k];
            if (!moves_blade(st.kind)) continue;
            const std::string w = step_where(k);
            speed(fmt::format("{}: tip_speed", w), st.tip_speed, "helix_angle_deg", st.helix_angle_deg);
            if (st.kind == ProgramStepKind::test && st.return_up)
                speed(fmt::format("{}: tip_speed", w), st.tip_speed, "program.up_helix_angle_deg",
                      p_.up_helix_angle_deg);
        }
    }

    // Keys of [[program.step]] that the step's kind does not use, or uses with a value that does
    // nothing.
    void check_step_keys() const {
        for (std::size_t k = 0; k < p_.steps.size(); ++k) {
            const ProgramStepConfig& st = p_.steps[k];
            const std::string w = step_where(k);
            if (st.kind == ProgramStepKind::pause && !(st.duration > 0))
                fail(fmt::format("{}: duration = {} s: a pause needs a duration > 0 (s)", w, st.duration));
            if (st.kind != ProgramStepKind::pause && st.duration != 0)
                fail(fmt::format("{}: duration = {} s: only a \"pause\" step has a duration", w, st.duration));
            if (st.kind != ProgramStepKind::test && !st.return_up)
                fail(fmt::format("{}: return_up = false: only a \"test\" step has a return traverse", w));
            if (!moves_blade(st.kind))
                for (const auto& [key, h] : {std::pair{"start_height", st.start_height},
                                             std::pair{"stop_height", st.stop_height}})
                    if (h >= 0)
                        fail(fmt::format("{}: {} = {} m: only condition, test and traverse steps have "
                                         "heights", w, key, h));
        }
    }

    // A fixed tip height (above the floor) must be within the vessel.
    void within_rim(const std::string& key, double h) const {
        if (h > rim_)
            fail(fmt::format("{} = {} m is above the vessel rim ({:.4g} m above the floor): tip heights are "
                             "measured from vessel.floor_z and must lie within the vessel", key, h, rim_));
    }

    void check_heights() const {
        const bool splits = std::any_of(p_.steps.begin(), p_.steps.end(),
                                        [](const auto& s) { return s.kind == ProgramStepKind::split; });
        if (!(p_.stop_height < rim_))
            fail(fmt::format("program.stop_height = {} m is not below the vessel rim ({:.4g} m above the floor): "
                             "a downward traverse would end above the vessel", p_.stop_height, rim_));
        if (!(p_.start_clearance < rim_))
            fail(fmt::format("program.start_clearance = {} m is not below the vessel rim ({:.4g} m above the "
                             "floor): every automatic start height (bed top + clearance) would be above the "
                             "vessel", p_.start_clearance, rim_));
        if (!(p_.row_spacing < rim_))
            fail(fmt::format("program.row_spacing = {} m is not below the vessel rim ({:.4g} m above the floor): "
                             "a traverse file would hold no row between its ends", p_.row_spacing, rim_));
        if (splits) {
            const double h = p_.split_height;
            if (!(h > 0))
                fail("the program splits the bed but program.split_height is 0 (no vessel preset volume): set "
                     "it (m)");
            if (!(h < rim_))
                fail(fmt::format("program.split_height = {} m is not below the vessel rim ({:.4g} m above the "
                                 "floor): the split would remove nothing", h, rim_));
        }
        bool after_split = false;
        for (std::size_t k = 0; k < p_.steps.size(); ++k) {
            const ProgramStepConfig& st = p_.steps[k];
            if (st.kind == ProgramStepKind::split) after_split = true;
            if (!moves_blade(st.kind)) continue;
            const std::string w = step_where(k);
            const bool own_start = st.start_height >= 0, own_stop = st.stop_height >= 0;
            if (own_start) within_rim(w + ": start_height", st.start_height);
            if (own_stop) within_rim(w + ": stop_height", st.stop_height);
            const bool down = st.kind != ProgramStepKind::traverse || st.down;
            if (!down) {
                if (own_start && own_stop && !(st.stop_height > st.start_height))
                    fail(fmt::format("{}: an upward traverse from start_height = {} m to stop_height = {} m "
                                     "does not go up: the stop height must be above the start height", w,
                                     st.start_height, st.stop_height));
                continue;
            }
            const double bottom = own_stop ? st.stop_height : p_.stop_height;
            const std::string bottom_key = own_stop ? "stop_height" : "program.stop_height";
            if (own_start && !(bottom < st.start_height))
                fail(fmt::format("{}: a downward traverse from start_height = {} m to {} = {} m does not go "
                                 "down: the stop height must be below the start height", w, st.start_height,
                                 bottom_key, bottom));
            if (after_split && !(bottom < p_.split_height))
                fail(fmt::format("{}: {} = {} m is not below program.split_height = {} m: after the split the "
                                 "bed ends at the split height, so the downward traverse would not enter it",
                                 w, bottom_key, bottom, p_.split_height));
        }
    }

    // An upper bound of the time steps of every phase (settling to settle_max_time, traverses over
    // their fixed heights or at most the rim plus the clearance, pauses); refused above
    // kMaxRunSteps per phase or in all.
    std::int64_t count_steps() const {
        double top = rim_;
        for (std::size_t i = 0; i < cc_.particles.size(); ++i)
            top = std::max(top, cc_.particles.position[i].z + cc_.particles.radius[i] - c_.vessel_floor_z);
        top += p_.start_clearance;
        const double dt = m_.dt;
        double total = 0;
        for (const ProgramLoop& l : program_loops(c_, dt, top, true)) {
            if (!(l.steps <= kMaxRunSteps)) {
                const ProgramStepConfig& st = p_.steps[l.step];
                const std::string what =
                    st.kind == ProgramStepKind::settle
                        ? fmt::format("{}: settling for up to particles.fill.settle_max_time = {} s", step_where(l.step),
                                      c_.fill.settle_max_time)
                    : st.kind == ProgramStepKind::pause
                        ? fmt::format("{}: a pause of {} s", step_where(l.step), st.duration)
                    : l.traverse
                        ? fmt::format("{}: a traverse of up to {:.4g} m at tip speed {} m/s ({:.4g} m/s along the axis)",
                                      step_where(l.step), l.distance, st.tip_speed, l.axial_speed)
                        : fmt::format("program.pause = {} s", p_.pause);
                fail(fmt::format("{} takes up to {:.4g} time steps of dt = {:.4g} s: at most {:.0e} per phase", what,
                                 l.steps, dt, kMaxRunSteps));
            }
            total += l.steps;
        }
        if (!(total <= kMaxRunSteps))
            fail(fmt::format("program.preset = \"{}\" takes up to {:.4g} time steps of dt = {:.4g} s: at most "
                             "{:.0e}", p_.preset, total, dt, kMaxRunSteps));
        return static_cast<std::int64_t>(total);
    }

    // "26 program steps: 1 fill, 1 settle, 12 condition, 1 split, 11 test" (program steps, not time steps).
    std::string describe() const {
        std::vector<std::pair<ProgramStepKind, int>> counts;
        for (const ProgramStepConfig& st : p_.steps) {
            auto it = std::find_if(counts.begin(), counts.end(), [&](const auto& e) { return e.first == st.kind; });
            if (it == counts.end()) counts.emplace_back(st.kind, 1);
            else ++it->second;
        }
        std::string s = fmt::format("{} program step{}:", p_.steps.size(), p_.steps.size() == 1 ? "" : "s");
        for (std::size_t i = 0; i < counts.size(); ++i)
            s += fmt::format("{} {} {}", i ? "," : "", counts[i].second, step_kind_name(counts[i].first));
        return s;
    }

    const Config& c_;
    const ProgramConfig& p_;
    const Model& m_;
    const CompiledCase& cc_;
    double rim_;
    int blade_ = -1;
};

// [[meshes.motion]] helix segments move a body like a blade.
void check_mesh_helices(const Config& c) {
    for (const MeshConfig& mc : c.meshes)
        for (std::size_t j = 0; j < mc.motion.size(); ++j) {
            const MotionSegmentConfig& g = mc.motion[j];
            if (g.kind != MotionKind::helix) continue;
            const std::string where = fmt::format("meshes \"{}\" motion segment {}: ", mc.name, j + 1);
            blade_speed(c, where + "tip_speed", g.tip_speed, "helix_angle_deg", g.helix_angle_deg);
        }
}

}  // namespace

Preflight preflight(const Config& c, const CompiledCase& cc) {
    if (c.fill.enabled && c.fill.settle_min_time > c.fill.settle_max_time)
        throw InputError(fmt::format(
            "{}: particles.fill.settle_min_time = {} s is above particles.fill.settle_max_time = {} s: the "
            "shortest settling time must not exceed the longest", c.source, c.fill.settle_min_time,
            c.fill.settle_max_time));
    check_mesh_helices(c);
    if (c.program.preset == "none") {
        if (cc.model.steps <= 0)
            throw InputError(fmt::format("{}: nothing to run: set run.duration (s) or run.steps", c.source));
        Preflight out;
        out.steps = cc.model.steps;
        return out;
    }
    return ProgramCheck(c, cc).run();
}

}  // namespace rheo
