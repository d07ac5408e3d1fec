// series_writer.h: series.csv, one row per output interval: instantaneous energies and contact
// counts, wall loads and mesh-body loads averaged over the interval (docs/outputs.md lists the
// columns). Written to a temporary name and renamed by commit(); a failed write throws IoError.
#pragma once

#include <string>
#include <vector>

#include "core/csv.h"
#include "io/atomic_file.h"
#include "io/binary_io.h"
#include "model/model.h"
#include "state/state.h"
#include "measure/probes.h"
#include <fmt/format.h>

namespace rheo {


class SeriesWriter {
public:
    // resume_offset >= 0: continue the file of an interrupted run (then load() the sums).
    SeriesWriter(const std::string& path, const Model& m, long long resume_offset = -1)
        : out_(path, resume_offset), walls_(m.walls.size()), bodies_(m.meshes.size()) {
        for (const MeshBody& b : m.meshes) servo_.push_back(b.motion.servo.active);
        sum_.assign(walls_, Vec3{});
        body_sum_.assign(bodies_, BodySum{});
        if (resume_offset >= 0) return;
        auto& os = out_.stream();
        os << "time_s,kinetic_energy_J,rotational_energy_J,pair_contacts,wall_contacts,"
              "max_overlap_ratio,bed_top_m";
        // A body's name heads its columns; RFC 4180 quotes a column name that needs it (core/csv.h).
        for (const Wall& w : m.walls)
            for (const char* q : {"Fx_N", "Fy_N", "Fz_N"}) os << ',' << csv_field(w.name + "_" + q);
        for (const MeshBody& b : m.meshes)
            for (const char* q : {"height_m", "Fx_N", "Fy_N", "Fz_N", "Tx_Nm", "Ty_Nm", "Tz_Nm", "F_axial_N",
                                  "T_resist_Nm", "power_W", "work_J", "ft4_energy_J", "contacts"})
                os << ',' << csv_field(b.name + "_" + q);
        // A servo body's measured and target stress of the last step (docs/mesh.md "Servo bodies").
        for (const MeshBody& b : m.meshes)
            if (b.motion.servo.active)
                for (const char* q : {"stress_Pa", "target_stress_Pa"}) os << ',' << csv_field(b.name + "_" + q);
        os << "\n";
    }
    void accumulate(const State& s) {
        wall_loads(s, tmp_);
        for (std::size_t w = 0; w < walls_; ++w) sum_[w] += tmp_[w];
        for (std::size_t b = 0; b < bodies_; ++b) {
            const MeshBodyState& bs = s.bodies[b];
            BodySum& a = body_sum_[b];
            a.force += bs.force;
            a.torque += bs.torque;
            a.f_axial += bs.f_axial;
            a.t_resist += bs.t_resist;
            a.power += bs.power;
        }
        ++count_;
    }
    void row(const State& s) {
        const EnergySample e = kinetic_energy(s);
        auto& os = out_.stream();
        os << fmt::format("{:.9g},{:.9g},{:.9g},{},{},{:.6g},{:.9g}", s.time + time_offset_, e.translational,
                          e.rotational, pair_contacts(s), wall_contacts(s),
                          s.diag.max_overlap_ratio, bed_top(s));
        const double inv = count_ ? 1.0 / count_ : 0.0;
        for (std::size_t w = 0; w < walls_; ++w)
            os << fmt::format(",{:.9g},{:.9g},{:.9g}", sum_[w].x * inv, sum_[w].y * inv,
                              sum_[w].z * inv);
        for (std::size_t b = 0; b < bodies_; ++b) {
            const MeshBodyState& bs = s.bodies[b];
            const BodySum& a = body_sum_[b];
            os << fmt::format(",{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},"
                              "{:.9g},{:.9g},{:.9g},{}", bs.origin.z, a.force.x * inv,
                              a.force.y * inv, a.force.z * inv, a.torque.x * inv, a.torque.y * inv,
                              a.torque.z * inv, a.f_axial * inv, a.t_resist * inv, a.power * inv,
                              bs.work, bs.ft4_energy, bs.contacts);
        }
        for (std::size_t b = 0; b < bodies_; ++b)
            if (servo_[b]) os << fmt::format(",{:.9g},{:.9g}", s.drives[b].servo.measured, s.drives[b].servo.target);
        os << "\n";
        out_.check();  // a failed write (disk full) stops the run here, with its reason
        sum_.assign(walls_, Vec3{});
        body_sum_.assign(bodies_, BodySum{});
        count_ = 0;
    }
    void commit() { out_.commit(); }
    // Checkpoint records: the file offset, the open interval's sums and the time offset.
    void save(ByteWriter& w) {
        w("series.offset", static_cast<std::int64_t>(out_.checkpoint_offset()));
        std::vector<double> v;
        for (const Vec3& f : sum_) v.insert(v.end(), {f.x, f.y, f.z});
        for (const BodySum& a : body_sum_)
            v.insert(v.end(), {a.force.x, a.force.y, a.force.z, a.torque.x, a.torque.y, a.torque.z,
                               a.f_axial, a.t_resist, a.power});
        w("series.sums", v);
        w("series.count", count_);
        w("series.time_offset", time_offset_);
    }
    void load(ByteReader& r) {
        std::int64_t offset = 0;
        r("series.offset", offset);
        std::vector<double> v;
        r("series.sums", v);
        if (v.size() != 3 * walls_ + 9 * bodies_) r.fail("series sums do not match the case");
        std::size_t k = 0;
        for (Vec3& f : sum_) f = {v[k], v[k + 1], v[k + 2]}, k += 3;
        for (BodySum& a : body_sum_) {
            a.force = {v[k], v[k + 1], v[k + 2]};
            a.torque = {v[k + 3], v[k + 4], v[k + 5]};
            a.f_axial = v[k + 6], a.t_resist = v[k + 7], a.power = v[k + 8];
            k += 9;
        }
        r("series.count", count_);
        r("series.time_offset", time_offset_);
    }
    // The file offset recorded by save(), read first from a driver record stream.
    static long long saved_offset(ByteReader r) {
        std::int64_t offset = 0;
        r("series.offset", offset);
        return offset;
    }
    // Added to the state's time in the time_s column (a program restarts the state's clock at
    // every bed reload; the series stays continuous).
    void set_time_offset(double t) { time_offset_ = t; }

private:
    struct BodySum {
        Vec3 force, torque;
        double f_axial = 0, t_resist = 0, power = 0;
    };
    AtomicOutput out_;
    std::size_t walls_, bodies_;
    std::vector<Vec3> sum_, tmp_;
    std::vector<BodySum> body_sum_;
    std::vector<char> servo_;  // per body: a servo (its stress columns)
    std::int64_t count_ = 0;
    double time_offset_ = 0;
};


}  // namespace rheo
