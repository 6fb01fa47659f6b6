#pragma once
// The library never prints: it logs through one pluggable, leveled sink (STYLE.md 3).
// The default sink drops everything below Warn and writes the rest to stderr.
// Never log in hot loops.
#include <functional>
#include <string>

namespace bolt
{
enum class LogLevel
{
    Debug = 0,
    Info = 1,
    Warn = 2,
    Error = 3
};
using LogSink = std::function<void(LogLevel, const std::string &)>;
/// Replace the sink (not thread-safe; call at start-up). An empty sink restores the default.
void setLogSink(LogSink sink);
void setLogLevel(LogLevel minimum);
void log(LogLevel level, const std::string &message);
}  // namespace bolt
