#include "bolt/util/log.hpp"

#include <atomic>
#include <cstdio>
#include <mutex>

namespace bolt
{
namespace
{
std::mutex &sinkMutex()
{
    static std::mutex m;
    return m;
}
LogSink &sinkRef()
{
    static LogSink sink;
    return sink;
}
std::atomic<int> &levelRef()
{
    static std::atomic<int> level{static_cast<int>(LogLevel::Warn)};
    return level;
}
const char *name(LogLevel l)
{
    switch (l)
    {
        case LogLevel::Debug:
            return "debug";
        case LogLevel::Info:
            return "info";
        case LogLevel::Warn:
            return "warning";
        case LogLevel::Error:
            return "error";
    }
    return "?";
}
}  // namespace

void setLogSink(LogSink sink)
{
    std::lock_guard<std::mutex> lock(sinkMutex());
    sinkRef() = std::move(sink);
}

void setLogLevel(LogLevel minimum)
{
    levelRef() = static_cast<int>(minimum);
}

void log(LogLevel level, const std::string &message)
{
    if (static_cast<int>(level) < levelRef())
        return;
    std::lock_guard<std::mutex> lock(sinkMutex());
    if (sinkRef())
        sinkRef()(level, message);
    else
        std::fprintf(stderr, "bolt %s: %s\n", name(level), message.c_str());
}
}  // namespace bolt
