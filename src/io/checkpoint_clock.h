// checkpoint_clock.h: when a run writes its next checkpoint: every `checkpoint_interval` of
// simulated time (counted in steps, so it is exact and the same on a resumed run) and every
// `checkpoint_wall_interval` of wall time, whichever comes first. 0 turns either off.
#pragma once

#include <chrono>
#include <cmath>
#include <cstdint>

#include "config/config.h"

namespace rheo {

class CheckpointClock {
public:
    CheckpointClock(double dt, const OutputConfig& o)
        : every_(o.checkpoint_interval > 0 ? std::max<std::int64_t>(1, std::llround(o.checkpoint_interval / dt)) : 0),
          wall_(o.checkpoint_wall_interval), last_(std::chrono::steady_clock::now()) {}

    // After step number `steps_done` (counted from the start of the run).
    bool due(std::int64_t steps_done) const {
        if (every_ > 0 && steps_done % every_ == 0) return true;
        if (wall_ <= 0 || (steps_done & 63) != 0) return false;  // read the clock every 64 steps
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - last_).count() >= wall_;
    }
    void written() { last_ = std::chrono::steady_clock::now(); }

private:
    std::int64_t every_;
    double wall_;
    std::chrono::steady_clock::time_point last_;
};

}  // namespace rheo
