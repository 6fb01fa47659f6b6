// Fuzz target: query files of `bolt query --queries` (src/run/internal/query_files.hpp). The
// first byte sets the dimension (1 to 12), the rest is the file.
#include "fuzz_support.hpp"
#include "internal/query_files.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    if (size < 1)
        return 0;
    const std::size_t dim = 1 + data[0] % 12;
    const std::string path = bolt_fuzz::writeInput(data + 1, size - 1, "queries.txt");
    auto q = bolt::detail::loadQueryFile(path, dim);
    if (!q)
        bolt_fuzz::checkRefusal(q.status(), path);
    return 0;
}
