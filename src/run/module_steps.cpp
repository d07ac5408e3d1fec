// module_steps.cpp: see module_steps.h.
#include "run/module_steps.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>
#include <string_view>

#include <fmt/format.h>

#include "core/error.h"
#include "dynamics/mesh_forces.h"
#include "ft4/compressibility.h"
#include "ft4/compressibility_output.h"
#include "ft4/module_trace.h"
#include "ft4/shear_cell_output.h"
#include "ft4/wall_friction.h"
#include "ft4/wall_friction_output.h"
#include "ft4/yield_locus.h"
#include "config/program_presets.h"
#include "run/program_plan.h"

namespace rheo {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

constexpr double kDeg = M_PI / 180.0;
// The phases of the traces (module_trace.h `phase`), by index.
constexpr const char* kPhases[] = {"load", "pre-shear", "relax", "shear", "wall-shear", "bury"};
enum Phase { kLoad, kPreShear, kRelax, kShear, kWallShear, kBury };

}  // namespace

ModuleSteps::ModuleSteps(const Config& c, const Model& m, double floor_z, double park_z)
    : cfg_(c), p_(c.program), m_(m), floor_z_(floor_z), park_z_(park_z) {
    for (std::size_t b = 0; b < m.meshes.size(); ++b) {
        const std::string& n = m.meshes[b].name;
        const int i = static_cast<int>(b);
        if (n == "blade") blade_ = i;
        if (n == "piston") piston_ = i;
        if (n == "shear_head") shear_head_ = i;
        if (n == "wall_head") wall_head_ = i;
    }
    sample_every_ = std::max<std::int64_t>(1, std::llround(p_.servo.sample_interval / m.dt));
}

bool ModuleSteps::is_head(int b) const { return b >= 0 && (b == piston_ || b == shear_head_ || b == wall_head_); }

int ModuleSteps::head_of(const ProgramStepConfig& st) const {
    const int h = st.kind == ProgramStepKind::shear        ? shear_head_
                  : st.kind == ProgramStepKind::wall_shear ? wall_head_
                                                           : piston_;
    if (h < 0)
        throw InputError(fmt::format("{}: program step \"{}\" ({}) needs a head the case does not have", cfg_.source,
                                     st.label, step_kind_name(st.kind)));
    return h;
}

double ModuleSteps::head_radius(int head) const { return m_.meshes[head].tip_radius; }

void ModuleSteps::park_others(State& s, int head) const {
    for (int b : {blade_, piston_, shear_head_, wall_head_})
        if (b >= 0 && b != head) s.drives[b] = held(park_z_, s.bodies[b].theta);
}

// The servo's target moves to `stress`: up by its ramp from the target now, down at once.
void ModuleSteps::set_stress(State& s, int head, double stress) const {
    ServoDrive& sv = s.drives[head].servo;
    const double now = sv.target;
    sv.stress = stress;
    sv.time = sv.ramp_time > 0 && now < stress ? sv.ramp_time * std::max(0.0, now) / stress : sv.ramp_time;
}

// The head pressing the bed at `stress`, turning at `omega`: placed above the bed (the other
// bodies parked) if it is not engaged yet.
void ModuleSteps::engage(ModuleHost& host, int head, double stress, double omega, bool in_place) {
    State& s = host.state();
    ServoDrive& cur = s.drives[head].servo;
    if (cur.active) {
        set_stress(s, head, stress);
        cur.omega = omega;
        return;
    }
    park_others(s, head);
    const double theta = s.bodies[head].theta;
    const double r = head_radius(head);
    if (!in_place) bury_ = Bury{host.bed_top(), 0.0, 0.0, 0.0, false, false};
    Motion mo;
    ServoDrive& sv = mo.servo;
    sv.active = true;
    sv.axis = m_.meshes[head].axis;
    sv.stress = stress;
    sv.area = M_PI * r * r;
    sv.max_speed = p_.servo.max_speed;
    sv.gain = p_.servo.gain;
    sv.ramp_time = p_.servo.ramp_time;
    sv.omega = omega;
    sv.origin = {0, 0, floor_z_ + host.bed_top() + p_.servo.clearance};
    if (in_place) {
        // After the bury: from where the head is, the target's ramp started at the stress it
        // already feels (so that the servo does not back off to the ramp's start).
        sv.origin = s.bodies[head].origin;
        const double now = dot(s.bodies[head].force, sv.axis) / sv.area;
        sv.time = sv.ramp_time > 0 ? sv.ramp_time * std::clamp(now / stress, 0.0, 1.0) : 0.0;
    }
    sv.theta = theta;
    mo.origin0 = sv.origin;
    mo.theta0 = theta;
    s.drives[head] = mo;
    update_kinematics(m_, s, s.time);
}

// The largest particle radius [m].
static double max_radius(const State& s) {
    double r = 0;
    for (int i = 0; i < s.n; ++i) r = std::max(r, s.radius[i]);
    return r;
}

// The bury: the head placed with its face program.servo.clearance above the bed top (the other
// bodies parked) and driven down along -axis at bury_speed for (clearance + bury_depth) /
// bury_speed, i.e. until its vane tips are bury_depth below the bed top; the loop's test ends it
// earlier when the normal stress reaches bury_max_stress.
void ModuleSteps::start_bury(ModuleHost& host, int head) {
    State& s = host.state();
    const ShearCellConfig& k = p_.shear_cell;
    park_others(s, head);
    const double top = host.bed_top();
    bury_ = Bury{top, 0.0, 0.0, 0.0, false, false};
    loop_.target_height = std::max(0.0, top - k.bury_depth);
    if (top - k.bury_depth < 2 * max_radius(s))
        host.warn(fmt::format("bury: the vane tips would end {:.3g} mm above the floor (bed top {:.3g} mm, "
                              "program.shear_cell.bury_depth = {:.3g} mm), within one particle diameter: the bed "
                              "is too shallow for this head and the shear plane meets the floor",
                              (top - k.bury_depth) * 1e3, top * 1e3, k.bury_depth * 1e3));
    Motion mo = held(floor_z_ + top + p_.servo.clearance, s.bodies[head].theta);
    MotionSegment g;
    g.t0 = s.time;
    g.t1 = s.time + (p_.servo.clearance + k.bury_depth) / k.bury_speed;
    g.velocity = -k.bury_speed * m_.meshes[head].axis;
    g.omega = k.bury_rotation_speed;
    g.label = "bury";
    mo.segments.assign(1, g);
    s.drives[head] = mo;
    update_kinematics(m_, s, s.time);
}

template <class Test>
bool ModuleSteps::run_loop(ModuleHost& host, int head, int phase, int point, std::int64_t steps, bool bound,
                           bool trace, const std::function<void()>& start, Test test) {
    bool resumed = false;
    const std::int64_t k0 = host.enter_loop(resumed);
    if (k0 < 0) return false;  // finished before the checkpoint
    State& s = host.state();
    if (resumed) {
        if (!resume_loop_)
            throw InputError(fmt::format("{}: the checkpoint has no record of the module loop it was taken in",
                                         cfg_.source));
        resume_loop_ = false;
    } else {
        loop_ = Loop{};
        loop_.t_start = s.time;
        loop_.theta_start = s.bodies[head].theta;
        start();
    }
    const double radius = head_radius(head), area = M_PI * radius * radius;
    const Vec3 axis = m_.meshes[head].axis;
    Segment seg;
    seg.first = k0;
    seg.count = std::max<std::int64_t>(1, steps);
    seg.label = kPhases[phase];
    if (bound) seg.eta_bound = [] { return true; };
    seg.after_step = [&, radius, area, axis](std::int64_t done) {
        const MeshBodyState& b = s.bodies[head];
        loop_.acc_stress += dot(b.force, axis) / area;
        loop_.acc_torque += -dot(b.torque, axis);  // resisting a rotation about +axis
        ++loop_.acc_n;
        if (done % sample_every_ != 0) return true;
        Sample x;
        x.time = s.time;
        x.height = b.origin.z - floor_z_;
        x.stress = loop_.acc_stress / loop_.acc_n;
        x.tau = shear_stress_of_torque(loop_.acc_torque / loop_.acc_n, radius);
        x.angle = b.theta;
        loop_.acc_n = 0;
        loop_.acc_stress = loop_.acc_torque = 0;
        loop_.samples.push_back(x);
        if (trace) trace_.push_back({x.time + host.time_offset(), phase, point, x});
        if (test(loop_)) {
            loop_.ended = true;
            return false;
        }
        return true;
    };
    const double n = static_cast<double>(seg.count);
    seg.fraction = [n](std::int64_t done) { return static_cast<double>(done) / n; };
    in_loop_ = true;
    host.advance(seg);
    in_loop_ = false;
    return true;
}

// The bed height is steady: the hold is past min_hold and the ramp, |dh/dt| over the window is
// below steady_rate, and the window's mean stress is within stress_tolerance of the target.
bool ModuleSteps::hold_steady(const Loop& l, double target) const {
    const HoldConfig& h = p_.hold;
    const Sample& last = l.samples.back();
    const double elapsed = last.time - l.t_start;
    if (elapsed < h.min_hold || elapsed < p_.servo.ramp_time) return false;
    const std::size_t nw = static_cast<std::size_t>(
        std::max<long long>(1, std::llround(h.steady_window / (sample_every_ * m_.dt))));
    if (l.samples.size() <= nw) return false;
    const Sample& a = l.samples[l.samples.size() - 1 - nw];
    const double rate = std::fabs(last.height - a.height) / (last.time - a.time);
    double sum = 0;
    for (std::size_t i = l.samples.size() - nw; i < l.samples.size(); ++i) sum += l.samples[i].stress;
    const double mean = sum / static_cast<double>(nw);
    return rate < h.steady_rate && std::fabs(mean - target) <= h.stress_tolerance * target;
}

// Mean tau of the samples within `window` [rad] of rotation before the last one, and of the
// window's first and second halves (by sample count).
double ModuleSteps::window_mean(const Loop& l, double window, double* first_half, double* second_half) const {
    const double end = l.samples.back().angle;
    std::size_t i0 = l.samples.size() - 1;
    while (i0 > 0 && end - l.samples[i0 - 1].angle <= window + 1e-12) --i0;
    const std::size_t n = l.samples.size() - i0;
    double sum = 0, s1 = 0, s2 = 0;
    for (std::size_t i = i0; i < l.samples.size(); ++i) {
        sum += l.samples[i].tau;
        ((i - i0) < n / 2 ? s1 : s2) += l.samples[i].tau;
    }
    if (first_half) *first_half = n / 2 ? s1 / static_cast<double>(n / 2) : 0.0;
    if (second_half) *second_half = s2 / static_cast<double>(n - n / 2);
    return sum / static_cast<double>(n);
}

void ModuleSteps::run_step(ModuleHost& host, const ProgramStepConfig& st, int step_no) {
    const int head = head_of(st);
    const std::vector<ModuleLoop> loops = module_loops(p_, st);
    // The shear cell's initial pre-shear starts with the bury (module_loops); the other loops
    // are counted after it.
    const bool bury = !loops.empty() && std::string_view(loops[0].label) == "bury";
    const std::size_t first = bury ? 1 : 0;
    auto count = [&](std::size_t k) {
        return static_cast<std::int64_t>(std::llround(loops[k + first].time / m_.dt));
    };
    State& s = host.state();
    const double pre = p_.shear_cell.pre_shear_stress;
    const double load = st.kind == ProgramStepKind::shear ? pre : st.stress;
    const bool traced = st.kind == ProgramStepKind::shear || st.kind == ProgramStepKind::wall_shear;
    const double kpa = st.stress * 1e-3;
    // The point this step measures (1-based among the steps of its kind with a stress; 0: the
    // initial pre-shear): the `step` of the traces and of pre_shear_runs / failure_runs.
    int point = 0;
    if (st.stress > 0)
        for (int k = 0; k < step_no && k < static_cast<int>(p_.steps.size()); ++k)
            point += p_.steps[k].kind == st.kind && p_.steps[k].stress > 0;

    if (bury) {
        const bool ran = run_loop(
            host, head, kBury, point, std::llround(loops[0].time / m_.dt), true, true, [&] { start_bury(host, head); },
            [&](Loop& l) {
                return l.samples.back().height <= l.target_height ||
                       l.samples.back().stress >= p_.shear_cell.bury_max_stress;
            });
        if (ran) {
            // Held where it stopped; the hold below starts the servo from here.
            s.drives[head] = held(s.bodies[head].origin.z, s.bodies[head].theta);
            update_kinematics(m_, s, s.time);
            bury_.tip_height = s.bodies[head].origin.z - floor_z_;
            bury_.stress = loop_.samples.empty() ? 0.0 : loop_.samples.back().stress;
            bury_.time = s.time - loop_.t_start;
            bury_.ran = true;
            bury_.by_stress = loop_.ended && !loop_.samples.empty() &&
                              !(loop_.samples.back().height <= loop_.target_height);
            host.announce(fmt::format("bury: vane tips {:.3f} mm ({:.3f} mm below the bed top {:.3f} mm) at {:.3g} kPa",
                                      bury_.tip_height * 1e3, (bury_.bed_top - bury_.tip_height) * 1e3,
                                      bury_.bed_top * 1e3, bury_.stress * 1e-3));
        }
    }
    // The head loaded to its stress, not rotating, until the bed height is steady.
    const bool loaded = run_loop(host, head, kLoad, point, count(0), true, traced,
                                 [&] { engage(host, head, load, 0.0, bury); },
                                 [&](Loop& l) { return hold_steady(l, load); });
    if (loaded) {
        Hold h;
        h.stress = load;
        h.height = s.bodies[head].origin.z - floor_z_;
        h.time = s.time - loop_.t_start;
        h.steady = loop_.ended;
        if (st.kind == ProgramStepKind::compress) compressions_.push_back(h);
        if (st.kind == ProgramStepKind::consolidate) consolidations_.push_back(h);
        if (!h.steady)
            host.warn(fmt::format("program step {} ({} at {:g} kPa): the bed height was not steady after "
                                  "program.hold.max_hold = {} s (|dh/dt| or the stress outside program.hold's "
                                  "limits); the height {:.4g} mm is recorded with steady = false",
                                  step_no, st.label, load * 1e-3, p_.hold.max_hold, h.height * 1e3));
        if (st.kind == ProgramStepKind::consolidate) {  // the piston leaves the bed for the split
            s.drives[head] = held(park_z_, s.bodies[head].theta);
            update_kinematics(m_, s, s.time);
        }
    }
    if (st.kind == ProgramStepKind::compress || st.kind == ProgramStepKind::consolidate) return;

    if (st.kind == ProgramStepKind::wall_shear) {
        const WallFrictionConfig& k = p_.wall_friction;
        const double from = k.average_from_deg * kDeg;
        const bool ran = run_loop(host, head, kWallShear, point, count(1), false, true,
                                  [&] { s.drives[head].servo.omega = k.rotation_speed; },
                                  [](Loop&) { return false; });
        if (!ran) return;
        WallPoint w;
        w.step = point;
        w.stress = st.stress;
        double sum = 0;
        for (const Sample& x : loop_.samples)
            if (x.angle - loop_.theta_start >= from - 1e-12) {
                sum += x.tau;
                ++w.samples;
            }
        if (w.samples == 0 && !loop_.samples.empty()) {
            sum = loop_.samples.back().tau;
            w.samples = 1;
            host.warn(fmt::format("program step {} (wall-shear at {:g} kPa): no sample after "
                                  "program.wall_friction.average_from_deg = {} deg; tau_w is the last sample's",
                                  step_no, kpa, k.average_from_deg));
        }
        w.tau = w.samples ? sum / w.samples : 0.0;
        walls_.push_back(w);
        s.drives[head].servo.omega = 0.0;
        return;
    }

    // The shear cell: pre-shear at the pre-shear stress until tau is steady.
    const ShearCellConfig& k = p_.shear_cell;
    const double window = k.steady_window_deg * kDeg, min_angle = k.min_angle_deg * kDeg;
    const bool pre_ran = run_loop(
        host, head, kPreShear, point, count(1), true, true, [&] { s.drives[head].servo.omega = k.rotation_speed; },
        [&](Loop& l) {
            const double angle = l.samples.back().angle - l.theta_start;
            if (angle < min_angle || angle < window || l.samples.size() < 4) return false;
            double a = 0, b = 0;
            const double mean = window_mean(l, window, &a, &b);
            return std::fabs(b - a) <= k.steady_tolerance * std::fabs(mean);
        });
    if (pre_ran) {
        PreShear ps;
        ps.step = point;
        ps.stress = pre;
        ps.steady = loop_.ended;
        ps.angle = s.bodies[head].theta - loop_.theta_start;
        ps.tau = loop_.samples.empty() ? 0.0 : window_mean(loop_, window, nullptr, nullptr);
        ps.height = s.bodies[head].origin.z - floor_z_;
        ps.bed_top = host.bed_top();
        pre_shears_.push_back(ps);
        if (!ps.steady)
            host.warn(fmt::format("program step {} (pre-shear at {:g} kPa): tau did not reach a plateau within "
                                  "program.shear_cell.max_angle_deg = {} deg; the mean of the last {} deg, {:.4g} kPa, "
                                  "is used", step_no, pre * 1e-3, k.max_angle_deg, k.steady_window_deg, ps.tau * 1e-3));
    }
    if (!(st.stress > 0)) {  // the initial pre-shear alone
        if (pre_ran) s.drives[head].servo.omega = 0.0;
        return;
    }
    // Rotation stopped, the stress down to sigma_i, held relax_time.
    run_loop(host, head, kRelax, point, count(2), false, true,
             [&] {
                 s.drives[head].servo.omega = 0.0;
                 set_stress(s, head, st.stress);
             },
             [](Loop&) { return false; });
    // Sheared to incipient failure.
    const double fwin = k.failure_window_deg * kDeg;
    const bool sheared = run_loop(
        host, head, kShear, point, count(3), true, true, [&] { s.drives[head].servo.omega = k.rotation_speed; },
        [&](Loop& l) {
            const double angle = l.samples.back().angle - l.theta_start;
            if (angle < fwin) return false;
            const double smooth = window_mean(l, fwin, nullptr, nullptr);
            l.run_max = std::max(l.run_max, smooth);
            return smooth < (1.0 - k.failure_drop) * l.run_max;
        });
    if (!sheared) return;
    Failure f;
    f.step = point;
    f.stress = st.stress;
    f.failed = loop_.ended;
    f.angle = s.bodies[head].theta - loop_.theta_start;
    f.tau = loop_.run_max;
    if (f.tau == 0 && !loop_.samples.empty()) f.tau = window_mean(loop_, fwin, nullptr, nullptr);
    f.tau_pre = pre_shears_.empty() ? 0.0 : pre_shears_.back().tau;
    f.height = s.bodies[head].origin.z - floor_z_;
    f.bed_top = host.bed_top();
    failures_.push_back(f);
    if (!f.failed)
        host.warn(fmt::format("program step {} (shear at {:g} kPa): no incipient failure (tau {:g} below its maximum) "
                              "within program.shear_cell.max_failure_angle_deg = {} deg; the maximum, {:.4g} kPa, is "
                              "the failure point", step_no, kpa, k.failure_drop, k.max_failure_angle_deg,
                              f.tau * 1e-3));
    s.drives[head].servo.omega = 0.0;
}

std::string ModuleSteps::progress_note(const State& s) const {
    for (int b : {piston_, shear_head_, wall_head_}) {
        if (b < 0 || !s.drives[b].servo.active) continue;
        const ServoDrive& sv = s.drives[b].servo;
        return fmt::format("{} {:.2f} mm {:.2f}/{:.2f} kPa", m_.meshes[b].name,
                           (s.bodies[b].origin.z - floor_z_) * 1e3, sv.measured * 1e-3, sv.target * 1e-3);
    }
    return "";
}

// ---- checkpoints: the results so far and the open loop, as flat number lists.
void ModuleSteps::save(ByteWriter& w) const {
    auto samples = [](const std::vector<Sample>& v) {
        std::vector<double> out;
        for (const Sample& x : v) out.insert(out.end(), {x.time, x.height, x.stress, x.tau, x.angle});
        return out;
    };
    std::vector<double> holds;
    for (const auto* list : {&compressions_, &consolidations_}) {
        holds.push_back(static_cast<double>(list->size()));
        for (const Hold& h : *list) holds.insert(holds.end(), {h.stress, h.height, h.time, h.steady ? 1.0 : 0.0});
    }
    w("module.holds", holds);
    std::vector<double> v;
    for (const PreShear& p : pre_shears_)
        v.insert(v.end(), {double(p.step), p.stress, p.tau, p.steady ? 1.0 : 0.0, p.angle, p.height, p.bed_top});
    w("module.pre_shears", v);
    v.clear();
    for (const Failure& f : failures_)
        v.insert(v.end(),
                 {double(f.step), f.stress, f.tau, f.tau_pre, f.failed ? 1.0 : 0.0, f.angle, f.height, f.bed_top});
    w("module.failures", v);
    w("module.bury", std::vector<double>{bury_.bed_top, bury_.tip_height, bury_.stress, bury_.time,
                                         bury_.ran ? 1.0 : 0.0, bury_.by_stress ? 1.0 : 0.0});
    v.clear();
    for (const WallPoint& p : walls_) v.insert(v.end(), {double(p.step), p.stress, p.tau, double(p.samples)});
    w("module.walls", v);
    v.clear();
    for (const TraceRow& t : trace_)
        v.insert(v.end(), {t.time, double(t.phase), double(t.step), t.s.time, t.s.height, t.s.stress, t.s.tau, t.s.angle});
    w("module.trace", v);
    w("module.in_loop", in_loop_);
    if (!in_loop_) return;
    w("module.loop", std::vector<double>{loop_.t_start, loop_.theta_start, double(loop_.acc_n), loop_.acc_stress,
                                         loop_.acc_torque, loop_.run_max, loop_.ended ? 1.0 : 0.0,
                                         loop_.target_height});
    w("module.samples", samples(loop_.samples));
}

void ModuleSteps::load(ByteReader& r) {
    auto sized = [&](const char* name, std::size_t width) {
        std::vector<double> v;
        r(name, v);
        if (v.size() % width != 0) r.fail(fmt::format("{} of the wrong size", name));
        return v;
    };
    // A count or index stored as a number: a whole number in [0, 1e9], else the file is bad.
    auto whole = [&](double x, const char* name) {
        if (!(x >= 0 && x <= 1e9) || x != std::floor(x)) r.fail(fmt::format("{} holds a bad count {}", name, x));
        return static_cast<int>(x);
    };
    std::vector<double> holds;
    r("module.holds", holds);
    std::size_t at = 0;
    for (auto* list : {&compressions_, &consolidations_}) {
        if (at >= holds.size()) r.fail("module.holds of the wrong size");
        const std::size_t n = static_cast<std::size_t>(whole(holds[at++], "module.holds"));
        if (at + 4 * n > holds.size()) r.fail("module.holds of the wrong size");
        list->clear();
        for (std::size_t i = 0; i < n; ++i, at += 4)
            list->push_back({holds[at], holds[at + 1], holds[at + 2], holds[at + 3] != 0});
    }
    std::vector<double> v = sized("module.pre_shears", 7);
    pre_shears_.clear();
    for (std::size_t i = 0; i < v.size(); i += 7)
        pre_shears_.push_back({whole(v[i], "module.pre_shears"), v[i + 1], v[i + 2], v[i + 3] != 0, v[i + 4],
                               v[i + 5], v[i + 6]});
    v = sized("module.failures", 8);
    failures_.clear();
    for (std::size_t i = 0; i < v.size(); i += 8)
        failures_.push_back({whole(v[i], "module.failures"), v[i + 1], v[i + 2], v[i + 3], v[i + 4] != 0, v[i + 5],
                             v[i + 6], v[i + 7]});
    v = sized("module.bury", 6);
    if (v.size() != 6) r.fail("module.bury of the wrong size");
    bury_ = Bury{v[0], v[1], v[2], v[3], v[4] != 0, v[5] != 0};
    v = sized("module.walls", 4);
    walls_.clear();
    for (std::size_t i = 0; i < v.size(); i += 4)
        walls_.push_back({whole(v[i], "module.walls"), v[i + 1], v[i + 2], whole(v[i + 3], "module.walls")});
    v = sized("module.trace", 8);
    trace_.clear();
    for (std::size_t i = 0; i < v.size(); i += 8) {
        const int phase = whole(v[i + 1], "module.trace");
        if (phase > kBury) r.fail("module.trace has an unknown phase");
        trace_.push_back({v[i], phase, whole(v[i + 2], "module.trace"), {v[i + 3], v[i + 4], v[i + 5], v[i + 6], v[i + 7]}});
    }
    bool in_loop = false;
    r("module.in_loop", in_loop);
    resume_loop_ = in_loop;
    if (!in_loop) return;
    std::vector<double> l;
    r("module.loop", l);
    if (l.size() != 8) r.fail("module.loop of the wrong size");
    loop_ = Loop{};
    loop_.t_start = l[0], loop_.theta_start = l[1], loop_.acc_n = whole(l[2], "module.loop");
    loop_.acc_stress = l[3], loop_.acc_torque = l[4], loop_.run_max = l[5], loop_.ended = l[6] != 0;
    loop_.target_height = l[7];
    v = sized("module.samples", 5);
    for (std::size_t i = 0; i < v.size(); i += 5) loop_.samples.push_back({v[i], v[i + 1], v[i + 2], v[i + 3], v[i + 4]});
}

// ---- summary.json and the CSV files (the formats are ft4/*_output.h's, docs/ft4-modules.md).
void ModuleSteps::write_outputs(const std::string& dir, double split_mass, double split_height, bool split_done,
                                json& out) const {
    const fs::path d(dir);
    auto note = [&](const std::string& w) { out["warnings"].push_back(w); };
    auto trace = [&](const char* name) {
        std::vector<ModuleTraceSample> rows;
        for (const TraceRow& t : trace_)
            rows.push_back({t.time, kPhases[t.phase], t.step, t.s.stress, t.s.tau, t.s.height, t.s.angle});
        write_module_trace_csv((d / name).string(), rows);
    };
    if (!consolidations_.empty()) {
        json a = json::array();
        for (const Hold& h : consolidations_)
            a.push_back({{"normal_stress_kPa", h.stress * 1e-3}, {"height_mm", h.height * 1e3},
                         {"hold_time_s", h.time}, {"steady", h.steady}});
        out["consolidation"] = a;
    }
    try {
        if (p_.preset == "compressibility" && !compressions_.empty()) {
            if (!split_done || !(split_mass > 0)) {
                note("compressibility: the program has no split bed (split mass 0): no compressibility computed");
                return;
            }
            std::vector<CompressionStep> steps;
            std::vector<bool> steady;
            std::vector<double> hold;
            for (const Hold& h : compressions_) {
                steps.push_back({h.stress, h.height});
                steady.push_back(h.steady);
                hold.push_back(h.time);
            }
            const double rv = 0.5 * cfg_.vessel_diameter;
            const CompressibilityResult r = compressibility(split_height, split_mass, M_PI * rv * rv, steps);
            out["compressibility"] = compressibility_json(r, steady, hold);
            write_compressibility_csv((d / "compressibility.csv").string(), r, steady, hold);
            add_compressibility_responses(out, r);
        }
        if (p_.preset == "shear-cell" && !pre_shears_.empty()) {
            ShearPoint pre{p_.shear_cell.pre_shear_stress, 0.0};
            for (const PreShear& p : pre_shears_) pre.shear_stress += p.tau / static_cast<double>(pre_shears_.size());
            std::vector<ShearPoint> pts;
            std::vector<double> tau_pre;
            for (const Failure& f : failures_) {
                pts.push_back({f.stress, f.tau});
                tau_pre.push_back(f.tau_pre);
            }
            const YieldLocus y = yield_locus(pre, pts);
            json j = shear_cell_json(y, tau_pre);
            // Burial: each run's vane tips below the bed top where the head was placed (the highest
            // particle then); the head is `buried` when every run has them at least half the vane
            // height deep. (The highest particle at a run's end, `bed_top_mm`, is pressed against
            // the disc between the vanes once they are in: it is the disc face, not the bed's top.)
            const double half_vane = 0.5 * p_.heads.vane_height;
            bool buried = true;
            double shallowest = INFINITY;
            auto depth = [&](double height) {
                const double d = bury_.bed_top - height;
                buried = buried && d >= half_vane;
                shallowest = std::min(shallowest, d);
                return d * 1e3;
            };
            json runs = json::array();
            for (const PreShear& p : pre_shears_)
                runs.push_back({{"step", p.step}, {"normal_stress_kPa", p.stress * 1e-3},
                                {"shear_stress_kPa", p.tau * 1e-3}, {"steady", p.steady}, {"angle_deg", p.angle / kDeg},
                                {"tip_height_mm", p.height * 1e3}, {"bed_top_mm", p.bed_top * 1e3},
                                {"tip_depth_mm", depth(p.height)}});
            j["pre_shear_runs"] = runs;
            json fr = json::array();
            for (const Failure& f : failures_)
                fr.push_back({{"step", f.step}, {"normal_stress_kPa", f.stress * 1e-3}, {"shear_stress_kPa", f.tau * 1e-3},
                              {"failed", f.failed}, {"angle_deg", f.angle / kDeg}, {"tip_height_mm", f.height * 1e3},
                              {"bed_top_mm", f.bed_top * 1e3}, {"tip_depth_mm", depth(f.height)}});
            j["failure_runs"] = fr;
            j["placed_bed_top_mm"] = bury_.bed_top * 1e3;
            if (bury_.ran)
                j["bury"] = {{"tip_height_mm", bury_.tip_height * 1e3},
                             {"tip_depth_mm", (bury_.bed_top - bury_.tip_height) * 1e3},
                             {"normal_stress_kPa", bury_.stress * 1e-3}, {"time_s", bury_.time},
                             {"ended_by", bury_.by_stress ? "stress" : "depth"}};
            else
                j["bury"] = nullptr;
            j["buried"] = buried;
            if (!buried)
                note(fmt::format("shear cell: the vane tips were not buried in every run (shallowest {:.3g} mm below "
                                 "the bed top where the head was placed, less than half the vane height {:.3g} mm): the shear plane "
                                 "may not be in the bed (docs/ft4.md 12.3)",
                                 shallowest * 1e3, p_.heads.vane_height * 1e3));
            out["shear_cell"] = j;
            write_shear_cell_csv((d / "shear_cell.csv").string(), y, tau_pre);
            trace("shear_trace.csv");
            add_shear_cell_responses(out, y);
        }
        if (p_.preset == "wall-friction" && !walls_.empty()) {
            std::vector<ShearPoint> pts;
            for (const WallPoint& w : walls_) pts.push_back({w.stress, w.tau});
            const WallFrictionResult r = wall_friction(pts);
            out["wall_friction"] = wall_friction_json(r, p_.heads.wall_material);
            write_wall_friction_csv((d / "wall_friction.csv").string(), r);
            trace("wall_friction_trace.csv");
            add_wall_friction_responses(out, r);
        }
    } catch (const std::invalid_argument& e) {
        note(fmt::format("{}: the evaluation failed: {}", p_.preset, e.what()));
    }
}

}  // namespace rheo
