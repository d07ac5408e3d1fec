// study_model.h: the calibration model that simulates: each round is a study (study/) of the
// base case in DIR/rounds/rNNN/, a "list" design of the round's points, `replicates` cases per
// point with the study's common seeds derive_seed(seed, 0, r) (replicate r of every point of
// every round fills the same random bed), run by the study runner: --jobs child processes, shared
// beds where the parameters do not change the bed (docs/studies.md "Shared beds"), resume of an
// interrupted round (its unfinished cases only; a case with a checkpoint continues from it).
// The responses of a point are the summary.json numbers of its complete cases: the study's
// response keys, the targets' and the calibration's candidates (NaN where a case failed).
//
// On a cluster (docs/calibration.md "Clusters"):
// - MPI (`mpi`, on rank 0 of an MpiSession): each round's study is announced to the other ranks
//   (its round, points and earlier beds as JSON) and run by every rank (run_study_on_ranks); the
//   other ranks call serve_mpi_rounds(), which runs the announced rounds until the end message.
// - Shards (`shard_count` > 1): every shard computes the same calibration; of each round it runs
//   the cases with index % N == I (study --shard), then waits, polling the round's case statuses
//   every `shard_poll_s`, until every case is final. A shard whose cases are not final and whose
//   calibration lock (DIR/.rheodem-shard-J-of-N.lock) no process holds for `shard_takeover_s` is
//   taken over: its lock taken and kept, its cases of this and every later round run here. After
//   `shard_wait_s` of one round's waiting, Interrupted with a message (exit 130; --resume).
#pragma once

#include <set>
#include <string>
#include <utility>
#include <vector>

#include "calibrate/calibration_file.h"
#include "calibrate/model.h"
#include "io/run_directory.h"
#include "study/run_study.h"
#include "study/study_file.h"

namespace rheo::calibrate {

struct StudyModelOptions {
    std::string dir;          // the calibration directory
    int jobs = 1;
    int threads_per_job = 1;
    bool quiet = false;
    std::string max_memory;
    std::string exe;          // "" = this executable
    bool mpi = false;         // rank 0 of an MpiSession with other ranks
    int shard_index = 0, shard_count = 1;
    double shard_takeover_s = 600;   // --shard-takeover
    double shard_wait_s = 86400;     // --shard-wait
    double shard_poll_s = 0.25;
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

    // Ranks > 0 of an MPI calibration: runs each round rank 0 announces, until its end message.
    void serve_mpi_rounds();
    // Rank 0 of an MPI calibration with other ranks (set after MPI is initialised).
    void set_mpi(bool on) { opt_.mpi = on; }

private:
    study::StudyRunOptions run_options(int round) const;
    void run_sharded(const study::Study& st, study::StudyRunOptions ro, int round);

    CalibrationSpec spec_;
    StudyModelOptions opt_;
    std::set<int> shards_;                // the shards this process runs (its own, taken over)
    std::vector<DirectoryLock> taken_;    // the calibration locks of the shards taken over
    bool fill_cohesion_ = true;
    std::vector<std::string> responses_;
};

}  // namespace rheo::calibrate
