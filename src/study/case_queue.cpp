// case_queue.cpp: see case_queue.h.
#include "study/case_queue.h"

#include <filesystem>

#include "study/study_dir.h"

namespace rheo::study {

CaseQueue::CaseQueue(const Study& st, std::vector<int> todo, const std::vector<int>& finished_beds)
    : st_(st), pending_(std::move(todo)) {
    for (int i : finished_beds) bed_of_.emplace(st_.cases[i].bed_key, i);
    for (std::size_t e = 0; e < st_.earlier_beds.size(); ++e)
        bed_of_.emplace(st_.earlier_beds[e].first, -2 - static_cast<int>(e));
}

std::string bed_file_of(const Study& st, const std::string& study_dir, int bed_source) {
    if (bed_source >= 0)
        return (std::filesystem::path(case_dir(study_dir, st.cases[static_cast<std::size_t>(bed_source)])) /
                "bed_settled.csv")
            .string();
    if (bed_source <= -2) return st.earlier_beds[static_cast<std::size_t>(-2 - bed_source)].second;
    return {};
}

Assignment CaseQueue::next() {
    std::lock_guard<std::mutex> lock(mu_);
    if (stopped_ || (pending_.empty() && running_ == 0)) return {Assignment::kDone, -1, -1};
    for (auto it = pending_.begin(); it != pending_.end(); ++it) {
        const int i = *it;
        const std::string& key = st_.cases[i].bed_key;
        Assignment a{Assignment::kCase, i, -1};
        if (st_.reuse_beds) {
            if (auto b = bed_of_.find(key); b != bed_of_.end()) a.bed_source = b->second;
            else if (leader_of_.count(key)) continue;  // its bed is being prepared
            else leader_of_[key] = i;
        }
        pending_.erase(it);
        ++running_;
        return a;
    }
    return {pending_.empty() ? Assignment::kDone : Assignment::kWait, -1, -1};
}

void CaseQueue::done(int case_index, bool bed_written) {
    std::lock_guard<std::mutex> lock(mu_);
    --running_;
    const std::string& key = st_.cases[case_index].bed_key;
    auto l = leader_of_.find(key);
    if (l != leader_of_.end() && l->second == case_index) {
        leader_of_.erase(l);
        if (bed_written) bed_of_.emplace(key, case_index);
    }
}

void CaseQueue::stop() {
    std::lock_guard<std::mutex> lock(mu_);
    stopped_ = true;
}

}  // namespace rheo::study
