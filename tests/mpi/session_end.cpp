// Two ranks end while messages between them are still unread (run under mpirun -np 2 by
// tests/integration/mpi_session_end.sh). Each sends the other a message far over the
// shared-memory eager limit, which moves only while its receiver reads, and neither asks for
// it. Without the goodbyes of MpiSession's end, each sender waited in MPI_Wait for a receiver
// that was itself in MPI_Finalize waiting for the sender: both hung for good (seen at the end of
// a pipelined sampling phase, a worker's last chunk results unread). Exit 0 on both ranks.
#include <cstdint>
#include <cstdio>

#include "bolt/cluster/mpi_session.hpp"

int main()
{
    auto session = bolt::MpiSession::fromEnvironment();
    if (!session || !*session)
    {
        std::fprintf(stderr, "session_end: not started by mpirun with 2 ranks\n");
        return 2;
    }
    bolt::Peers &peers = (*session)->peers();
    const int other = peers.rank() == 0 ? 1 : 0;
    peers.send(other, 99, bolt::Bytes(std::size_t(8) << 20, static_cast<std::uint8_t>(peers.rank())));
    const int rank = peers.rank();
    session = bolt::Result<std::unique_ptr<bolt::MpiSession>>(std::unique_ptr<bolt::MpiSession>());  // ends MPI
    std::printf("session_end: rank %d ended\n", rank);
    return 0;
}
