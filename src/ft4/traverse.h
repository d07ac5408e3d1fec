// traverse.h: one blade traverse of an FT4 program and what is recorded about it.
//
// During a traverse the blade moves on its helix between two tip heights. Every step adds to
// the running integrals (src/dynamics/mesh_forces.cpp): the FT4 energy
//   E = integral of (T/(R tan|alpha|) + F) dh      (T, F resisting, h the tip height)
// and the work of the blade on the powder, integral of P dt with P = -(F.V + T.omega). For the
// prescribed helix the two agree step by step; both are reported. Rows of traverse_NN.csv are
// averages over `row_spacing` of blade travel.
//
// Instrument limits (docs/ft4.md section 10): a row whose mean |F| exceeds `max_force` or whose
// mean |T| exceeds `max_torque` is the traverse's last; the runner may also end it on a jam (an
// overlap-guard trip under the blade). Either way the traverse is recorded with its `overload`.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ft4/overload.h"
#include "io/atomic_file.h"
#include "io/binary_io.h"
#include "model/model.h"
#include "state/state.h"

namespace rheo {

struct TraverseResult {
    int index = 0;              // 1-based traverse number in the run (file traverse_NN.csv)
    std::string kind;           // "test", "test-up", "conditioning-down", "conditioning-up", label
    int test_number = 0;        // FT4 test number for kind "test"/"test-up"
    bool down = true;
    double tip_speed = 0;       // [m/s]
    double helix_angle_deg = 0; // [deg]
    double start_height = 0;    // [m] tip height above the floor where integration starts
    double stop_height = 0;     // [m] ... and stops
    double energy = 0;          // [J] FT4 formula
    double work = 0;            // [J] integral of P dt
    double duration = 0;        // [s]
    double max_force = 0;       // [N] largest row-averaged resisting axial force
    double max_torque = 0;      // [N m] largest row-averaged resisting torque
    std::string file;           // CSV name
    bool overloaded = false;    // stopped on an instrument limit or a jam: `overload`
    TraverseOverload overload;
};

// Accumulates rows of one traverse and writes traverse_NN.csv.
class TraverseRecorder {
public:
    // resume_offset >= 0: continue the file of an interrupted traverse (then load()).
    // max_force [N], max_torque [N m]: the instrument limits on the row means.
    TraverseRecorder(const std::string& path, const TraverseResult& meta, double tip_radius,
                     double floor_z, double row_spacing, double max_force, double max_torque,
                     long long resume_offset = -1);
    // Before the first step (the integrals start from the blade's accumulators here).
    void begin(const MeshBodyState& blade);
    // After every step of the traverse.
    void sample(const MeshBodyState& blade, double time);
    // The runner's jam stop (after sample() of the step that tripped the guard): `jam` holds the
    // particle fields; finish() adds the last row's height, force and torque.
    void stop_on_jam(const TraverseOverload& jam);
    // A row reached a limit, or stop_on_jam(): the traverse ends after this step.
    bool overloaded() const { return overloaded_; }
    // Writes the last row and commits the file; fills energy/work/max/overload in `out`.
    void finish(const MeshBodyState& blade, TraverseResult& out);
    // Checkpoint records (file offset, running sums, maxima); load() after the resume constructor.
    void save(ByteWriter& w);
    void load(ByteReader& r);
    static long long saved_offset(ByteReader r);  // the offset save() wrote, from a copy

private:
    void row(const MeshBodyState& blade);
    AtomicOutput out_;
    TraverseResult meta_;
    double tip_radius_, floor_z_, row_spacing_, max_force_, max_torque_, tan_alpha_;
    double e0_ = 0, w0_ = 0, last_row_height_ = 0, time_ = 0;
    bool started_ = false;
    double sum_f_ = 0, sum_t_ = 0, sum_p_ = 0;
    long count_ = 0;
    double max_f_ = -INFINITY, max_t_ = -INFINITY;
    double last_h_ = 0, last_f_ = 0, last_t_ = 0;  // the last row written [m, N, N m]
    bool overloaded_ = false;
    TraverseOverload overload_;
};

// The traverse's entry of summary.json `traverses` (docs/outputs.md): FT4 units, heights above
// the floor at floor_z [m].
nlohmann::ordered_json traverse_json(const TraverseResult& t, double floor_z);

// traverse_NN.json, the sidecar of traverse_NN.csv: traverse_json plus tip_radius_mm and
// `columns` ({name, unit, meaning} of every column of the CSV). tip_radius [m].
nlohmann::ordered_json traverse_sidecar_json(const TraverseResult& t, double floor_z, double tip_radius);

// "traverse_03.csv" -> "traverse_03.json".
std::string traverse_sidecar_name(const std::string& csv_name);

}  // namespace rheo
