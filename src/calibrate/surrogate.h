// surrogate.h: the Gaussian-process surrogate of one response over the calibration's mapped
// parameters u in [0,1]^d (stats/gaussian_process.h), from the points simulated so far.
//
// Per point i with r_i >= 1 valid replicates: y_i their mean, v_i = s^2 / r_i with s^2 the
// replicates' sample variance pooled over every point with r_i >= 2 (0 when there is none): a
// per-point variance of 2 or 3 replicates has too few degrees of freedom to weight points by.
// The GP is fitted to the standardised means
// (y - mean(y)) / sd(y) with v_i / sd(y)^2 as known noise and a fitted nugget (Matern 5/2, 8
// starts, seeded). replicate_variance() is the variance of one simulated value about the mean:
// the pooled sample variance of the points with r_i >= 2, or the fitted nugget (in response
// units) when no point has two replicates.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "calibrate/model.h"
#include "stats/gaussian_process.h"

namespace rheo::calibrate {

class ResponseSurrogate {
public:
    // nullopt when fewer than 3 points give the response, or it is constant over them.
    static std::optional<ResponseSurrogate> fit(const Eigen::MatrixXd& u, const std::vector<PointRuns>& runs,
                                                const std::string& response, std::uint64_t seed);

    struct Prediction {
        double mean;       // response units
        double variance;   // of the surrogate's mean, response units squared
    };
    Prediction predict(const Eigen::VectorXd& u) const;
    // d mean / d u_j by central differences (one-sided at the box's faces).
    Eigen::VectorXd gradient(const Eigen::VectorXd& u) const;

    double replicate_variance() const { return replicate_var_; }
    const std::string& response() const { return response_; }
    int points() const { return static_cast<int>(y_.size()); }
    const stats::GpHyper& hyper() const { return gp_->hyper(); }
    double shift() const { return shift_; }
    double scale() const { return scale_; }

    // The "kriging believer": this surrogate with one more point at u whose value is the current
    // prediction (hyperparameters kept), so that a batch's next proposal avoids u.
    ResponseSurrogate believer(const Eigen::VectorXd& u) const;

private:
    ResponseSurrogate() = default;
    std::string response_;
    Eigen::MatrixXd x_;
    Eigen::VectorXd y_, noise_;   // standardised
    double shift_ = 0, scale_ = 1, replicate_var_ = 0;
    std::shared_ptr<const stats::GaussianProcess> gp_;
};

}  // namespace rheo::calibrate
