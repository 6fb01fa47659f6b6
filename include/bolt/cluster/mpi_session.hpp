#pragma once
// MPI, behind one module: the ranks of one `bolt build` started by mpirun or srun --mpi=pmix.
// Only this module includes mpi.h. A process not started by an MPI launcher (no launcher
// variables in its environment) never initialises MPI: it is one rank, as before clusters.
#include <memory>
#include <string>

#include "bolt/util/peers.hpp"
#include "bolt/util/status.hpp"

namespace bolt
{
class MpiSession
{
public:
    /// Initialises MPI when an MPI launcher started this process and it has more than one rank;
    /// null otherwise (one rank: nothing to talk to). An error when the launch cannot work, e.g.
    /// srun started several tasks without an MPI plugin, so each would think it is alone.
    static Result<std::unique_ptr<MpiSession>> fromEnvironment();
    /// Finalises MPI (every rank must get here; see abort otherwise).
    ~MpiSession();
    MpiSession(const MpiSession &) = delete;
    MpiSession &operator=(const MpiSession &) = delete;

    Peers &peers();
    /// Ends every rank of the job at once with `code` (MPI_Abort): for a rank that is lost or
    /// hung, which a normal end would wait for forever. Does not return.
    [[noreturn]] void abort(int code);
    /// The processor name of this rank (MPI_Get_processor_name).
    std::string host() const;

private:
    MpiSession();
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

/// True when the environment says an MPI launcher started this process with more than one
/// process (mpirun, srun --mpi=pmix): OMPI_COMM_WORLD_SIZE, PMIX_RANK with SLURM_NTASKS, PMI_SIZE.
bool launchedByMpi();
}  // namespace bolt
