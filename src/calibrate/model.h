// model.h: what the calibrator calls to simulate: one round of points in, the responses of
// every replicate out. Two implementations: StudyModel (study_model.h: real cases through the
// study runner) and AnalyticModel (analytic_model.h: a cheap function, for the tests).
#pragma once

#include <map>
#include <string>
#include <vector>

namespace rheo::calibrate {

// The responses of one point: response name -> one value per replicate (NaN where a replicate
// failed or did not give the response).
using PointRuns = std::map<std::string, std::vector<double>>;

class CalibrationModel {
public:
    virtual ~CalibrationModel() = default;
    // Simulates round `round` (0 = the start design; the verification round is last) at `points`
    // (parameter values, one row per point, in [[parameters]] order). Throws Interrupted when
    // stopped (the calibration is resumed later), InputError for a bad case.
    virtual std::vector<PointRuns> evaluate(int round, const std::vector<std::vector<double>>& points) = 0;
};

// Thrown by a model stopped on SIGINT/SIGTERM (exit 130; --resume continues), a case's I/O
// error (exit 4) or a shard that waited too long for the others (exit 130, with a message).
struct Interrupted {
    int exit_code = 130;
    std::string message;  // "" = the usual line
};

}  // namespace rheo::calibrate
