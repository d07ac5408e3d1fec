// traverse.cpp: see traverse.h.
#include "ft4/traverse.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/csv.h"

namespace rheo {

TraverseRecorder::TraverseRecorder(const std::string& path, const TraverseResult& meta,
                                   double tip_radius, double floor_z, double row_spacing,
                                   double max_force, double max_torque, long long resume_offset)
    : out_(path, resume_offset), meta_(meta), tip_radius_(tip_radius), floor_z_(floor_z),
      row_spacing_(row_spacing), max_force_(max_force), max_torque_(max_torque), tan_alpha_(std::tan(std::fabs(meta.helix_angle_deg) * M_PI / 180.0)) {
    if (resume_offset >= 0) return;
    out_.stream() << "height_mm,time_s,force_N,torque_mNm,energy_gradient_mJ_per_mm,power_mW,"
                     "energy_mJ,work_mJ,contacts,kind,test\n";
}

void TraverseRecorder::begin(const MeshBodyState& blade) {
    started_ = true;
    e0_ = blade.ft4_energy;
    w0_ = blade.work;
    last_row_height_ = meta_.start_height;
    last_h_ = meta_.start_height;
}

void TraverseRecorder::sample(const MeshBodyState& blade, double time) {
    time_ = time;
    sum_f_ += blade.f_axial;
    sum_t_ += blade.t_resist;
    sum_p_ += blade.power;
    ++count_;
    const double h = blade.origin.z - floor_z_;
    if (std::fabs(h - last_row_height_) >= row_spacing_ * (1 - 1e-9)) {
        last_row_height_ = h;
        row(blade);
    }
}

void TraverseRecorder::row(const MeshBodyState& blade) {
    if (count_ == 0) return;
    const double f = sum_f_ / count_, t = sum_t_ / count_, p = sum_p_ / count_;
    max_f_ = std::max(max_f_, f);
    max_t_ = std::max(max_t_, t);
    last_h_ = blade.origin.z - floor_z_, last_f_ = f, last_t_ = t;
    if (!overloaded_ && (std::fabs(f) > max_force_ || std::fabs(t) > max_torque_)) {
        overloaded_ = true;
        const bool force = std::fabs(f) > max_force_;
        overload_.kind = force ? "force" : "torque";
        overload_.limit = force ? max_force_ : max_torque_;
    }
    const double grad = t / (tip_radius_ * tan_alpha_) + f;  // N = mJ/mm
    out_.stream() << fmt::format("{:.6f},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{},{},{}\n",
                                 (blade.origin.z - floor_z_) * 1e3, time_, f, t * 1e3, grad, p * 1e3,
                                 (blade.ft4_energy - e0_) * 1e3, (blade.work - w0_) * 1e3,
                                 blade.contacts, csv_field(meta_.kind), meta_.test_number);
    sum_f_ = sum_t_ = sum_p_ = 0;
    count_ = 0;
}

void TraverseRecorder::stop_on_jam(const TraverseOverload& jam) {
    if (overloaded_) return;  // the row of this step had reached a limit first
    overloaded_ = true;
    overload_ = jam;
    overload_.kind = "jam";
}

void TraverseRecorder::finish(const MeshBodyState& blade, TraverseResult& out) {
    row(blade);
    if (overloaded_) {
        overload_.height = last_h_, overload_.force = last_f_, overload_.torque = last_t_;
    }
    out_.commit();
    out = meta_;
    out.overloaded = overloaded_;
    if (overloaded_) {
        out.overload = overload_;
        out.stop_height = overload_.height;
    }
    out.energy = blade.ft4_energy - e0_;
    out.work = blade.work - w0_;
    out.max_force = std::isfinite(max_f_) ? max_f_ : 0.0;
    out.max_torque = std::isfinite(max_t_) ? max_t_ : 0.0;
}

nlohmann::ordered_json traverse_json(const TraverseResult& t, double floor_z) {
    nlohmann::ordered_json j = {
        {"index", t.index}, {"kind", t.kind}, {"test_number", t.test_number},
        {"direction", t.down ? "down" : "up"}, {"tip_speed_mm_per_s", t.tip_speed * 1e3},
        {"helix_angle_deg", t.helix_angle_deg}, {"start_height_mm", t.start_height * 1e3},
        {"stop_height_mm", t.stop_height * 1e3}, {"energy_mJ", t.energy * 1e3}, {"work_mJ", t.work * 1e3},
        {"max_force_N", t.max_force}, {"max_torque_mNm", t.max_torque * 1e3}, {"duration_s", t.duration},
        {"file", t.file}};
    if (t.overloaded) j["overload"] = overload_json(t.overload, floor_z);
    return j;
}

nlohmann::ordered_json traverse_sidecar_json(const TraverseResult& t, double floor_z, double tip_radius) {
    nlohmann::ordered_json j = traverse_json(t, floor_z);
    j["tip_radius_mm"] = tip_radius * 1e3;
    const char* cols[][3] = {
        {"height_mm", "mm", "blade tip height above the vessel floor at the end of the row"},
        {"time_s", "s", "simulated time at the row's last step (restarts at 0 after each bed reload)"},
        {"force_N", "N", "axial force resisting the blade, mean over the row"},
        {"torque_mNm", "mN m", "torque resisting the blade's rotation, mean over the row"},
        {"energy_gradient_mJ_per_mm", "mJ/mm",
         "T/(R tan|alpha|) + F, R = tip_radius_mm, alpha = helix_angle_deg (the FT4 energy gradient)"},
        {"power_mW", "mW", "power of the blade on the powder, mean over the row"},
        {"energy_mJ", "mJ", "running FT4 energy integral from the start height"},
        {"work_mJ", "mJ", "running integral of the power from the start of the traverse"},
        {"contacts", "", "particle contacts of the blade at the end of the row"},
        {"kind", "", "test, test-up, conditioning-down, conditioning-up, or the label of a custom traverse step"},
        {"test", "", "the FT4 test number (0: not a test traverse)"}};
    j["columns"] = nlohmann::ordered_json::array();
    for (const auto& c : cols) j["columns"].push_back({{"name", c[0]}, {"unit", c[1]}, {"meaning", c[2]}});
    return j;
}

std::string traverse_sidecar_name(const std::string& csv_name) {
    const auto dot = csv_name.rfind(".csv");
    return (dot == std::string::npos ? csv_name : csv_name.substr(0, dot)) + ".json";
}

}  // namespace rheo

namespace rheo {

void TraverseRecorder::save(ByteWriter& w) {
    w("traverse.offset", static_cast<std::int64_t>(out_.checkpoint_offset()));
    w("traverse.values", std::vector<double>{e0_, w0_, last_row_height_, time_, sum_f_, sum_t_, sum_p_,
                                             max_f_, max_t_});
    w("traverse.count", static_cast<std::int64_t>(count_));
    w("traverse.started", started_);
}

void TraverseRecorder::load(ByteReader& r) {
    std::int64_t offset = 0, count = 0;
    r("traverse.offset", offset);
    std::vector<double> v;
    r("traverse.values", v);
    if (v.size() != 9) r.fail("traverse record has the wrong size");
    e0_ = v[0], w0_ = v[1], last_row_height_ = v[2], time_ = v[3];
    sum_f_ = v[4], sum_t_ = v[5], sum_p_ = v[6], max_f_ = v[7], max_t_ = v[8];
    r("traverse.count", count);
    count_ = static_cast<long>(count);
    r("traverse.started", started_);
}

long long TraverseRecorder::saved_offset(ByteReader r) {
    std::int64_t offset = 0;
    r("traverse.offset", offset);
    return offset;
}

}  // namespace rheo
