#pragma once
// Shared by the libFuzzer targets (tests/fuzz, tools/fuzz.sh): the input as a file of its own
// and the check every reader must pass on any bytes: it returns (no crash, no hang, no
// exception) and, when it refuses, its error is one line that names the file.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <unistd.h>

#include "bolt/util/status.hpp"

namespace bolt_fuzz
{
/// A per-process temp file NAME (same path every call: the readers see a fresh file each time).
inline std::string writeInput(const std::uint8_t *data, std::size_t size, const std::string &name)
{
    const char *tmp = std::getenv("TMPDIR");
    const std::string dir = std::string(tmp && *tmp ? tmp : "/tmp") + "/bolt-fuzz." + std::to_string(::getpid());
    static const bool made = [&] { return std::system(("mkdir -p '" + dir + "'").c_str()) == 0; }();
    if (!made)
        std::abort();
    const std::string path = dir + "/" + name;
    std::ofstream(path, std::ios::binary | std::ios::trunc)
        .write(reinterpret_cast<const char *>(data), static_cast<std::streamsize>(size));
    return path;
}

/// Aborts (a finding) unless a refusal is the documented one-line error naming `file`.
inline void checkRefusal(const bolt::Status &s, const std::string &file)
{
    if (s.isOk())
        return;
    const std::string line = s.toString();
    if (line.find('\n') != std::string::npos || line.find('\r') != std::string::npos ||
        (!file.empty() && s.file() != file) || s.field().empty())
    {
        std::fprintf(stderr, "bad refusal: file '%s' field '%s': %s\n", s.file().c_str(), s.field().c_str(),
                     line.c_str());
        std::abort();
    }
}
}  // namespace bolt_fuzz
