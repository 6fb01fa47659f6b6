#pragma once
// Messages between the processes (ranks) of one build: the transport the distributed build
// (bolt/spanner/builder.hpp, "Ranks") is written against, so that it stays free of MPI. The MPI
// implementation is in the cluster module (bolt/cluster/mpi_session.hpp); makeLocalPeers gives
// in-process ranks for tests.
//
// Contract: messages from one rank to another arrive in the order they were sent; a message is
// a tag and bytes (no size limit beyond memory); send never waits for the receiver. Not thread
// safe: one thread of each rank makes every call (the ranks' worker threads never do).
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace bolt
{
using Bytes = std::vector<std::uint8_t>;

/// The tag of a message receive() makes up when a message from `source` broke off half-way (the
/// rank died while sending it): the source is to be treated as lost.
constexpr int kTagPeerLost = -1;

struct PeerMessage
{
    int source = -1;
    int tag = 0;
    Bytes bytes;
};

class Peers
{
public:
    virtual ~Peers() = default;
    /// This process's rank in [0, size()); rank 0 leads.
    virtual int rank() const = 0;
    virtual int size() const = 0;
    /// Queues `bytes` for rank `dest` and returns at once (tag >= 0).
    virtual void send(int dest, int tag, Bytes bytes) = 0;
    /// The next message from any rank, waiting at most timeoutSeconds for one (0: only looks);
    /// nullopt when none came in time.
    virtual std::optional<PeerMessage> receive(double timeoutSeconds) = 0;
    /// Asked while a message is arriving: true gives up on one that has stalled for a second (a
    /// stop signal came, and the sender may be dead), as receive() does after 30 s anyway.
    virtual void setInterrupt(std::function<bool()> interrupt) { (void)interrupt; }
    /// Bytes of the messages sent and received so far.
    virtual std::uint64_t bytesSent() const = 0;
    virtual std::uint64_t bytesReceived() const = 0;
};

/// n ranks in one process (for tests): element r is rank r; each may be used from its own thread.
/// Every rank's object must outlive the others' last call.
std::vector<std::unique_ptr<Peers>> makeLocalPeers(int n);
}  // namespace bolt
