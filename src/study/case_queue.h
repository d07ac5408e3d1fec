// case_queue.h: the work queue of a study run, shared by the local job slots and the MPI
// dispatcher. Hands out unfinished cases in study order and implements bed reuse: the first
// case of a bed group (cases with the same Case::bed_key) runs in full and its bed_settled.csv
// becomes the --from-bed of the group's other cases; while it runs they wait (other groups
// proceed). A group whose leader failed or left no bed lets its next case fill the bed itself.
// Thread-safe.
#pragma once

#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "study/study_file.h"

namespace rheo::study {

struct Assignment {
    enum Kind { kCase, kWait, kDone } kind = kDone;
    int case_index = -1;
    int bed_source = -1;  // case whose bed_settled.csv to start from, -1: fill, <= -2: the
                          // study's earlier_beds[-2 - bed_source]
};

// The bed file of an assignment's bed_source ("" for -1): a case's DIR/cases/<id>/bed_settled.csv
// or an earlier bed's path.
std::string bed_file_of(const Study& st, const std::string& study_dir, int bed_source);

class CaseQueue {
public:
    // `todo`: indices of the cases to run (in order); `finished_beds`: finished cases of the
    // study whose bed file exists (bed sources from an earlier, interrupted run).
    CaseQueue(const Study& st, std::vector<int> todo, const std::vector<int>& finished_beds);

    Assignment next();
    // A case has ended; `bed_written`: its bed_settled.csv exists.
    void done(int case_index, bool bed_written);
    // Stop handing out cases (interrupt): next() returns kDone from now on.
    void stop();

private:
    const Study& st_;
    std::vector<int> pending_;
    std::map<std::string, int> bed_of_;      // bed_key -> case whose bed is ready
    std::map<std::string, int> leader_of_;   // bed_key -> case running as the group's leader
    int running_ = 0;
    bool stopped_ = false;
    std::mutex mu_;
};

}  // namespace rheo::study
