#pragma once

#include "farm/farm_job.h"

namespace glint {

// One MPI process of a farm (`mpirun -n R glint … --mpi`): rank 0 hands out chunks of a job's
// shares to every rank, itself included (a worker thread beside the coordinator), collects
// what they send back and notices ranks that die or stop answering (docs/farm.md).
class MpiFarm {
  public:
    MpiFarm();  // MPI_Init_thread; throws InputError without MPI_THREAD_MULTIPLE
    ~MpiFarm();
    MpiFarm(const MpiFarm&) = delete;
    MpiFarm& operator=(const MpiFarm&) = delete;

    int rank() const { return rank_; }
    int size() const { return size_; }
    // Processes of this job on this machine (for the default thread count).
    int local_size() const;
    // Ends every rank of the job with `status` (mpirun's exit status).
    [[noreturn]] void abort(int status);

    // Every rank calls it with the same job (collect and stop_requested are rank 0's). Rank 0
    // returns when every share is collected, the job is stopped, or a rank reports an error
    // (thrown as InputError); the others when rank 0 says so. A lost rank's chunk goes to the
    // others.
    FarmReport run(const FarmJob& job, const FarmOptions& options);

  private:
    FarmReport coordinate(const FarmJob& job, const FarmOptions& options);
    void work(const FarmJob& job, double timeout);
    int rank_ = 0, size_ = 1;
};

}  // namespace glint
