// Fuzz target: collision meshes (src/collision/internal/fcl_geometry.hpp loadMesh: STL, and the
// other formats URDFs use through Assimp's loaders). The first byte picks the file's extension,
// the rest is the file.
#include "fuzz_support.hpp"
#include "internal/fcl_geometry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    if (size < 1)
        return 0;
    static const char *const kExt[] = {"stl", "dae", "obj"};
    const std::string path = bolt_fuzz::writeInput(data + 1, size - 1, std::string("mesh.") + kExt[data[0] % 3]);
    auto mesh = bolt::detail::loadMesh(path, Eigen::Vector3d::Ones());
    if (!mesh)
        bolt_fuzz::checkRefusal(mesh.status(), path);
    return 0;
}
