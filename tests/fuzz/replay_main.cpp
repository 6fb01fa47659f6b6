// main() of the fuzz targets in a build without libFuzzer (the plain test suite): runs the
// target once on every file named, or on every file of every folder named (in name order), so
// that the inputs kept in tests/fuzz/regressions stay fixed. It prints how many it ran; no file
// at all is an error (a folder emptied by mistake must not pass).
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size);

int main(int argc, char **argv)
{
    namespace fs = std::filesystem;
    std::vector<fs::path> files;
    for (int i = 1; i < argc; ++i)
    {
        const fs::path p(argv[i]);
        if (fs::is_directory(p))
        {
            std::vector<fs::path> in;
            for (const auto &e : fs::directory_iterator(p))
                if (e.is_regular_file())
                    in.push_back(e.path());
            std::sort(in.begin(), in.end());
            files.insert(files.end(), in.begin(), in.end());
        }
        else
            files.push_back(p);
    }
    if (files.empty())
    {
        std::fprintf(stderr, "%s: no input files\n", argc > 0 ? argv[0] : "replay");
        return 1;
    }
    for (const auto &f : files)
    {
        std::ifstream in(f, std::ios::binary);
        if (!in)
        {
            std::fprintf(stderr, "%s: cannot read\n", f.c_str());
            return 1;
        }
        const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t *>(bytes.data()), bytes.size());
    }
    std::printf("replayed %zu inputs\n", files.size());
    return 0;
}
