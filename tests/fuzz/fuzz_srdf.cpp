// Fuzz target: SRDF (bolt/robot/srdf.hpp parseSrdf), validated against the repository's 6-joint
// arm (robots/arm6/arm6.urdf).
#include <cstdlib>

#include "bolt/robot/srdf.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    static const bolt::RobotModel model = []
    {
        auto m = bolt::loadRobotModel(std::string(BOLT_SOURCE_DIR) + "/robots/arm6/arm6.urdf");
        if (!m)
            std::abort();
        return std::move(*m);
    }();
    const std::string xml(reinterpret_cast<const char *>(data), size);
    auto srdf = bolt::parseSrdf(xml, "fuzz.srdf", model);
    if (!srdf)
        bolt_fuzz::checkRefusal(srdf.status(), "fuzz.srdf");
    return 0;
}
