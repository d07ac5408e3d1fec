// module_steps.h: the load-controlled steps of the FT4 modules (docs/ft4.md section 12):
// compress (compressibility), consolidate, shear (shear cell), wall_shear (wall friction).
//
// Design. The FT4 program runner (run/program_run.cpp) runs the fill, settle, conditioning and
// split as for the dynamic test and hands each module step to ModuleSteps::run_step, which runs
// the step's loops on the runner's run loop through the ModuleHost interface (enter_loop,
// advance: the same program position, checkpoints and resumes as the blade's traverses). A step
// is a sequence of loops (run/program_plan.h module_loops):
//   bury       shear, the initial pre-shear only (program.shear_cell.bury): the shear head driven
//              down at bury_speed until its vane tips are bury_depth below the bed top or the
//              normal stress reaches bury_max_stress; the hold's servo starts from there;
//   hold       the step's head pressed at its normal stress by the servo (model/motion.h
//              ServoDrive) until the bed height is steady (program.hold) or max_hold;
//   pre-shear  shear: the shear head at the pre-shear stress, rotating until tau is steady;
//   relax      shear: rotation stopped, the stress stepped down to sigma_i, held relax_time;
//   shear      shear: rotating until incipient failure (tau below its running maximum by
//              failure_drop) or max_failure_angle_deg;
//   wall-shear wall_shear: the wall head rotating slide_angle_deg; tau_w the mean from
//              average_from_deg.
// A head is placed (directly, like the blade between traverses) with its face program.servo.
// clearance above the bed top when the step needs it and another body is in the vessel; the
// blade and the other heads are then parked above the bed. The head stays engaged from one step
// to the next (its drive, a servo, is State: checkpoints carry it); a new stress is reached by
// the servo's ramp from the stress before.
//
// Samples: every program.servo.sample_interval the means over the interval's steps of the head's
// measured normal stress (the servo's) and of its resisting torque, with the head height and
// angle at its end. The steady, plateau and failure tests read the samples; the shear and wall
// friction traces (module_trace.h) are the samples. All of it, and the results so far, are saved
// in checkpoints (save/load), so that a resumed run continues with the same bits.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "config/config.h"
#include "io/binary_io.h"
#include "model/model.h"
#include "run/run_loop.h"
#include "state/state.h"

namespace rheo {

// What the module steps need from the program runner.
class ModuleHost {
public:
    virtual ~ModuleHost() = default;
    virtual State& state() = 0;
    virtual double bed_top() const = 0;       // [m] above the floor
    virtual double time_offset() const = 0;   // [s] program time of the state's t = 0
    virtual std::int64_t enter_loop(bool& resumed) = 0;  // run/program_run.cpp ProgramRunner
    virtual void advance(Segment seg) = 0;    // a failure or an interruption ends the program
    virtual void announce(const std::string& line) = 0;
    virtual void warn(const std::string& w) = 0;
};

class ModuleSteps {
public:
    // `park_z`: absolute height where bodies out of use wait (clear of the bed).
    ModuleSteps(const Config& c, const Model& m, double floor_z, double park_z);

    bool is_head(int body) const;
    void run_step(ModuleHost& host, const ProgramStepConfig& st, int step_no);

    // Checkpoint records (after the runner's), and reading them back.
    void save(ByteWriter& w) const;
    void load(ByteReader& r);

    // "piston 12.34 mm 4.01 kPa" for the progress line ("" when no head is engaged).
    std::string progress_note(const State& s) const;

    // summary.json entries and the module's CSV files in `dir` (as far as the program came).
    // `split_mass` [kg] and `split_height` [m] are the split's (compressibility: V0 and m).
    void write_outputs(const std::string& dir, double split_mass, double split_height, bool split_done,
                       nlohmann::ordered_json& summary) const;

private:
    struct Sample {
        double time = 0, height = 0, stress = 0, tau = 0, angle = 0;  // [s] [m] [Pa] [Pa] [rad]
    };
    // The loop running now: its start, the step values accumulated since the last sample, the
    // samples, and the running values of its end test.
    struct Loop {
        double t_start = 0, theta_start = 0;
        std::int64_t acc_n = 0;
        double acc_stress = 0, acc_torque = 0;
        std::vector<Sample> samples;
        double run_max = 0;
        double target_height = 0;  // [m] bury: the tip height (above the floor) it ends at
        bool ended = false;   // its end test was met (steady, plateau, failure)
    };

    int head_of(const ProgramStepConfig& st) const;
    double head_radius(int head) const;
    void park_others(State& s, int head) const;
    // `in_place`: the servo starts from the head's pose (after the bury) instead of placing it.
    void engage(ModuleHost& host, int head, double stress, double omega, bool in_place = false);
    void start_bury(ModuleHost& host, int head);
    void set_stress(State& s, int head, double stress) const;
    // Runs the program step's next loop, of `steps` iterations at most (`bound`: it may end
    // earlier); `start` sets the drives when it begins (not when it continues from a
    // checkpoint), `test(loop)` is the end test after each sample. False: the loop had finished
    // before the checkpoint this run resumed from (nothing ran).
    template <class Test>
    bool run_loop(ModuleHost& host, int head, int phase, int point, std::int64_t steps, bool bound, bool trace,
                  const std::function<void()>& start, Test test);
    bool hold_steady(const Loop& l, double target) const;
    double window_mean(const Loop& l, double window, double* first_half, double* second_half) const;

    const Config& cfg_;
    const ProgramConfig& p_;
    const Model& m_;
    double floor_z_ = 0, park_z_ = 0;
    int blade_ = -1, piston_ = -1, shear_head_ = -1, wall_head_ = -1;
    std::int64_t sample_every_ = 1;

    Loop loop_;
    bool in_loop_ = false;      // a loop is running (a checkpoint saves loop_)
    bool resume_loop_ = false;  // the checkpoint was taken inside a loop: loop_ holds it

    // Results, in program order.
    struct Hold { double stress = 0, height = 0, time = 0; bool steady = false; };
    std::vector<Hold> compressions_, consolidations_;
    // `height`: the vane tips above the floor at the run's end; `bed_top`: the highest particle
    // then (host.bed_top()): the tips are in the bed by bed_top - height.
    struct PreShear {
        int step = 0;
        double stress = 0, tau = 0;
        bool steady = false;
        double angle = 0, height = 0, bed_top = 0;
    };
    std::vector<PreShear> pre_shears_;
    struct Failure {
        int step = 0;
        double stress = 0, tau = 0, tau_pre = 0;
        bool failed = false;
        double angle = 0, height = 0, bed_top = 0;
    };
    std::vector<Failure> failures_;
    // The shear head's placing: the bed top when it was placed [m], and (bury) where the bury
    // left the tips, the stress then, its time, and whether the stress ended it.
    struct Bury {
        double bed_top = 0, tip_height = 0, stress = 0, time = 0;
        bool ran = false, by_stress = false;
    };
    Bury bury_;
    struct WallPoint { int step = 0; double stress = 0, tau = 0; int samples = 0; };
    std::vector<WallPoint> walls_;
    struct TraceRow { double time = 0; int phase = 0, step = 0; Sample s; };
    std::vector<TraceRow> trace_;
};

}  // namespace rheo
