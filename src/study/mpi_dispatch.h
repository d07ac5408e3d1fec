// mpi_dispatch.h: `mpirun -np N rheodem study ...` and `mpirun -np N rheodem calibrate ...`:
// dynamic case distribution over MPI ranks.
//
// Rank 0 prepares the study directory and owns the CaseQueue; its main thread only answers
// requests while its own --jobs slots take cases from the queue directly. Every other rank runs
// --jobs slots that ask rank 0 for a case (tag kRequest, carrying the case they just finished),
// run it as a child process (case_runner.h) and ask again; rank 0 answers with a case and its
// bed source, "wait" (the case's bed is being prepared) or "done". Cases are written to the
// shared study directory (one file system on every node). At the end rank 0 collects the
// results. Built only with RHEO_HAVE_MPI; without it mpi_world_launched() is false.
//
// In three parts, so that one process can run several studies (a calibration's rounds):
// MpiSession (MPI_Init_thread / MPI_Finalize, once per process), run_study_on_ranks (one study,
// every rank taking part) and, between studies, announce_study / wait_for_study (rank 0 sends the
// next study's description, an opaque text, to every other rank; the workers wait for it without
// spinning, and an end message lets them return).
#pragma once

#include <optional>
#include <string>

#include "study/run_study.h"
#include "study/study_file.h"

namespace rheo::study {

// True when this process was started by mpirun/srun with more than one rank (and MPI is
// built in).
bool mpi_world_launched();

// MPI initialised for the life of the object (MPI_THREAD_SERIALIZED asked for) and finalised at
// its end. One per process (MPI allows a single initialisation). Without RHEO_HAVE_MPI: rank 0
// of 1.
class MpiSession {
public:
    MpiSession();
    ~MpiSession();
    MpiSession(const MpiSession&) = delete;
    MpiSession& operator=(const MpiSession&) = delete;
    int rank() const { return rank_; }
    int size() const { return size_; }

private:
    int rank_ = 0, size_ = 1;
};

// One study run by every rank of an MpiSession (call on every rank with the same study): rank 0
// prepares the directory (InputError there, after the other ranks were told: they return
// kExitBadInput) and returns the study's exit code (finish_study); the others return 0, or 130
// when interrupted.
int run_study_on_ranks(const Study& st, const StudyRunOptions& opt);

// Rank 0: sends `text` (the next study's description) to every other rank; with end = true the
// message that lets them stop waiting (text ignored).
void announce_study(const std::string& text, bool end = false);
// Ranks > 0: waits (polling every 50 ms, no busy wait) for rank 0's next announcement; nullopt
// for the end message.
std::optional<std::string> wait_for_study();

// Ends every rank at once (MPI_Abort) with `code`: for a rank that cannot go on while the others
// wait for it in a collective call. Without RHEO_HAVE_MPI: std::exit(code).
[[noreturn]] void mpi_abort(int code);

// The MPI run of `rheodem study` (call only when mpi_world_launched()): an MpiSession around
// run_study_on_ranks; returns the exit code of this rank (2 for a directory rank 0 refused).
int run_study_mpi(const Study& st, const StudyRunOptions& opt);

}  // namespace rheo::study
