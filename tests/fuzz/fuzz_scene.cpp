// Fuzz target: scene files (XML obstacles for arms; bolt/collision/world.hpp loadScene).
#include "bolt/collision/world.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string path = bolt_fuzz::writeInput(data, size, "scene.xml");
    auto scene = bolt::loadScene(path);
    if (!scene)
        bolt_fuzz::checkRefusal(scene.status(), "");  // a bad mesh names the mesh file
    return 0;
}
