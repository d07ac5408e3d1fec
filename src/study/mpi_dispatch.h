// mpi_dispatch.h: `mpirun -np N rheodem study ...`: dynamic case distribution over MPI ranks.
//
// Rank 0 prepares the study directory and owns the CaseQueue; its main thread only answers
// requests while its own --jobs slots take cases from the queue directly. Every other rank runs
// --jobs slots that ask rank 0 for a case (tag kRequest, carrying the case they just finished),
// run it as a child process (case_runner.h) and ask again; rank 0 answers with a case and its
// bed source, "wait" (the case's bed is being prepared) or "done". Cases are written to the
// shared study directory (one file system on every node). At the end rank 0 collects the
// results. Built only with RHEO_HAVE_MPI; without it mpi_world_launched() is false.
#pragma once

#include "study/run_study.h"
#include "study/study_file.h"

namespace rheo::study {

// True when this process was started by mpirun/srun with more than one rank (and MPI is
// built in).
bool mpi_world_launched();

// The MPI run (call only when mpi_world_launched()); returns the exit code of this rank.
int run_study_mpi(const Study& st, const StudyRunOptions& opt);

}  // namespace rheo::study
