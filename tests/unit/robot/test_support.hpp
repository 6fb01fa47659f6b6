#pragma once
// Helpers for the robot/collision tests: the shared models folder and loading a model (temp
// folders and files: ../test_support.hpp, the same as the unit tests').
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <unistd.h>

#include "../test_support.hpp"
#include "bolt/robot/model.hpp"

namespace bolt::test
{
inline std::string sharedRobots()
{
    return std::string(BOLT_SHARED_DIR) + "/robots";
}
inline std::string sourceDir()
{
    return BOLT_SOURCE_DIR;
}
inline bool haveSharedRobots()
{
    return std::filesystem::is_directory(sharedRobots());
}

/// Skips a test that needs ../shared/robots when it is absent (a user's clone), but fails it
/// when BOLT_REQUIRE_SHARED=1 (set by .ci/run: in CI the folder is there, and its tests must run).
inline bool sharedRequired()
{
    const char *v = std::getenv("BOLT_REQUIRE_SHARED");
    return v && std::string(v) == "1";
}
#define BOLT_REQUIRE_SHARED()                                                                   \
    do                                                                                          \
    {                                                                                           \
        if (!bolt::test::haveSharedRobots())                                                    \
        {                                                                                       \
            if (bolt::test::sharedRequired())                                                   \
                GTEST_FAIL() << "../shared/robots not present, and BOLT_REQUIRE_SHARED=1 (CI)"; \
            GTEST_SKIP() << "../shared/robots not present";                                     \
        }                                                                                       \
    } while (0)

inline std::shared_ptr<const bolt::RobotModel> loadOrDie(const std::string &urdf, const bolt::LoadOptions &o = {})
{
    auto r = bolt::loadRobotModel(urdf, o);
    EXPECT_TRUE(r.isOk()) << r.status().toString();
    if (!r)
        return nullptr;
    return std::make_shared<const bolt::RobotModel>(std::move(*r));
}
}  // namespace bolt::test
