#include "bolt/run/signals.hpp"

#include <signal.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <atomic>
#include <stdexcept>

#include "bolt/storage/roadmap_file.hpp"

namespace bolt
{
namespace
{
std::atomic<int> g_signal{0};
std::atomic<bool> g_installed{false};
static_assert(std::atomic<int>::is_always_lock_free, "the handler needs a lock-free flag");

struct sigaction g_old[4];
constexpr int kSignals[4] = {SIGTERM, SIGINT, SIGUSR1, SIGXFSZ};

extern "C" void onStopSignal(int sig)
{
    int expected = 0;
    if (!g_signal.compare_exchange_strong(expected, sig) && sig == SIGINT)
    {
        // Second Ctrl-C: stop now. Only async-signal-safe calls here.
        removePendingTempFile();
        ::_exit(130);
    }
}
extern "C" void onWriterSignal(int)
{
    removePendingTempFile();
    ::_exit(StopSignals::kWriterStopped);
}
}  // namespace

bool StopSignals::becomeWriterChild(int parentPid)
{
    struct sigaction sa = {};
    sa.sa_handler = onWriterSignal;
    sigemptyset(&sa.sa_mask);
    for (int sig : {SIGTERM, SIGINT, SIGUSR1, SIGHUP})
        sigaction(sig, &sa, nullptr);
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    return ::getppid() == parentPid;
}

StopSignals::StopSignals()
{
    if (g_installed.exchange(true))
        throw std::logic_error("StopSignals: one instance at a time");
    g_signal = 0;
    for (int i = 0; i < 4; ++i)
    {
        struct sigaction sa = {};
        sa.sa_handler = kSignals[i] == SIGXFSZ ? SIG_IGN : onStopSignal;
        sigemptyset(&sa.sa_mask);
        sa.sa_flags = SA_RESTART;
        sigaction(kSignals[i], &sa, &g_old[i]);
    }
}

StopSignals::~StopSignals()
{
    // After a stop the program is on its way out with the checkpoint written: the handlers stay,
    // so that a later SIGTERM of the same storm (a scheduler may send several) cannot turn its
    // exit 75 into death by SIGTERM (found by tools/soak.sh). Without a stop, they are restored.
    if (g_signal.load() == 0)
        for (int i = 0; i < 4; ++i)
            sigaction(kSignals[i], &g_old[i], nullptr);
    g_installed = false;
}

bool StopSignals::requested() const
{
    return g_signal.load() != 0;
}
int StopSignals::signal() const
{
    return g_signal.load();
}

const char *StopSignals::name(int sig)
{
    switch (sig)
    {
        case SIGTERM:
            return "SIGTERM";
        case SIGINT:
            return "SIGINT";
        case SIGUSR1:
            return "SIGUSR1";
        default:
            return "a signal";
    }
}
}  // namespace bolt
