// mpi_dispatch.cpp: see mpi_dispatch.h.
#include "study/mpi_dispatch.h"

#include <chrono>
#include <cstdlib>
#include <iostream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>

#include "core/error.h"
#include "core/stop_flag.h"
#include "study/study_dir.h"

#ifdef RHEO_HAVE_MPI
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace rheo::study {

#ifdef RHEO_HAVE_MPI
namespace {

int env_int(const char* name) {
    const char* v = std::getenv(name);
    return v ? std::atoi(v) : 0;
}

}  // namespace
#endif

bool mpi_world_launched() {
#ifdef RHEO_HAVE_MPI
    // OpenMPI's mpirun, then PMI-based launchers (MPICH, Slurm srun).
    return env_int("OMPI_COMM_WORLD_SIZE") > 1 || env_int("PMI_SIZE") > 1 || env_int("PMIX_SIZE") > 1;
#else
    return false;
#endif
}

#ifndef RHEO_HAVE_MPI

MpiSession::MpiSession() = default;
MpiSession::~MpiSession() = default;
int run_study_on_ranks(const Study& st, const StudyRunOptions& opt) { return run_study(st, opt); }
void announce_study(const std::string&, bool) {}
std::optional<std::string> wait_for_study() { return std::nullopt; }
void mpi_abort(int code) { std::exit(code); }
int run_study_mpi(const Study& st, const StudyRunOptions& opt) { return run_study(st, opt); }

#else

namespace {

constexpr int kRequest = 1, kReply = 2, kStudyText = 3, kStudyEnd = 4;
constexpr int kReplyWait = -1, kReplyDone = -2;
bool g_serialized = false;  // MPI_THREAD_SERIALIZED provided (else one job slot per rank)

// A job slot on a worker rank: asks rank 0 over MPI (one message exchange at a time).
class RemoteSource : public CaseSource {
public:
    explicit RemoteSource(std::mutex& mpi_mu) : mu_(mpi_mu) {}
    Assignment next() override {
        int msg[2] = {last_, last_bed_};
        int reply[2] = {0, -1};
        {
            std::lock_guard<std::mutex> lock(mu_);
            MPI_Send(msg, 2, MPI_INT, 0, kRequest, MPI_COMM_WORLD);
            MPI_Recv(reply, 2, MPI_INT, 0, kReply, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        }
        last_ = -1;
        if (reply[0] == kReplyDone) {
            left_ = true;  // rank 0 counted this slot out
            return {Assignment::kDone, -1, -1};
        }
        if (reply[0] == kReplyWait) return {Assignment::kWait, -1, -1};
        return {Assignment::kCase, reply[0], reply[1]};
    }
    // Reported with the next request.
    void done(int case_index, bool bed_written) override {
        last_ = case_index;
        last_bed_ = bed_written ? 1 : 0;
    }
    // An interrupted slot tells rank 0 it is leaving (with the case it finished last).
    void leave() {
        if (left_) return;
        left_ = true;
        int msg[2] = {last_, -2};  // -2: no more requests from this slot
        std::lock_guard<std::mutex> lock(mu_);
        MPI_Send(msg, 2, MPI_INT, 0, kRequest, MPI_COMM_WORLD);
    }
    bool left_ = false;

private:
    std::mutex& mu_;
    int last_ = -1, last_bed_ = 0;
};

// Rank 0: answers requests until every remote slot has been told "done" (or has left). Polls
// (MPI_Iprobe, 2 ms sleeps) rather than blocking in MPI_Recv, which spins a core in OpenMPI.
void serve(CaseQueue& queue, int remote_slots) {
    int open = remote_slots;
    while (open > 0) {
        int flag = 0;
        MPI_Status st;
        MPI_Iprobe(MPI_ANY_SOURCE, kRequest, MPI_COMM_WORLD, &flag, &st);
        if (!flag) {
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
            continue;
        }
        int msg[2];
        MPI_Recv(msg, 2, MPI_INT, st.MPI_SOURCE, kRequest, MPI_COMM_WORLD, &st);
        if (msg[0] >= 0) queue.done(msg[0], msg[1] == 1);
        if (msg[1] == -2) {  // the slot left (interrupted)
            --open;
            continue;
        }
        if (g_stop_requested.load()) queue.stop();
        const Assignment a = queue.next();
        int reply[2] = {a.kind == Assignment::kCase ? a.case_index
                                                    : (a.kind == Assignment::kWait ? kReplyWait : kReplyDone),
                        a.bed_source};
        MPI_Send(reply, 2, MPI_INT, st.MPI_SOURCE, kReply, MPI_COMM_WORLD);
        if (a.kind == Assignment::kDone) --open;
    }
}

}  // namespace

MpiSession::MpiSession() {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
    g_serialized = provided >= MPI_THREAD_SERIALIZED;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() { MPI_Finalize(); }

void mpi_abort(int code) {
    MPI_Abort(MPI_COMM_WORLD, code);
    std::exit(code);  // (MPI_Abort does not return)
}

void announce_study(const std::string& text, bool end) {
    int size = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    for (int r = 1; r < size; ++r) {
        if (end) MPI_Send(nullptr, 0, MPI_CHAR, r, kStudyEnd, MPI_COMM_WORLD);
        else MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, r, kStudyText, MPI_COMM_WORLD);
    }
}

std::optional<std::string> wait_for_study() {
    for (;;) {
        int flag = 0;
        MPI_Status st;
        MPI_Iprobe(0, kStudyEnd, MPI_COMM_WORLD, &flag, &st);
        if (flag) {
            MPI_Recv(nullptr, 0, MPI_CHAR, 0, kStudyEnd, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
            return std::nullopt;
        }
        MPI_Iprobe(0, kStudyText, MPI_COMM_WORLD, &flag, &st);
        if (flag) {
            int n = 0;
            MPI_Get_count(&st, MPI_CHAR, &n);
            std::string text(static_cast<std::size_t>(n), '\0');
            MPI_Recv(text.data(), n, MPI_CHAR, 0, kStudyText, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
            return text;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
}

int run_study_on_ranks(const Study& st, const StudyRunOptions& opt) {
    int rank = 0, size = 1;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    StudyRunOptions o = opt;
    if (!g_serialized) o.jobs = 1;  // one slot per worker rank then
    int jobs_all[1] = {o.jobs};
    MPI_Bcast(jobs_all, 1, MPI_INT, 0, MPI_COMM_WORLD);

    int prepared = 1;
    std::string error;
    StudyLocks locks;  // rank 0 holds them for the whole study
    if (rank == 0) {
        try {
            locks = lock_and_prepare_study_dir(st, o);
        } catch (const InputError& e) {
            error = e.what();
            prepared = 0;
        }
    }
    MPI_Bcast(&prepared, 1, MPI_INT, 0, MPI_COMM_WORLD);
    if (!prepared) {
        if (rank == 0) throw InputError(error);
        return kExitBadInput;
    }

    if (rank == 0) {
        if (!o.quiet)
            std::cerr << fmt::format("study '{}': {} cases over {} MPI ranks x {} job slots\n", st.name,
                                     st.cases.size(), size, o.jobs);
        CaseQueue queue(st, unfinished_cases(st, o), finished_beds(st, o.out_dir));
        QueueSource local(queue);
        std::vector<std::thread> slots;
        for (int j = 0; j < o.jobs; ++j) slots.emplace_back([&] { work_loop(st, o, local, "[rank 0] "); });
        watch_interrupts([&] { queue.stop(); }, [&] {
            serve(queue, (size - 1) * jobs_all[0]);
            for (auto& t : slots) t.join();
        });
        return finish_study(st, o);
    }
    std::mutex mpi_mu;
    std::vector<RemoteSource> sources;
    sources.reserve(static_cast<std::size_t>(jobs_all[0]));
    for (int j = 0; j < jobs_all[0]; ++j) sources.emplace_back(mpi_mu);
    std::vector<std::thread> slots;
    const std::string label = fmt::format("[rank {}] ", rank);
    for (int j = 0; j < jobs_all[0]; ++j)
        slots.emplace_back([&, j] {
            work_loop(st, o, sources[j], label);
            // Interrupted (not told "done"): say so, so that rank 0 stops waiting for us.
            if (g_stop_requested.load()) sources[j].leave();
        });
    watch_interrupts([] {}, [&] {
        for (auto& t : slots) t.join();
    });
    return g_stop_requested.load() ? kExitInterrupted : kExitOk;
}

int run_study_mpi(const Study& st, const StudyRunOptions& opt) {
    const MpiSession session;
    return run_study_on_ranks(st, opt);
}

#endif

}  // namespace rheo::study
