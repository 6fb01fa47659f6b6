#pragma once
// Helpers for the robot/collision tests: data folders and temporary files.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <unistd.h>

#include "bolt/robot/model.hpp"

namespace bolt_test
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
        if (!bolt_test::haveSharedRobots())                                                     \
        {                                                                                       \
            if (bolt_test::sharedRequired())                                                    \
                GTEST_FAIL() << "../shared/robots not present, and BOLT_REQUIRE_SHARED=1 (CI)"; \
            GTEST_SKIP() << "../shared/robots not present";                                     \
        }                                                                                       \
    } while (0)

/// A fresh folder under the system temp dir, removed at destruction.
class TempDir
{
public:
    TempDir()
    {
        const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
        path_ = std::filesystem::temp_directory_path() /
                ("bolt_robot_" + std::string(info ? info->name() : "x") + "_" + std::to_string(::getpid()));
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~TempDir() { std::filesystem::remove_all(path_); }
    std::string file(const std::string &name, const std::string &content) const
    {
        const std::string p = (path_ / name).string();
        std::filesystem::create_directories(std::filesystem::path(p).parent_path());
        std::ofstream(p, std::ios::binary) << content;
        return p;
    }
    std::string path(const std::string &name) const { return (path_ / name).string(); }

private:
    std::filesystem::path path_;
};

inline std::shared_ptr<const bolt::robot::RobotModel> loadOrDie(const std::string &urdf,
                                                                const bolt::robot::LoadOptions &o = {})
{
    auto r = bolt::robot::loadRobotModel(urdf, o);
    EXPECT_TRUE(r.isOk()) << r.status().toString();
    if (!r)
        return nullptr;
    return std::make_shared<const bolt::robot::RobotModel>(std::move(*r));
}
}  // namespace bolt_test
