// study_model.h: the calibration model that simulates: each round is a study (study/) of the
// base case in DIR/rounds/rNNN/, a "list" design of the round's points, `replicates` cases per
// point with the study's common seeds derive_seed(seed, 0, r) (replicate r of every point of
// every round fills the same random bed), run by the study runner: --jobs child processes, shared
// beds where the parameters do not change the bed (docs/studies.md "Shared beds"), resume of an
// interrupted round (its unfinished cases only; a case with a checkpoint continues from it).
// The responses of a point are the summary.json numbers of its complete cases: the study's
// response keys, the targets' and the calibration's candidates (NaN where a case failed).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "calibrate/calibration_file.h"
#include "calibrate/model.h"
#include "study/study_file.h"

namespace rheo::calibrate {

struct StudyModelOptions {
    std::string dir;          // the calibration directory
    int jobs = 1;
    int threads_per_job = 1;
    bool quiet = false;
    std::string max_memory;
    std::string exe;          // "" = this executable
};

class StudyModel : public CalibrationModel {
public:
    StudyModel(const CalibrationSpec& spec, StudyModelOptions options);
    std::vector<PointRuns> evaluate(int round, const std::vector<std::vector<double>>& points) override;

    // The study of one round (validated through the case reader: InputError naming the point).
    study::Study round_study(int round, const std::vector<std::vector<double>>& points) const;

    // Beds of rounds 0 .. round-1 to reuse (docs/calibration.md "Beds"): per bed group (the
    // bed-relevant --set entries, run.seed included) the first complete case that wrote
    // bed_settled.csv, read from the rounds' study directories (so the same after --resume).
    // Empty with reuse_beds = false.
    std::vector<std::pair<std::string, std::string>> earlier_beds(int round) const;

private:
    CalibrationSpec spec_;
    StudyModelOptions opt_;
    bool fill_cohesion_ = true;
    std::vector<std::string> responses_;
};

}  // namespace rheo::calibrate
