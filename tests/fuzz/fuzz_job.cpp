// Fuzz target: job files (YAML), parsed and validated (bolt/run/job.hpp parseJob).
#include "bolt/run/job.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char *>(data), size);
    const std::string path = "/nonexistent/fuzz/job.yaml";  // relative map paths resolve nowhere
    auto job = bolt::parseJob(text, path);
    if (!job)
        bolt_fuzz::checkRefusal(job.status(), "");
    return 0;
}
