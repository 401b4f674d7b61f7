// SPDX-License-Identifier: GPL-3.0-or-later
// A sweep over MPI ranks (mpirun -np N railnoise sweep STUDY, or srun under Slurm): rank 0 is the
// manager and hands out points one at a time to whichever rank asks (dynamic: a slow point does
// not hold up the others); it also runs points itself on a second thread, so that N ranks run N
// points at a time. Only rank 0's main thread calls MPI (MPI_THREAD_FUNNELED), and it waits by
// polling with a short sleep, not in a busy MPI_Recv, so that its own point keeps its core.
// Every rank reads the study and makes the same points; a worker runs a point into the shared
// sweep folder (records and all) and sends back its outcome; rank 0 writes the tables from the
// folders, as a serial sweep does. Built only into the executable (RAILNOISE_HAVE_MPI).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "railnoise/sweep/runner.hpp"

namespace railnoise::sweep::mpi {

// Whether an MPI launcher started this process (OpenMPI's mpirun, PMIx or PMI under srun).
bool launched();

class Session {
 public:
  Session(int& argc, char**& argv);  // MPI_Init_thread(FUNNELED)
  ~Session();                        // MPI_Finalize
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  int rank_ = 0, size_ = 1;
};

// Rank 0: the scheduler for run_sweep (its own points on a second thread, the others' by
// message). message(text) reports the points the other ranks finish.
Scheduler manager(const Session& s, const std::function<void(const std::string&)>& message);
// Rank 0, when it stops before or without scheduling (an input error): tells the workers to end.
void release_workers(const Session& s);
// Ranks 1..N-1: asks rank 0 for points until told to stop; runs them with run_point.
void worker(const Session& s, const Study& study, const std::vector<Point>& points, const std::string& dir);

}  // namespace railnoise::sweep::mpi
