// analytic_model.h: a calibration model that is a plain function of the parameters (the tests'
// stand-in for the simulations): f(params, replicate) -> response values. Deterministic.
#pragma once

#include <functional>

#include "calibrate/model.h"

namespace rheo::calibrate {

class AnalyticModel : public CalibrationModel {
public:
    using Function = std::function<std::map<std::string, double>(const std::vector<double>& params, int replicate)>;
    AnalyticModel(Function f, int replicates) : f_(std::move(f)), replicates_(replicates) {}

    std::vector<PointRuns> evaluate(int round, const std::vector<std::vector<double>>& points) override {
        ++calls_;
        if (stop_at_round_ >= 0 && round >= stop_at_round_) throw Interrupted{};
        std::vector<PointRuns> out;
        for (const auto& p : points) {
            PointRuns runs;
            for (int r = 0; r < replicates_; ++r)
                for (const auto& [k, v] : f_(p, r)) runs[k].push_back(v);
            out.push_back(std::move(runs));
        }
        return out;
    }
    // Throw Interrupted from round `r` on (tests of resume).
    void stop_at_round(int r) { stop_at_round_ = r; }
    int calls() const { return calls_; }

private:
    Function f_;
    int replicates_;
    int stop_at_round_ = -1;
    int calls_ = 0;
};

}  // namespace rheo::calibrate
