// settle_forecast.h: when settling will end, for the progress lines (run/progress.h). Settling
// ends when the RMS particle speed falls below fill.settle_speed (after settle_min_time), at the
// latest at settle_max_time (run/program_run.cpp). Once the speed decays, the forecast takes the
// decay as exponential between two settle tests `span` tests apart,
//   rms(t) = rms_now exp(-lambda (t - t_now)),  lambda = ln(rms_ref / rms_now) / (t_now - t_ref),
// and predicts the crossing t_now + ln(rms_now / settle_speed) / lambda, clamped to
// [max(t_now, settle_min_time), settle_max_time]. While the speed grows (the particles are still
// falling) there is no forecast: the end is then settle_max_time, an upper bound. Only the
// progress lines read it: no result depends on it, and a resumed run starts it afresh.
#pragma once

#include <algorithm>
#include <cmath>

namespace rheo {

class SettleForecast {
public:
    SettleForecast(double min_time, double max_time, double speed, int span = 10)
        : min_(min_time), max_(max_time), speed_(speed), span_(span), end_(max_time) {}

    // A settle test at `t` (since the start of settling) measured `rms` [m/s].
    void sample(double t, double rms) {
        if (rms_ref_ < 0) {
            rms_ref_ = rms, t_ref_ = t;
            return;
        }
        if (++since_ref_ < span_) return;
        if (rms > 0 && rms < rms_ref_ && t > t_ref_) {
            const double lambda = std::log(rms_ref_ / rms) / (t - t_ref_);
            const double cross = rms <= speed_ ? t : t + std::log(rms / speed_) / lambda;
            end_ = std::clamp(std::max(cross, min_), std::min(std::max(t, min_), max_), max_);
            predicted_ = end_ < max_;
        } else {
            end_ = max_;
            predicted_ = false;
        }
        rms_ref_ = rms, t_ref_ = t, since_ref_ = 0;
    }

    double end() const { return end_; }              // the predicted settling time [s]
    bool predicted() const { return predicted_; }   // false: end() is settle_max_time, a bound

private:
    double min_, max_, speed_;
    int span_;
    double end_;
    bool predicted_ = false;
    double rms_ref_ = -1, t_ref_ = 0;
    int since_ref_ = 0;
};

}  // namespace rheo
