// Fuzz target: URDF robot models (bolt/robot/model.hpp loadRobotModel). Mesh files are not
// required (the mesh readers have their own target, fuzz_mesh).
#include "bolt/robot/model.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string path = bolt_fuzz::writeInput(data, size, "robot.urdf");
    bolt::LoadOptions options;
    options.requireMeshFiles = false;
    options.usePackagePathEnv = false;
    auto model = bolt::loadRobotModel(path, options);
    if (!model)
        bolt_fuzz::checkRefusal(model.status(), path);
    return 0;
}
