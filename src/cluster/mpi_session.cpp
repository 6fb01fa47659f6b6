#include "bolt/cluster/mpi_session.hpp"

// The C API only (OpenMPI would pull its deprecated C++ bindings, a library we do not link).
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <chrono>
#include <cstring>
#include <cstdlib>
#include <list>
#include <memory>
#include <vector>
#include <thread>

namespace bolt
{
namespace
{
/// How long a rank waits at the end for its partners' goodbyes (MpiSession::~MpiSession).
constexpr double kCloseSeconds = 20;

long envCount(const char *name)
{
    const char *v = std::getenv(name);
    if (!v || !*v)
        return -1;
    char *end = nullptr;
    const long n = std::strtol(v, &end, 10);
    return end && *end == '\0' ? n : -1;
}

class MpiPeers final : public Peers
{
public:
    MpiPeers()
    {
        MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
        MPI_Comm_size(MPI_COMM_WORLD, &size_);
    }
    ~MpiPeers() override
    {
        // After a close that timed out, MPI may still read the buffers of sends in flight: they
        // are left to the end of the process.
        if (!pending_.empty())
            new std::list<Pending>(std::move(pending_));  // NOLINT: deliberately never freed
    }
    /// Ends the conversation with `partners`: tells each that nothing more comes from here, then
    /// reads (and drops) what they still send until each has said the same and every send of ours
    /// has gone. Both sides must keep reading to the end: a large message moves only while its
    /// receiver reads, so a rank that went into MPI_Finalize with a worker's result unread left
    /// that worker waiting in MPI_Wait, and itself waiting for the worker, forever. False when
    /// that took over `seconds` (a partner dead or hung): then MPI_Finalize would hang too.
    bool close(const std::vector<int> &partners, double seconds)
    {
        std::vector<char> waiting(static_cast<std::size_t>(size_), 0);
        std::size_t missing = 0;
        for (int r : partners)
        {
            post(r, kByeTag, Bytes{});
            waiting[static_cast<std::size_t>(r)] = 1;
            ++missing;
        }
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
        while (missing > 0 || !pending_.empty())
        {
            progressSends();
            int flag = 0;
            MPI_Status st;
            MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
            if (flag)
            {
                const PeerMessage m = take(st);
                auto &w = waiting[static_cast<std::size_t>(m.source)];
                if ((m.tag == kByeTag || m.tag == kTagPeerLost) && w)
                {
                    w = 0;
                    --missing;
                }
                continue;
            }
            if (std::chrono::steady_clock::now() >= deadline)
                return false;
            std::this_thread::yield();
        }
        return true;
    }
    int rank() const override { return rank_; }
    int size() const override { return size_; }
    void send(int dest, int tag, Bytes bytes) override
    {
        // A message over 2 GiB (MPI counts are int) goes as a header and parts of at most 1 GiB.
        constexpr std::size_t kPart = std::size_t(1) << 30;
        sent_ += bytes.size();
        if (bytes.size() <= kPart)
        {
            post(dest, tag, std::move(bytes));
            return;
        }
        const std::uint64_t total = bytes.size();
        Bytes header(sizeof total);
        std::memcpy(header.data(), &total, sizeof total);
        post(dest, kPartsTag, std::move(header));
        post(dest, tag, Bytes{});  // the real tag, then the parts
        for (std::size_t off = 0; off < bytes.size(); off += kPart)
            post(dest, kPartsTag,
                 Bytes(bytes.begin() + static_cast<std::ptrdiff_t>(off),
                       bytes.begin() + static_cast<std::ptrdiff_t>(std::min(bytes.size(), off + kPart))));
    }
    std::optional<PeerMessage> receive(double timeoutSeconds) override
    {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeoutSeconds);
        auto pause = std::chrono::microseconds(0);
        for (;;)
        {
            progressSends();
            int flag = 0;
            MPI_Status st;
            MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
            if (flag)
                return take(st);
            if (std::chrono::steady_clock::now() >= deadline)
                return std::nullopt;
            // Poll with a growing pause (to 1 ms): MPI's own blocking waits spin a core, which an
            // oversubscribed node (more ranks than cores) cannot spare. But while a send of ours is
            // in flight, only yield: a large message moves in fragments, each needing a call here
            // (with the pause, a 10 kB result took milliseconds to leave).
            if (!pending_.empty())
            {
                std::this_thread::yield();
                continue;
            }
            std::this_thread::sleep_for(pause);
            pause = std::min(std::chrono::microseconds(1000), pause + std::chrono::microseconds(20));
        }
    }
    std::uint64_t bytesSent() const override { return sent_; }
    std::uint64_t bytesReceived() const override { return received_; }
    void setInterrupt(std::function<bool()> interrupt) override { interrupt_ = std::move(interrupt); }

private:
    static constexpr int kPartsTag = 32000;
    static constexpr int kByeTag = 32001;
    std::function<bool()> interrupt_;
    std::vector<std::unique_ptr<Bytes>> abandoned_;
    struct Pending
    {
        Bytes bytes;
        MPI_Request request;
    };
    void post(int dest, int tag, Bytes bytes)
    {
        pending_.push_back(Pending{std::move(bytes), MPI_REQUEST_NULL});
        Pending &p = pending_.back();
        MPI_Isend(p.bytes.data(), static_cast<int>(p.bytes.size()), MPI_BYTE, dest, tag, MPI_COMM_WORLD, &p.request);
    }
    void progressSends()
    {
        for (auto it = pending_.begin(); it != pending_.end();)
        {
            int done = 0;
            MPI_Test(&it->request, &done, MPI_STATUS_IGNORE);
            it = done ? pending_.erase(it) : std::next(it);
        }
    }
    /// The probed message. Not a blocking MPI_Recv: a large message moves in fragments, and when
    /// its sender dies half-way (kill -9 of a rank) the rest never comes; a blocked rank 0 would
    /// then never write its checkpoint. `lost` is set when it broke off.
    Bytes recvOne(const MPI_Status &probed, bool &lost)
    {
        int count = 0;
        MPI_Get_count(&probed, MPI_BYTE, &count);
        auto b = std::make_unique<Bytes>(static_cast<std::size_t>(count));
        MPI_Request req;
        MPI_Irecv(b->data(), count, MPI_BYTE, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD, &req);
        const auto start = std::chrono::steady_clock::now();
        for (;;)
        {
            int done = 0;
            MPI_Test(&req, &done, MPI_STATUS_IGNORE);
            if (done)
                return std::move(*b);
            progressSends();
            const double stalled = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            if (stalled > 30 || (stalled > 1 && interrupt_ && interrupt_()))
            {
                MPI_Cancel(&req);
                abandoned_.push_back(std::move(b));  // MPI may still write into it
                lost = true;
                return Bytes{};
            }
            std::this_thread::yield();
        }
    }
    /// The probed message, and for a split one the rest of it from the same rank.
    PeerMessage take(const MPI_Status &st)
    {
        PeerMessage m;
        m.source = st.MPI_SOURCE;
        m.tag = st.MPI_TAG;
        bool lost = false;
        m.bytes = recvOne(st, lost);
        if (!lost && m.tag == kPartsTag)
        {
            std::uint64_t total = 0;
            std::memcpy(&total, m.bytes.data(), std::min(m.bytes.size(), sizeof total));
            MPI_Status s2;
            MPI_Probe(m.source, MPI_ANY_TAG, MPI_COMM_WORLD, &s2);
            m.tag = s2.MPI_TAG;
            recvOne(s2, lost);
            m.bytes.clear();
            m.bytes.reserve(static_cast<std::size_t>(total));
            while (!lost && m.bytes.size() < total)
            {
                MPI_Probe(m.source, kPartsTag, MPI_COMM_WORLD, &s2);
                const Bytes part = recvOne(s2, lost);
                m.bytes.insert(m.bytes.end(), part.begin(), part.end());
            }
        }
        if (lost)
        {
            m.tag = kTagPeerLost;
            m.bytes.clear();
        }
        received_ += m.bytes.size();
        return m;
    }

    int rank_ = 0, size_ = 1;
    std::list<Pending> pending_;
    std::uint64_t sent_ = 0, received_ = 0;
};
}  // namespace

bool launchedByMpi()
{
    if (envCount("OMPI_COMM_WORLD_SIZE") > 1 || envCount("PMI_SIZE") > 1)
        return true;
    // srun --mpi=pmix sets PMIX_RANK; SLURM_NTASKS gives the size.
    return std::getenv("PMIX_RANK") && envCount("SLURM_NTASKS") > 1;
}

struct MpiSession::Impl
{
    std::unique_ptr<MpiPeers> peers;
};

MpiSession::MpiSession() : impl_(std::make_unique<Impl>()) {}

Result<std::unique_ptr<MpiSession>> MpiSession::fromEnvironment()
{
    if (!launchedByMpi())
    {
        // srun without an MPI plugin starts N independent copies that would each build the same
        // file: refuse (the output lock would also stop all but one).
        if (envCount("SLURM_NTASKS") > 1 && envCount("SLURM_STEP_NUM_TASKS") > 1 && !std::getenv("PMIX_RANK"))
            return Status::error("SLURM_NTASKS", "",
                                 "srun started " + std::to_string(envCount("SLURM_NTASKS")) +
                                     " tasks without MPI: run srun --mpi=pmix (or one task)");
        return std::unique_ptr<MpiSession>();
    }
    int provided = 0;
    if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
        return Status::error("MPI", "", "MPI_Init_thread failed");
    std::unique_ptr<MpiSession> s(new MpiSession());
    s->impl_->peers = std::make_unique<MpiPeers>();
    if (s->impl_->peers->size() < 2)
        return std::unique_ptr<MpiSession>();  // finalised by s
    return s;
}

MpiSession::~MpiSession()
{
    // A build talks in a star, rank 0 with each worker: the goodbyes go along it. A partner that
    // does not say goodbye in time (dead, or stopped) leaves this rank ending without
    // MPI_Finalize, which would wait for it forever; the launcher reports that as a failure.
    MpiPeers &p = *impl_->peers;
    std::vector<int> partners;
    if (p.rank() == 0)
        for (int r = 1; r < p.size(); ++r)
            partners.push_back(r);
    else
        partners.push_back(0);
    const bool clean = p.close(partners, kCloseSeconds);
    impl_->peers.reset();
    if (clean)
        MPI_Finalize();
}

Peers &MpiSession::peers()
{
    return *impl_->peers;
}

void MpiSession::abort(int code)
{
    MPI_Abort(MPI_COMM_WORLD, code);
    std::_Exit(code);
}

std::string MpiSession::host() const
{
    char name[MPI_MAX_PROCESSOR_NAME];
    int n = 0;
    MPI_Get_processor_name(name, &n);
    return std::string(name, static_cast<std::size_t>(n));
}
}  // namespace bolt
